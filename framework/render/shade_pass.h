#pragma once
// Shading: lights the G-buffer with one light and a visibility image (1 = lit).

#include "framework/gpu/pipeline.h"
#include "framework/graph/render_graph.h"
#include "framework/render/frame_view.h"
#include "framework/render/gbuffer_pass.h"

namespace shadowlab::render {

constexpr VkFormat kVisibilityFormat =
    VK_FORMAT_R16_SFLOAT;                                  // fraction of samples that see the light
constexpr VkFormat kLitFormat = VK_FORMAT_R8G8B8A8_UNORM;  // sRGB-encoded values

// A visibility image filled with one value (1 = fully lit), for runs without a technique.
graph::ImageHandle addConstantVisibility(graph::RenderGraph& graph, uint32_t width, uint32_t height,
                                         float value);

class ShadePass {
  public:
    explicit ShadePass(gpu::Device& device);
    ~ShadePass();
    ShadePass(const ShadePass&) = delete;
    ShadePass& operator=(const ShadePass&) = delete;
    // Returns the lit image.
    graph::ImageHandle add(graph::RenderGraph& graph, const GBuffer& gbuffer,
                           graph::ImageHandle visibility, const FrameView& view) const;

  private:
    gpu::Device& m_device;
    gpu::Pipeline m_pipeline;
    VkSampler m_sampler = VK_NULL_HANDLE;
};

}  // namespace shadowlab::render
