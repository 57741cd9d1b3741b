#pragma once
// GPU reduction of the visible samples' bounds under a transform, kept on the GPU so fitting
// passes can read it the same frame (no CPU readback, no frame of latency).

#include <glm/glm.hpp>

#include "framework/gpu/pipeline.h"
#include "framework/graph/render_graph.h"
#include "framework/render/gbuffer_pass.h"

namespace shadowlab::render {

// Layout of the result buffer (32 bytes), matching bounds.comp. min/max are "ordered bits":
// decode with decodeOrderedBits (C++) or the inverse mapping in GLSL.
struct SampleBounds {
    uint32_t minBits[3];
    uint32_t maxBits[3];
    uint32_t count;
    uint32_t pad;
};
constexpr VkDeviceSize kSampleBoundsBytes = sizeof(SampleBounds);

float decodeOrderedBits(uint32_t bits);
uint32_t encodeOrderedBits(float value);

class BoundsPass {
  public:
    explicit BoundsPass(gpu::Device& device);
    ~BoundsPass();
    BoundsPass(const BoundsPass&) = delete;
    BoundsPass& operator=(const BoundsPass&) = delete;
    // Returns a buffer handle holding one SampleBounds of transform * position over all
    // covered pixels. `name` distinguishes several reductions in one frame.
    graph::BufferHandle add(graph::RenderGraph& graph, graph::ImageHandle position,
                            const glm::mat4& transform, const std::string& name = "bounds") const;

  private:
    gpu::Device& m_device;
    gpu::Pipeline m_pipeline;
    VkSampler m_sampler = VK_NULL_HANDLE;
};

}  // namespace shadowlab::render
