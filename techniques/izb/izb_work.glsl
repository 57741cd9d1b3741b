// izb.work in the traversal (compiled in with IZB_WORK=1 only: lavapipe pays per invocation
// for shader size even behind a uniform branch). The geometry stage counts the triangle and
// numbers it (izbWorkTriangle); the fragment stage, once its texel passed the culling and the
// exact texel test, adds the length of the list it walks (as built: the early-out's unlinking
// depends on the order fragments run in, which no device fixes) to its subgroup's sums and to
// its group's slot (izbWorkFragment): a hash table keyed by (triangle, warp tile), so only
// groups that have fragments take a slot.
// The includer declares the bindings IZB_WORK_BINDING (IzbWorkCounters) and
// IZB_WORK_BINDING + 1 (the group slots).
#ifndef IZB_WORK_GLSL
#define IZB_WORK_GLSL

#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#include "techniques/izb/izb_work.h"

layout(std430, set = 0, binding = IZB_WORK_BINDING) buffer Work { IzbWorkCounters work; };
layout(std430, set = 0, binding = IZB_WORK_BINDING + 1) buffer Groups {
    uint capacity;  // slots the table holds, a power of two
    uint pad[3];
    IzbGroupSlot groups[];
};

#ifdef IZB_WORK_GEOMETRY
// Every triangle (per layer) the traversal draws, at the geometry stage's entry; its number
// names its warp-model groups.
uint izbWorkTriangle() { return atomicAdd(work.trianglesDrawn, 1u); }
#endif

#ifdef IZB_WORK_FRAGMENT
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require

// The group's slot in the open-addressing table (linear probing, keys never removed), or
// kIzbNoGroup when kIzbGroupProbes slots were taken by other groups (counted).
uint izbGroupSlot(uint64_t key) {
    uint h = uint(key) * 0x9e3779b1u ^ uint(key >> 32u) * 0x85ebca77u;
    h ^= h >> 15u;
    uint mask = capacity - 1u;
    for (uint probe = 0u; probe < kIzbGroupProbes; ++probe) {
        uint slot = (h + probe) & mask;
        uint64_t prev = atomicCompSwap(groups[slot].key, 0ul, key);
        if (prev == 0ul) atomicAdd(work.groupsUsed, 1u);
        if (prev == 0ul || prev == key) return slot;
    }
    atomicAdd(work.groupOverflows, 1u);
    return kIzbNoGroup;
}

// One fragment of triangle `triangle` at texel `t` of layer `layer`, walking a list of `length`
// nodes. Helper invocations take no part: their atomics would be dropped, so one real lane
// adds for its subgroup.
void izbWorkFragment(uvec2 t, uint layer, uint length, uint triangle) {
    bool real = !gl_HelperInvocation;
    uint mine = real ? length : 0u;
    uvec4 lanes = subgroupBallot(real);
    uint walkers = subgroupBallotBitCount(lanes);
    uint longest = subgroupMax(mine);
    uint steps = subgroupAdd(mine);
    if (real && gl_SubgroupInvocationID == subgroupBallotFindLSB(lanes)) {
        atomicAdd(work.fragments, uint64_t(walkers));
        atomicAdd(work.listSteps, uint64_t(steps));
        atomicAdd(work.simtWN, uint64_t(longest) * uint64_t(walkers));
        atomicMax(work.subgroupSize, gl_SubgroupSize);
    }
    if (!real) return;
    uint grid = pc.size.x;
    uint tilesX = (grid + kIzbWarpTileW - 1u) / kIzbWarpTileW;
    uint tilesY = (grid + kIzbWarpTileH - 1u) / kIzbWarpTileH;
    uvec2 tile = t / uvec2(kIzbWarpTileW, kIzbWarpTileH);
    uint tileKey = layer * tilesX * tilesY + tile.y * tilesX + tile.x;
    // triangle + 1: key 0 marks a free slot.
    uint slot = izbGroupSlot((uint64_t(triangle + 1u) << 32u) | uint64_t(tileKey));
    if (slot == kIzbNoGroup) return;
    atomicMax(groups[slot].longest, length);
    atomicAdd(groups[slot].fragments, 1u);
}
#endif

#endif
