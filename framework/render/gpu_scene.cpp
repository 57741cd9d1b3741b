#include "framework/render/gpu_scene.h"

#include <stdexcept>

#include "framework/gpu/device.h"

namespace shadowlab::render {

GpuScene::GpuScene(gpu::Device& device, const scene::Scene& scene) : m_scene(scene) {
    size_t vertexCount = 0, indexCount = 0;
    for (const scene::Mesh& m : scene.meshes) {
        vertexCount += m.positions.size();
        indexCount += m.indices.size();
    }
    if (indexCount == 0)
        throw std::runtime_error("scene '" + scene.name + "' contains no triangles");
    if (vertexCount > 0x7fffffffu || indexCount > 0xffffffffu) {
        throw std::runtime_error("scene '" + scene.name + "' is too large for 32-bit indices");
    }
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    vertices.reserve(vertexCount);
    indices.reserve(indexCount);
    std::vector<int32_t> vertexOffsets;  // per mesh; -1: not drawn
    for (const scene::Mesh& m : scene.meshes) {
        vertexOffsets.push_back(m.indices.empty() ? -1 : int32_t(vertices.size()));
        if (m.indices.empty()) continue;
        DrawRange d;
        d.firstIndex = static_cast<uint32_t>(indices.size());
        d.indexCount = static_cast<uint32_t>(m.indices.size());
        d.vertexOffset = static_cast<int32_t>(vertices.size());
        d.material = m.material;
        d.alphaTested =
            m.material < scene.materials.size() && scene::alphaTested(scene.materials[m.material]);
        for (size_t i = 0; i < m.positions.size(); ++i) {
            glm::vec3 n = i < m.normals.size() ? m.normals[i] : glm::vec3(0.0f, 1.0f, 0.0f);
            vertices.push_back({m.positions[i], n});
        }
        indices.insert(indices.end(), m.indices.begin(), m.indices.end());
        m_draws.push_back(d);
    }
    m_triangles = static_cast<uint32_t>(indices.size() / 3);
    VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    m_vertices = gpu::Buffer(device, vertices.size() * sizeof(Vertex),
                             usage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::DeviceLocal,
                             "the scene's vertex buffer");
    m_indices = gpu::Buffer(device, indices.size() * sizeof(uint32_t),
                            usage | VK_BUFFER_USAGE_INDEX_BUFFER_BIT, gpu::MemoryUse::DeviceLocal,
                            "the scene's index buffer");
    m_vertices.upload(vertices.data(), m_vertices.size());
    m_indices.upload(indices.data(), m_indices.size());
    if (scene.hasAlphaMasked()) m_alpha.emplace(device, scene, vertexOffsets, vertices.size());
    if (hasColorTextures(scene)) m_color.emplace(device, scene, vertexOffsets, vertices.size());
}

}  // namespace shadowlab::render
