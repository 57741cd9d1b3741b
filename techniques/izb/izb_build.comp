#version 450
#extension GL_GOOGLE_include_directive : require
// Build, layout `linked` (the paper): every sample that may be lit is pushed onto its light
// texel's list by an atomic head exchange; the node index is the pixel index, so a node stores
// only its next pointer. The texel keeps its farthest sample depth for the culling prepass.
// Samples that do not face the light, or lie outside a spot cone, are shadowed by definition.
#include "izb_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 0) readonly buffer Xform { LightXform xform; };
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 4) buffer Nodes { uint next[]; };
layout(std430, set = 0, binding = 5) buffer MaxDepth { uint maxDepth[]; };
layout(std430, set = 0, binding = 6) buffer Shadowed { uint shadowed[]; };
layout(std430, set = 0, binding = 7) buffer Counters { IzbCounters counters; };

#include "izb_insert.glsl"
#include "izb_count_inserted.glsl"

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    uint width = pc.size.y, height = pc.size.z;
    bool inFrame = px.x < width && px.y < height &&
                   izbInLayer(texelFetch(gPosition, ivec2(px), 0).w);
    bool inserted = false;
    if (inFrame) {
        uint idx = px.y * width + px.x;
        IzbSample s = izbClassify(ivec2(px));
        shadowed[idx] = s.covered && !s.mayBeLit ? 1u : 0u;
        next[idx] = IZB_EMPTY;
        if (s.inserted) {
            // Positive floats order like their bits.
            atomicMax(maxDepth[s.texel], floatBitsToUint(s.depth));
            next[idx] = atomicExchange(head[s.texel], idx + 1u);
            inserted = true;
        }
    }
    countInserted(inserted ? 1u : 0u);
}
