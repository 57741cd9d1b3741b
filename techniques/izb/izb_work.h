// The IZB's work counters (izb.work), shared by GLSL (#include "techniques/izb/izb_work.h"
// after GL_EXT_shader_explicit_arithmetic_types_int64) and C++, so both sides read one
// layout (std430; every 64-bit member 8-byte aligned). docs/ARCHITECTURE.md ("Work counters")
// says what each counts and why the grouping models a warp.
// Writing rules: the sampling.h ones (both languages must accept every line; an include guard,
// not #pragma once).
#ifndef SHADOWLAB_IZB_WORK_H
#define SHADOWLAB_IZB_WORK_H

#ifdef __cplusplus
#include <cstdint>
namespace shadowlab::izb {
using uint = uint32_t;
#define IZB_CONST inline constexpr
#else
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#define IZB_CONST const
#endif

// The warp model's group: one triangle's fragments inside one tile of kIzbWarpTileW x
// kIzbWarpTileH light texels (32 fragment invocations, the way a GPU packs a triangle's
// 2x2 quads into a 32-wide warp).
IZB_CONST uint kIzbWarpTileW = 8u;
IZB_CONST uint kIzbWarpTileH = 4u;
// A warp-model group's slot in the hash table (izb_work.glsl): key = (triangle + 1) << 32 |
// tile, where tile = layer * tiles per layer + tile row * tiles per row + tile column; 0 = free.
struct IzbGroupSlot {
    uint64_t key;
    uint longest;    // the longest walk among its fragments
    uint fragments;  // its fragments
};
// Probes before a group gives up (counted in groupOverflows; the table is kept at most half
// full, so a probe sequence this long does not happen in practice).
IZB_CONST uint kIzbGroupProbes = 64u;
IZB_CONST uint kIzbNoGroup = 0xffffffffu;

struct IzbWorkCounters {
    uint64_t fragments;   // fragments that reach the list walk
    uint64_t listSteps;   // nodes in the walked lists, summed over those fragments (F * La)
    uint64_t simtW32;     // sum over warp-model groups of (longest walk x fragments) (F * Lm)
    uint64_t simtWN;      // the same over the device's own subgroups
    uint trianglesDrawn;  // triangles entering the traversal's geometry stage (every layer)
    uint groupsUsed;      // warp-model groups (table slots taken)
    uint groupOverflows;  // fragments whose group found no slot (simtW32 then incomplete)
    uint subgroupSize;    // the device's subgroup size seen by the fragment stage
    uint pad0, pad1, pad2, pad3;
};

#ifdef __cplusplus
static_assert(sizeof(IzbGroupSlot) == 16, "std430 layout of IzbGroupSlot");
static_assert(sizeof(IzbWorkCounters) == 64, "std430 layout of IzbWorkCounters");
}  // namespace shadowlab::izb
#endif

#endif
