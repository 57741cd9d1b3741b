#pragma once
// The G-buffer: one raster pass over the whole scene from the camera.

#include <optional>

#include "framework/gpu/pipeline.h"
#include "framework/graph/render_graph.h"
#include "framework/render/frame_view.h"
#include "framework/render/gpu_scene.h"

namespace shadowlab::render {

// Formats are part of the contract with every technique that reads the G-buffer.
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kPositionFormat =
    VK_FORMAT_R32G32B32A32_SFLOAT;  // camera-relative xyz, view depth
constexpr VkFormat kNormalFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kAlbedoFormat = VK_FORMAT_R8G8B8A8_UNORM;

struct GBuffer {
    graph::ImageHandle depth;     // D32, 0 = near, 1 = far/empty
    graph::ImageHandle position;  // camera-relative position; w = linear view depth, 0 where empty
    graph::ImageHandle normal;    // shading normal, facing the viewer
    // The exact geometric normal of the visible triangle, facing the viewer.
    graph::ImageHandle geoNormal;
    graph::ImageHandle albedo;
};

// The scene's device buffers imported into one frame's graph.
struct SceneBuffers {
    graph::BufferHandle vertices;
    graph::BufferHandle indices;
    // GpuAlpha's buffers; invalid for a scene without alpha-tested meshes.
    graph::BufferHandle alphaMaterials, alphaTexels, alphaVertices;
    bool hasAlpha() const { return alphaMaterials.valid(); }
    // GpuColor's buffers; invalid for a scene without base-colour textures.
    graph::BufferHandle colorMaterials, colorTexels, colorUvs;
    bool hasColor() const { return colorMaterials.valid(); }
};
SceneBuffers importScene(graph::RenderGraph& graph, const GpuScene& scene);

// Draws each mesh with its range's push constants; alpha-tested meshes with gbuffer.frag's
// ALPHA_TEST variant, and every mesh of a scene with base-colour textures with a COLOR_TEXTURE
// variant, each compiled on the first frame that needs it (an opaque, untextured scene never
// builds them).
class GBufferPass {
  public:
    explicit GBufferPass(gpu::Device& device);
    GBuffer add(graph::RenderGraph& graph, const GpuScene& scene, const SceneBuffers& buffers,
                const FrameView& view) const;

  private:
    // The variant for a draw: alpha-tested or not, textured scene or not (index bit 0, bit 1).
    const gpu::Pipeline& pipeline(bool alphaTest, bool colorTexture) const;
    gpu::Device& m_device;
    mutable std::optional<gpu::Pipeline> m_pipelines[4];
};

}  // namespace shadowlab::render
