#pragma once
// A scene's alpha-tested materials on the device (alpha_interface.h's layout): the material
// table, the textures' bytes and per vertex its UV and material. GpuScene makes one only for a
// scene with an alpha-tested mesh (scene::Scene::hasAlphaMasked), and uploads only the textures
// such a mesh's material uses: an opaque scene allocates, binds and compiles nothing of this.

#include <cstdint>
#include <vector>

#include "framework/gpu/resources.h"
#include "framework/render/alpha_interface.h"
#include "framework/scene/scene.h"

namespace shadowlab::render {

class GpuAlpha {
  public:
    // vertexOffsets: per scene mesh, its first vertex in the GpuScene's vertex buffer
    // (vertexCount in all); meshes without triangles are skipped by GpuScene and here alike.
    GpuAlpha(gpu::Device& device, const scene::Scene& scene,
             const std::vector<int32_t>& vertexOffsets, size_t vertexCount);

    const gpu::Buffer& materials() const { return m_materials; }
    const gpu::Buffer& texels() const { return m_texels; }
    const gpu::Buffer& vertices() const { return m_vertices; }  // AlphaVertex per vertex
    VkDeviceSize bytes() const { return m_materials.size() + m_texels.size() + m_vertices.size(); }
    size_t texturesUploaded() const { return m_textures; }
    // The host's copy of the table (index = scene material), for tests and statistics.
    const std::vector<AlphaMaterial>& table() const { return m_table; }

  private:
    std::vector<AlphaMaterial> m_table;
    gpu::Buffer m_materials, m_texels, m_vertices;
    size_t m_textures = 0;
};

}  // namespace shadowlab::render
