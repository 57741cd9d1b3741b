#include "framework/render/gpu_color.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "framework/gpu/device.h"

namespace shadowlab::render {

namespace {

// The mesh draws its material's loaded texture: a valid index, a non-empty texture, UVs.
bool drawsTexture(const scene::Scene& scene, const scene::Mesh& mesh) {
    if (mesh.material >= scene.materials.size()) return false;
    const int t = scene.materials[mesh.material].colorTexture;
    return t >= 0 && size_t(t) < scene.colorTextures.size() &&
           !scene.colorTextures[size_t(t)].rgba.empty() && mesh.uvs.size() == mesh.positions.size();
}

}  // namespace

bool hasColorTextures(const scene::Scene& scene) {
    for (const scene::Mesh& m : scene.meshes)
        if (drawsTexture(scene, m)) return true;
    return false;
}

GpuColor::GpuColor(gpu::Device& device, const scene::Scene& scene,
                   const std::vector<int32_t>& vertexOffsets, size_t vertexCount) {
    std::vector<bool> used(scene.materials.size(), false);
    std::vector<glm::vec2> uvs(vertexCount, glm::vec2(0.0f));
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const scene::Mesh& mesh = scene.meshes[i];
        if (vertexOffsets[i] < 0 || !drawsTexture(scene, mesh)) continue;
        used[mesh.material] = true;
        std::memcpy(uvs.data() + vertexOffsets[i], mesh.uvs.data(),
                    mesh.uvs.size() * sizeof(glm::vec2));
    }
    std::vector<int64_t> wordOf(scene.colorTextures.size(), -1);  // texture -> first texel
    std::vector<uint32_t> words;
    m_table.assign(scene.materials.size(), ColorMaterial{});
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        if (!used[i]) continue;
        const scene::Material& m = scene.materials[i];
        const scene::ColorTexture& t = scene.colorTextures[size_t(m.colorTexture)];
        int64_t& first = wordOf[size_t(m.colorTexture)];
        if (first < 0) {
            first = int64_t(words.size());
            words.resize(words.size() + size_t(t.width) * t.height);
            std::memcpy(words.data() + first, t.rgba.data(), t.rgba.size());  // R in the low byte
            ++m_textures;
        }
        m_table[i] = {uint32_t(first),   1u, t.width, t.height, uint32_t(m.wrapU),
                      uint32_t(m.wrapV), 0u, 0u};
    }
    if (words.empty()) words.push_back(0u);  // a buffer is never empty
    const VkDeviceSize range = device.features().maxStorageBufferRange;
    if (range > 0 && words.size() * 4 > range)
        throw std::runtime_error("the base-colour textures need " +
                                 std::to_string(words.size() * 4 >> 20) + " MiB; device '" +
                                 device.info().name + "' binds at most " +
                                 std::to_string(range >> 20) + " MiB (maxStorageBufferRange)");
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    m_materials = gpu::Buffer(device, m_table.size() * sizeof(ColorMaterial), usage,
                              gpu::MemoryUse::DeviceLocal, "the base-colour materials");
    m_texels = gpu::Buffer(device, words.size() * 4, usage, gpu::MemoryUse::DeviceLocal,
                           "the base-colour textures");
    m_uvs = gpu::Buffer(device, uvs.size() * sizeof(glm::vec2), usage, gpu::MemoryUse::DeviceLocal,
                        "the textured meshes' UVs");
    m_materials.upload(m_table.data(), m_materials.size());
    m_texels.upload(words.data(), m_texels.size());
    m_uvs.upload(uvs.data(), m_uvs.size());
}

}  // namespace shadowlab::render
