#version 450
#extension GL_GOOGLE_include_directive : require
// Each partition's samples: how many (an empty cascade is not rendered) and, for fit =
// samples, their light-view bounds. One invocation per 4x4 pixel block accumulates a run of
// pixels of one cascade in registers and flushes it with atomics when the cascade changes
// (blocks are small, so runs are long): 16x fewer atomics than one per pixel.
#include "techniques/cascades/cascade_set.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 0) buffer Set { CascadeSet set; };
layout(set = 0, binding = 1) uniform sampler2D gPosition;

layout(push_constant) uniform Push {
    uvec4 size;  // width, height
} pc;

int runCascade = -1;
uint runCount = 0u;
vec3 runLo, runHi;

void flush() {
    if (runCascade < 0 || runCount == 0u) return;
    uint c = uint(runCascade);
    atomicAdd(set.samples[c], runCount);
    if (set.info.y == CASCADE_FIT_SAMPLES) {
        for (uint a = 0u; a < 3u; ++a) {
            atomicMin(set.boundsMin[3u * c + a], orderedBits(runLo[a]));
            atomicMax(set.boundsMax[3u * c + a], orderedBits(runHi[a]));
        }
    }
    runCount = 0u;
}

void main() {
    uvec2 base = gl_GlobalInvocationID.xy * 4u;
    for (uint j = 0u; j < 4u; ++j) {
        for (uint i = 0u; i < 4u; ++i) {
            uvec2 px = base + uvec2(i, j);
            if (px.x >= pc.size.x || px.y >= pc.size.y) continue;
            vec4 p = texelFetch(gPosition, ivec2(px), 0);
            if (!(p.w > 0.0)) continue;
            int c = cascadeOf(set, dot(p.xyz, set.forward.xyz));
            if (c != runCascade) {
                flush();
                runCascade = c;
                runLo = vec3(1e30);
                runHi = vec3(-1e30);
            }
            vec3 l = (set.lightView * vec4(p.xyz, 1.0)).xyz;
            runLo = min(runLo, l);
            runHi = max(runHi, l);
            ++runCount;
        }
    }
    flush();
}
