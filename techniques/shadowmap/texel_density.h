#pragma once
// The texel_density debug image of the shadow-map techniques (their `stats` parameter): per
// pixel, how many eye samples share its shadow-map texel. An IZB list is exactly that set of
// samples, so this image is the twin of the IZB's pixel_list_length, and the comparison
// report's duality plot pairs the two.

#include <string>

#include "framework/gpu/pipeline.h"
#include "framework/graph/render_graph.h"
#include "framework/shadow/technique.h"

namespace shadowlab::shadowmap {

class TexelDensityPass {
  public:
    // What the transform buffer holds: one render::LightXform, or a render::CascadeSet.
    enum class Source { LightXform, CascadeSet };
    TexelDensityPass(gpu::Device& device, Source source);

    // Two passes after a clear: count the samples per texel of `maps` maps of res^2, then read
    // each pixel's count. `xforms` is read as Source says. Names start with `prefix`.
    graph::ImageHandle add(shadow::FrameContext& ctx, graph::BufferHandle xforms, uint32_t res,
                           uint32_t maps, VkSampler nearest, const std::string& prefix) const;

  private:
    gpu::Pipeline m_pipe;
};

}  // namespace shadowlab::shadowmap
