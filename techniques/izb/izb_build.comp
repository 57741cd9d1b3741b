#version 450
#extension GL_GOOGLE_include_directive : require
// Build, layout `linked` (the paper): every sample that may be lit is pushed onto its light
// texel's list by an atomic head exchange; the node index is the pixel index, so a node stores
// only its next pointer. The texel keeps its farthest sample depth for the culling prepass.
// Samples that do not face the light, or lie outside a spot cone, are shadowed by definition.
#include "izb_common.glsl"

// IZB_LAYERED (CMake): 0 for one grid, 1 for layers (izb_layers.glsl).
#ifndef IZB_LAYERED
#error "compile with -DIZB_LAYERED=0 or 1"
#endif

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 4) buffer Nodes { uint next[]; };
layout(std430, set = 0, binding = 5) buffer MaxDepth { uint maxDepth[]; };
layout(std430, set = 0, binding = 6) buffer Shadowed { uint shadowed[]; };
layout(std430, set = 0, binding = 7) buffer Counters { IzbCounters counters; };
#define IZB_ROUTE_BINDING 8
#include "izb_layers.glsl"

#include "izb_insert.glsl"
#include "izb_count_inserted.glsl"

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    uint width = pc.size.y, height = pc.size.z;
    bool inFrame = px.x < width && px.y < height;
    bool inserted = false;
    if (inFrame) {
        uint idx = px.y * width + px.x;
        izbUseLayer(izbRoutePixel(ivec2(px)));
        IzbSample s = izbClassify(ivec2(px));
        s.texel += izbTexelBase();
        shadowed[idx] = s.covered && !s.mayBeLit ? 1u : 0u;
        next[idx] = IZB_EMPTY;
        if (s.inserted) {
            // Positive floats order like their bits.
            atomicMax(maxDepth[s.texel], floatBitsToUint(s.depth));
            next[idx] = atomicExchange(head[s.texel], idx + 1u);
            inserted = true;
        }
    }
    // The farthest-depth max and the head exchange.
    countInserted(inserted ? 1u : 0u, inserted ? 2u : 0u);
}
