#version 450
#extension GL_GOOGLE_include_directive : require
// izb.work, after the traversal: every warp-model group (one triangle's fragments in one warp
// tile, izb_work.glsl) costs its longest walk times its fragments; the costs are summed into
// simtW32 and per tile (the per-pixel view, izb_work_pixels.comp). One invocation per slot of
// the table.
#include "izb_common.glsl"
#define IZB_WORK_BINDING 0
#include "izb_work.glsl"

layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 2) buffer TileCost { uint tileCost[]; };  // cleared to 0

shared uint64_t sCost[64];  // a tree sum: one 64-bit atomic per workgroup

void main() {
    // Rows of at most 65535 groups (the dispatch limit per dimension).
    uint slot = (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * 64u +
                gl_LocalInvocationIndex;
    uint64_t cost = 0ul;
    if (slot < capacity && groups[slot].key != 0ul) {
        cost = uint64_t(groups[slot].longest) * uint64_t(groups[slot].fragments);
        if (cost > 0ul) atomicAdd(tileCost[uint(groups[slot].key)], uint(cost));
    }
    uint lid = gl_LocalInvocationIndex;
    sCost[lid] = cost;
    barrier();
    for (uint s = 32u; s > 0u; s >>= 1u) {
        if (lid < s) sCost[lid] += sCost[lid + s];
        barrier();
    }
    if (lid == 0u && sCost[0] > 0ul) atomicAdd(work.simtW32, sCost[0]);
}
