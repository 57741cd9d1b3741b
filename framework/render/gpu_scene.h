#pragma once
// A Scene's triangles on the device: one interleaved vertex buffer (position, normal; local
// coordinates relative to Scene::origin) and one index buffer, with a draw range per mesh.
// The same buffers are bound as storage buffers where a shader needs whole triangles
// (exact geometric normals in the G-buffer, triangle fetches in techniques).

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <optional>

#include "framework/gpu/resources.h"
#include "framework/render/gpu_alpha.h"
#include "framework/render/gpu_color.h"
#include "framework/scene/scene.h"

namespace shadowlab::gpu {
class Device;
}

namespace shadowlab::render {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
};
static_assert(sizeof(Vertex) == 24, "matches the GLSL vertex layout (6 floats)");

struct DrawRange {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    int32_t vertexOffset = 0;
    uint32_t material = 0;
    bool alphaTested = false;  // its material is (scene::alphaTested): drawn with the alpha test
};

class GpuScene {
  public:
    GpuScene(gpu::Device& device, const scene::Scene& scene);

    const gpu::Buffer& vertices() const { return m_vertices; }
    const gpu::Buffer& indices() const { return m_indices; }
    const std::vector<DrawRange>& draws() const { return m_draws; }
    const scene::Scene& scene() const { return m_scene; }
    uint32_t triangleCount() const { return m_triangles; }
    VkDeviceSize bytes() const {
        return m_vertices.size() + m_indices.size() + (m_alpha ? m_alpha->bytes() : 0) +
               (m_color ? m_color->bytes() : 0);
    }
    // The alpha-tested materials' data; null for a scene without alpha-tested meshes.
    const GpuAlpha* alpha() const { return m_alpha ? &*m_alpha : nullptr; }
    // The base-colour textures (G-buffer albedo only); null for a scene that loaded none.
    const GpuColor* color() const { return m_color ? &*m_color : nullptr; }

  private:
    const scene::Scene& m_scene;
    gpu::Buffer m_vertices;
    gpu::Buffer m_indices;
    std::vector<DrawRange> m_draws;
    std::optional<GpuAlpha> m_alpha;
    std::optional<GpuColor> m_color;
    uint32_t m_triangles = 0;
};

}  // namespace shadowlab::render
