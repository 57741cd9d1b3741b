#pragma once
// The per-sample floor of `shadowlab bench --floor`: one compute pass that fetches every
// pixel's G-buffer position and geometric normal once (sample_floor.comp). A technique's
// per-sample passes (sample bounds, an IZB build, a resolve) cannot be cheaper than reading
// the samples; the light-depth floor says nothing about them.

#include "framework/gpu/pipeline.h"
#include "framework/graph/render_graph.h"
#include "framework/render/gbuffer_pass.h"

namespace shadowlab::app {

class SampleFloorPass {
  public:
    explicit SampleFloorPass(gpu::Device& device);
    ~SampleFloorPass();
    SampleFloorPass(const SampleFloorPass&) = delete;
    SampleFloorPass& operator=(const SampleFloorPass&) = delete;

    // Adds the pass `name` and returns its 8-byte result {covered pixels, pixels whose normal
    // faces away from the camera-relative position}; request it as an output to keep it.
    [[nodiscard]] graph::BufferHandle add(graph::RenderGraph& graph, const render::GBuffer& gbuffer,
                                          const std::string& name) const;

  private:
    gpu::Device& m_device;
    gpu::Pipeline m_pipeline;
    VkSampler m_sampler = VK_NULL_HANDLE;
};

}  // namespace shadowlab::app
