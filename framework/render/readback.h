#pragma once
// Readback as a graph pass: copies a graph image or buffer into a host-visible buffer that the
// caller owns. The pass has a side effect, so it is never culled, and it makes its source a
// contributing output.

#include <string_view>

#include "framework/gpu/resources.h"
#include "framework/graph/render_graph.h"

namespace shadowlab::render {

// dst must be host-visible and at least width*height*texel bytes (one layer). Returns nothing:
// dst holds the data once the frame's submission completed.
void addImageReadback(graph::RenderGraph& graph, graph::ImageHandle image, const gpu::Buffer& dst,
                      uint32_t layer = 0);
void addBufferReadback(graph::RenderGraph& graph, graph::BufferHandle buffer,
                       const gpu::Buffer& dst);

// The reverse, for host-computed images (the CPU reference): creates image `name` of `desc`
// and fills it from `src` (tightly packed texels, host-visible, written before submission).
graph::ImageHandle addImageUpload(graph::RenderGraph& graph, const std::string& name,
                                  const graph::ImageDesc& desc, const gpu::Buffer& src);

// Host buffer sized for one layer of an image of this description; `what` names it in a refusal
// (gpu::checkBuffer).
gpu::Buffer makeReadbackBuffer(gpu::Device& device, const graph::ImageDesc& desc,
                               std::string_view what = "an image readback");

}  // namespace shadowlab::render
