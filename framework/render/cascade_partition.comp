#version 450
#extension GL_GOOGLE_include_directive : require
// Each partition's samples: how many (an empty cascade is not rendered) and, for fit =
// samples, their light-view bounds; a sample in cascade c's blend band counts for c + 1 too
// (cascade_set.glsl's blendWeight). One invocation per 4x4 pixel block accumulates runs of
// pixels of one cascade in registers (one run for the samples' own cascades, one for the band
// contributions) and flushes a run with atomics when its cascade changes (blocks are small, so
// runs are long): 16x fewer atomics than one per pixel.
#include "framework/render/cascade_set.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 0) buffer Set { CascadeSet set; };
layout(set = 0, binding = 1) uniform sampler2D gPosition;

layout(push_constant) uniform Push {
    uvec4 size;  // width, height
} pc;

struct Run {
    int cascade;
    uint count;
    vec3 lo, hi;
};

void flush(inout Run r) {
    if (r.cascade < 0 || r.count == 0u) return;
    uint c = uint(r.cascade);
    atomicAdd(set.samples[c], r.count);
    if (set.info.y == CASCADE_FIT_SAMPLES) {
        for (uint a = 0u; a < 3u; ++a) {
            atomicMin(set.boundsMin[3u * c + a], orderedBits(r.lo[a]));
            atomicMax(set.boundsMax[3u * c + a], orderedBits(r.hi[a]));
        }
    }
    r.count = 0u;
}

void add(inout Run r, int c, vec3 l) {
    if (c != r.cascade) {
        flush(r);
        r.cascade = c;
        r.lo = vec3(1e30);
        r.hi = vec3(-1e30);
    }
    r.lo = min(r.lo, l);
    r.hi = max(r.hi, l);
    ++r.count;
}

void main() {
    uvec2 base = gl_GlobalInvocationID.xy * 4u;
    Run own = Run(-1, 0u, vec3(0.0), vec3(0.0)), band = Run(-1, 0u, vec3(0.0), vec3(0.0));
    // Read once: the flushes' atomics write this buffer, so every field read after one would
    // be reloaded (measured at 1080p on lavapipe: 54 -> 35 ms).
    CascadeSet s;
    s.splits = set.splits;
    s.info = set.info;
    s.params = set.params;
    mat4 lightView = set.lightView;
    for (uint j = 0u; j < 4u; ++j) {
        for (uint i = 0u; i < 4u; ++i) {
            uvec2 px = base + uvec2(i, j);
            if (px.x >= pc.size.x || px.y >= pc.size.y) continue;
            vec4 p = texelFetch(gPosition, ivec2(px), 0);
            if (!(p.w > 0.0)) continue;
            // The G-buffer's own view depth, as every pass that picks a cascade uses it.
            float d = p.w;
            int c = cascadeOf(s, d);
            vec3 l = (lightView * vec4(p.xyz, 1.0)).xyz;
            add(own, c, l);
            if (blendWeight(s, c, d) > 0.0) add(band, c + 1, l);
        }
    }
    flush(own);
    flush(band);
}
