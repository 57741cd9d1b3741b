#version 450
#extension GL_GOOGLE_include_directive : require
// Resolve: per-pixel shadowed flag (1 spp) or 32-sample mask -> visibility image (1 = lit).
#include "izb_common.glsl"

// IZB_RESOLVE_ROW pixels of a row per invocation (the dispatch in izb_traverse_passes.cpp
// matches): on lavapipe this pass costs per invocation, and four pixels each halved it.
#define IZB_RESOLVE_ROW 4u
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 0) readonly buffer Shadowed { uint shadowed[]; };
layout(set = 0, binding = 1, r16f) uniform writeonly image2D visibility;

void main() {
    uvec2 q = gl_GlobalInvocationID.xy;
    if (q.y >= pc.size.z) return;
    bool spp32 = (pc.size.w & IZB_FLAG_SPP32) != 0u;
    for (uint i = 0u; i < IZB_RESOLVE_ROW; ++i) {
        uvec2 px = uvec2(q.x * IZB_RESOLVE_ROW + i, q.y);
        if (px.x >= pc.size.y) break;
        uint idx = px.y * pc.size.y + px.x;
        uint word = shadowed[spp32 ? 2u * idx : idx];  // 32 spp: {mask, crease levels}
        float lit = spp32 ? 1.0 - float(bitCount(word)) / 32.0 : (word != 0u ? 0.0 : 1.0);
        imageStore(visibility, ivec2(px), vec4(lit));
    }
}
