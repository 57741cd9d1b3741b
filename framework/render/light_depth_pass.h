#pragma once
// Depth-only raster of the whole scene from the light: the core of a shadow map, and the cost
// floor the irregular z-buffer is measured against (one depth write per covered light texel, no
// per-sample work). Vertex stage only; with no fragment stage the rasteriser writes the
// interpolated depth itself. A scene with alpha-tested meshes gets a fragment stage that
// discards their transparent texels (light_depth_alpha.frag).

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <utility>

#include <glm/glm.hpp>

#include "framework/gpu/pipeline.h"
#include "framework/graph/render_graph.h"
#include "framework/render/gbuffer_pass.h"
#include "framework/render/gpu_scene.h"

namespace shadowlab::gpu {
struct Features;
}

namespace shadowlab::render {

struct LightDepthOptions {
    uint32_t resolution = 1024;  // square map, texels per side
    // Depth-only formats: D16_UNORM, X8_D24_UNORM_PACK32, D32_SFLOAT (if the device can render
    // to it).
    VkFormat format = VK_FORMAT_D32_SFLOAT;
    // Clamp instead of clipping at the near/far planes, so occluders nearer than a fitted near
    // plane still cast shadows (they land at depth 0). Needs Features::depthClamp.
    bool depthClamp = true;
    // Fixed-function bias in Vulkan's units (constant: the format's minimum resolvable
    // difference; slope: times the primitive's max depth slope); both 0 = off, exact depths.
    float depthBiasConstant = 0.0f;
    float depthBiasSlope = 0.0f;
};

// What a depth pass does with its target's earlier contents.
enum class DepthTarget {
    Clear,     // cleared to 1 and stored: a depth pass
    ReadOnly,  // loaded, read-only: a pass tested against an earlier depth (the IZB traversal)
    Keep,      // loaded and stored: a pass that adds to a persistent map (the VSM's pool)
};

// Begins dynamic rendering into a square depth-only target of `resolution` texels with the
// viewport and scissor set to it. layers > 1: a layered target (a 2D array view), the layer
// chosen per primitive by gl_Layer.
void beginSquareDepthRendering(VkCommandBuffer cmd, VkImageView depth, uint32_t resolution,
                               DepthTarget target, uint32_t layers = 1);

class LightDepthPass {
  public:
    // Builds the D32 pipelines (with clamp where the device has it); other formats lazily.
    explicit LightDepthPass(gpu::Device& device);

    // Rasterises every draw of `scene` (vertex/index buffers from `buffers`) with `viewProj`
    // (camera-relative world -> light clip space, Vulkan depth 0..1); vertices are scene-local,
    // so they are moved by `sceneOffset` first, exactly as the G-buffer does. The result is a
    // new options.resolution^2 depth image of options.format, cleared to 1, LESS test. Throws
    // std::runtime_error for options the device cannot honour (see checkOptions, and formats
    // the device cannot use as a depth attachment).
    graph::ImageHandle add(graph::RenderGraph& graph, const GpuScene& scene,
                           const SceneBuffers& buffers, const glm::mat4& viewProj,
                           const glm::vec3& sceneOffset, const LightDepthOptions& options,
                           const std::string& name = "lightdepth") const;

    // The same with the transform read on the GPU from `xform`, a render::LightXform buffer
    // (light_xform.h), e.g. fitted to the visible samples the same frame (LightFitPass).
    graph::ImageHandle add(graph::RenderGraph& graph, const GpuScene& scene,
                           const SceneBuffers& buffers, graph::BufferHandle xform,
                           const glm::vec3& sceneOffset, const LightDepthOptions& options,
                           const std::string& name = "lightdepth") const;

    // A map of `layers` layers (cascades): layer k rendered with xforms[k] (a buffer of
    // `layers` LightXform). With `indirect` set, layer k draws the drawsPerLayer
    // VkDrawIndexedIndirectCommand at [k * drawsPerLayer, (k + 1) * drawsPerLayer) of it
    // (caster culling writes them; culled draws have instanceCount 0) instead of every draw.
    struct Layers {
        graph::BufferHandle xforms;
        uint32_t layers = 1;
        graph::BufferHandle indirect;
        uint32_t drawsPerLayer = 0;
        bool array = false;  // sampled as an array map even with one layer (cascades)
    };
    graph::ImageHandle add(graph::RenderGraph& graph, const GpuScene& scene,
                           const SceneBuffers& buffers, const Layers& layers,
                           const glm::vec3& sceneOffset, const LightDepthOptions& options,
                           const std::string& name = "lightdepth") const;

    // The device-independent part of add()'s validation, separate so the messages can be tested
    // against made-up feature sets: resolution in [1, maxImageDimension2D], a depth-only format,
    // finite bias, depth clamp only where the device has it. Throws std::runtime_error.
    static void checkOptions(const gpu::Features& features, const LightDepthOptions& options);

  private:
    // The pipeline for (format, clamp, transform from a buffer, alpha test), built on first use.
    // Pipelines are never erased, so the returned reference stays valid for the lifetime of the
    // pass. The alpha-tested one (light_depth_alpha.frag) draws every mesh of a scene that has
    // an alpha-tested one; an opaque scene never builds it.
    struct PipelineKey {
        VkFormat format;
        bool clamp, fromBuffer, alpha;
        auto operator<=>(const PipelineKey&) const = default;
    };
    const gpu::Pipeline& pipeline(const PipelineKey& key) const;
    graph::ImageHandle addImpl(graph::RenderGraph& graph, const GpuScene& scene,
                               const SceneBuffers& buffers, const glm::mat4& viewProj,
                               const Layers& layers, const glm::vec3& sceneOffset,
                               const LightDepthOptions& options, const std::string& name) const;

    gpu::Device& m_device;
    // Lazily filled from the const add(); the mutex makes concurrent graph building safe.
    mutable std::mutex m_mutex;
    mutable std::map<PipelineKey, gpu::Pipeline> m_pipelines;
};

}  // namespace shadowlab::render
