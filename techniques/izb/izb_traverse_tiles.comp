#version 450
#extension GL_GOOGLE_include_directive : require
// izb.traverse = compute: the farthest sample depth (float bits, 0 = no sample) of every fine
// tile (IZB_COMPUTE_FINE texels square) and coarse tile (IZB_COMPUTE_COARSE) of each layer's
// grid, from the build's per-texel farthest depths, so the traversal skips a tile its triangle
// cannot reach in one test instead of one per texel (Sponza at 1280x720: 83M texels of large
// triangles' boxes, most of them empty or nearer than the triangle).
// A workgroup per coarse tile and layer; each lane takes a 4x4 block.
#include "izb_common.glsl"
layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer MaxDepth { uint maxDepth[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Fine { uint fineMax[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Coarse { uint coarseMax[]; };

shared uint blockMax[64];

void main() {
    uint grid = pc.size.x, layer = gl_WorkGroupID.z;
    uint lane = gl_LocalInvocationIndex;
    uvec2 origin = gl_WorkGroupID.xy * IZB_COMPUTE_COARSE + 4u * uvec2(lane % 8u, lane / 8u);
    uint base = layer * grid * grid;
    uint m = 0u;
    for (uint y = 0u; y < 4u; ++y) {
        for (uint x = 0u; x < 4u; ++x) {
            uvec2 t = origin + uvec2(x, y);
            if (t.x < grid && t.y < grid) m = max(m, maxDepth[base + t.y * grid + t.x]);
        }
    }
    blockMax[lane] = m;
    barrier();
    uint fineRow = (grid + IZB_COMPUTE_FINE - 1u) / IZB_COMPUTE_FINE;
    if (lane < 16u) {  // fine tile (lane % 4, lane / 4) of the coarse tile: 2x2 blocks
        uvec2 f = uvec2(lane % 4u, lane / 4u);
        uint b = 2u * f.y * 8u + 2u * f.x;
        uint fm = max(max(blockMax[b], blockMax[b + 1u]), max(blockMax[b + 8u], blockMax[b + 9u]));
        uvec2 tile = gl_WorkGroupID.xy * 4u + f;
        if (tile.x < fineRow && tile.y < fineRow)
            fineMax[layer * fineRow * fineRow + tile.y * fineRow + tile.x] = fm;
    }
    if (lane == 0u) {
        uint cm = 0u;
        for (uint i = 0u; i < 64u; ++i) cm = max(cm, blockMax[i]);
        uint coarseRow = gl_NumWorkGroups.x;
        coarseMax[layer * coarseRow * coarseRow + gl_WorkGroupID.y * coarseRow + gl_WorkGroupID.x] = cm;
    }
}
