#pragma once
// izb.work: the exact work counters of the warp model (izb_work.h says what each counts,
// docs/ARCHITECTURE.md "Work counters" why). Around the traversal:
//   izb.work.clear, izb.work.lengths (the lists as built: their lengths, nodes per warp tile)
//   -> izb.traverse (its IZB_WORK variants count) -> izb.work.reduce (the groups' costs)
//   -> izb.work.pixels (1 spp: the per-pixel view `pixel_warp_steps`).

#include <string>
#include <utility>
#include <vector>

#include "framework/gpu/resources.h"
#include "techniques/izb/izb_pipelines.h"

namespace shadowlab::izb {

// The frame's work buffers; the traversal binds counters and groups (8, 9) and lengths (10).
struct WorkBuffers {
    graph::BufferHandle counters;  // IzbWorkCounters
    graph::BufferHandle groups;    // the capacity, then the warp-model groups' table (IzbGroupSlot)
    graph::BufferHandle lengths;   // linked: list length per texel (every layer), as built
    graph::BufferHandle tileNodes;  // nodes per warp tile (every layer)
    graph::BufferHandle tileCost;   // warp-model cost per warp tile
};

// Bytes of the group table for `capacity` slots (a power of two).
VkDeviceSize workGroupBytes(uint32_t capacity);

// Before the traversal; `lists` as the build left them.
[[nodiscard]] WorkBuffers addWorkLengths(IzbFrame& frame, const IzbPipelines& pipes,
                                         const Lists& lists, uint32_t capacity);

// After the traversal: the groups' costs summed, the counters read back into `host`; at 1 spp
// the per-pixel view as a debug image.
[[nodiscard]] std::vector<std::pair<std::string, graph::ImageHandle>> addWorkReduce(
    IzbFrame& frame, const IzbPipelines& pipes, const WorkBuffers& work, uint32_t capacity,
    const gpu::Buffer& host);

}  // namespace shadowlab::izb
