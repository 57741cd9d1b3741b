#pragma once
// Fitting a directional light's projection to the visible samples on the GPU: the light-view
// bounds of the G-buffer's samples (render::BoundsPass) turned into a LightXform buffer the
// same frame's passes read (light_fit.comp). Shared by every technique with `fit = samples`.

#include <cstdint>
#include <string>

#include "framework/gpu/pipeline.h"
#include "framework/graph/render_graph.h"
#include "framework/render/bounds_pass.h"
#include "framework/render/light_xform.h"

namespace shadowlab::render {

class LightFitPass {
  public:
    explicit LightFitPass(gpu::Device& device);

    // The fitted transform (a new LightXform buffer). base: a LightXform buffer with the
    // light's view matrix `lightView` in viewProj (hostLightXform with viewOnly); with no
    // visible sample the result is base unchanged. resolution and marginTexels: the map the
    // fit is for and the whole texels of margin on every side. Passes are named
    // `<name>.bounds`, `<name>.fit`.
    graph::BufferHandle add(graph::RenderGraph& graph, graph::ImageHandle position,
                            graph::BufferHandle base, const glm::mat4& lightView,
                            uint32_t resolution, float marginTexels, const std::string& name) const;

  private:
    BoundsPass m_bounds;
    gpu::Pipeline m_fit;
};

}  // namespace shadowlab::render
