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
// 32 spp node pool ({pixel, next}, kPoolNodeBytes a node) per pixel, for a frame size no frame
// has yet measured. Measured on the closed-form views (tests/izb/izb_closed_form_test.cpp):
// one grid needs 2.9-3.1 per pixel; four cascades 4.5-5.4, their near grids' texels being several
// times finer, so a footprint falls in more of them. After each frame the pool is at least 5/4
// of the nodes that frame asked for (IzbTechnique::counters), so it grows before it overflows.
constexpr uint32_t kPoolPerPixel = 4;
constexpr uint32_t kLayeredPoolPerPixel = 8;  // cascades, hot spot
constexpr VkDeviceSize kPoolNodeBytes = 8;

// What the list buffers are sized by.
struct ListShape {
    Layout layout = Layout::Linked;
    uint32_t grid = 0, width = 0, height = 0;
    bool spp32 = false;          // 32 samples per pixel (linked only): a 32-bit mask per pixel
    uint32_t layers = 1;         // grids (cascades, hot spot), each with its own heads and depths
    VkDeviceSize poolNodes = 0;  // spp32: the node pool, nodes
};
ListBytes listBytes(const ListShape& shape);

Lists addLinkedBuild(IzbFrame& frame, const IzbPipelines& pipes);
Lists addCompactBuild(IzbFrame& frame, const IzbPipelines& pipes, const render::PrefixSum& scan);

}  // namespace shadowlab::izb
