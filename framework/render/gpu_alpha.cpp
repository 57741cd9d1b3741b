#include "framework/render/gpu_alpha.h"

#include <algorithm>
#include <cstring>

namespace shadowlab::render {

namespace {

// The table entry of one material; texelWord is filled in by the caller.
AlphaMaterial alphaMaterial(const scene::Material& m, const scene::AlphaTexture* texture) {
    AlphaMaterial a{};
    a.baseAlpha = m.baseAlpha;
    a.cutoff = scene::alphaCutoffOf(m);
    a.textured = texture ? 1u : 0u;
    a.width = texture ? texture->width : 0u;
    a.height = texture ? texture->height : 0u;
    a.wrapU = uint32_t(m.wrapU);
    a.wrapV = uint32_t(m.wrapV);
    return a;
}

}  // namespace

GpuAlpha::GpuAlpha(gpu::Device& device, const scene::Scene& scene,
                   const std::vector<int32_t>& vertexOffsets, size_t vertexCount) {
    // Which materials an alpha-tested mesh with UVs uses, and so which textures are needed.
    std::vector<bool> textured(scene.materials.size(), false);
    std::vector<AlphaVertex> vertices(vertexCount, AlphaVertex{});
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const scene::Mesh& mesh = scene.meshes[i];
        if (mesh.material >= scene.materials.size() || vertexOffsets[i] < 0) continue;
        AlphaVertex* first = vertices.data() + vertexOffsets[i];
        for (size_t v = 0; v < mesh.positions.size(); ++v) first[v].material = mesh.material;
        const scene::Material& m = scene.materials[mesh.material];
        if (!scene::alphaTested(m) || m.alphaTexture < 0 ||
            size_t(m.alphaTexture) >= scene.alphaTextures.size() ||
            mesh.uvs.size() != mesh.positions.size())
            continue;
        textured[mesh.material] = true;
        for (size_t v = 0; v < mesh.uvs.size(); ++v) first[v].uv = mesh.uvs[v];
    }
    std::vector<int64_t> wordOf(scene.alphaTextures.size(), -1);  // texture -> first word
    std::vector<uint32_t> words;
    m_table.resize(scene.materials.size());
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        const scene::Material& m = scene.materials[i];
        const scene::AlphaTexture* t =
            textured[i] && !scene.alphaTextures[size_t(m.alphaTexture)].alpha.empty()
                ? &scene.alphaTextures[size_t(m.alphaTexture)]
                : nullptr;
        m_table[i] = alphaMaterial(m, t);
        if (!t) continue;
        int64_t& first = wordOf[size_t(m.alphaTexture)];
        if (first < 0) {
            first = int64_t(words.size());
            words.resize(words.size() + (t->alpha.size() + 3) / 4, 0u);
            std::memcpy(words.data() + first, t->alpha.data(), t->alpha.size());  // little-endian
            ++m_textures;
        }
        m_table[i].texelWord = uint32_t(first);
    }
    if (words.empty()) words.push_back(0u);  // a buffer is never empty
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    m_materials = gpu::Buffer(device, m_table.size() * sizeof(AlphaMaterial), usage,
                              gpu::MemoryUse::DeviceLocal, "the alpha-tested materials");
    m_texels = gpu::Buffer(device, words.size() * 4, usage, gpu::MemoryUse::DeviceLocal,
                           "the alpha textures");
    m_vertices = gpu::Buffer(device, vertices.size() * sizeof(AlphaVertex), usage,
                             gpu::MemoryUse::DeviceLocal, "the alpha-tested meshes' UVs");
    m_materials.upload(m_table.data(), m_materials.size());
    m_texels.upload(words.data(), m_texels.size());
    m_vertices.upload(vertices.data(), m_vertices.size());
}

}  // namespace shadowlab::render
