#pragma once
// The build step in both layouts: every sample that may be lit joins its light texel's list.
//   linked  (the paper): atomic head exchange; the node index is the pixel index.
//   compact: count per texel, exclusive prefix sum, scatter; each texel's samples contiguous
//            with their shadow-ray origins inline.
// Both also produce the farthest sample depth per texel (culling prepass), the per-pixel
// shadowed flags (facing rule applied) and the frame's counters buffer.

#include "framework/render/prefix_sum.h"
#include "techniques/izb/izb_pipelines.h"

namespace shadowlab::izb {

// Bytes of each list buffer for a layout, grid and frame size (before anything is allocated).
struct ListBytes {
    VkDeviceSize head = 0, nodes = 0, maxDepth = 0, shadowed = 0, slots = 0, counts = 0;
    VkDeviceSize largest() const;
    VkDeviceSize total() const { return head + nodes + maxDepth + shadowed + slots + counts; }
};
// spp32: 32 samples per pixel (linked only): a pool of kPoolPerPixel {pixel, next} nodes per
// pixel, a 32-bit mask per pixel.
// layers: grids (fit = cascades; linked layout only), each with its own heads and depths.
ListBytes listBytes(Layout layout, uint32_t grid, uint32_t width, uint32_t height, bool spp32,
                    uint32_t layers = 1);

Lists addLinkedBuild(IzbFrame& frame, const IzbPipelines& pipes);
Lists addCompactBuild(IzbFrame& frame, const IzbPipelines& pipes, const render::PrefixSum& scan);

}  // namespace shadowlab::izb
