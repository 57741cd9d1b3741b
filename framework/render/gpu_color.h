#pragma once
// A scene's base-colour textures on the device (color_interface.h's layout): the material
// table, the texels and per vertex its UV. GpuScene makes one only for a scene that loaded
// base-colour textures (scene::LoadOptions::colorTextureSide > 0) and only for the textures a
// mesh with UVs uses: the techniques never bind it, and a scene without it binds nothing more.

#include <cstdint>
#include <vector>

#include "framework/gpu/resources.h"
#include "framework/render/color_interface.h"
#include "framework/scene/scene.h"

namespace shadowlab::render {

class GpuColor {
  public:
    // vertexOffsets: per scene mesh, its first vertex in the GpuScene's vertex buffer (-1: not
    // drawn), vertexCount in all. Throws std::runtime_error with one sentence when the texels
    // exceed what the device lets one storage binding hold.
    GpuColor(gpu::Device& device, const scene::Scene& scene,
             const std::vector<int32_t>& vertexOffsets, size_t vertexCount);

    const gpu::Buffer& materials() const { return m_materials; }
    const gpu::Buffer& texels() const { return m_texels; }
    const gpu::Buffer& uvs() const { return m_uvs; }  // vec2 per vertex
    VkDeviceSize bytes() const { return m_materials.size() + m_texels.size() + m_uvs.size(); }
    size_t texturesUploaded() const { return m_textures; }
    const std::vector<ColorMaterial>& table() const { return m_table; }

  private:
    std::vector<ColorMaterial> m_table;
    gpu::Buffer m_materials, m_texels, m_uvs;
    size_t m_textures = 0;
};

// Whether GpuScene makes a GpuColor for `scene`: a mesh with UVs uses a loaded texture.
bool hasColorTextures(const scene::Scene& scene);

}  // namespace shadowlab::render
