#include "framework/render/caster_culling.h"
#include "framework/render/render_interface.h"

#include <algorithm>

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"
#include "shaders/caster_cull_comp.h"

namespace shadowlab::render {

namespace {
constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}  // namespace

std::vector<CasterCluster> makeClusters(const render::GpuScene& gpuScene, uint32_t triangles) {
    std::vector<CasterCluster> out;
    const auto& draws = gpuScene.draws();
    size_t d = 0;
    // GpuScene makes one draw per mesh with indices, in mesh order.
    for (const scene::Mesh& m : gpuScene.scene().meshes) {
        if (m.indices.empty()) continue;
        const render::DrawRange& r = draws.at(d++);
        for (uint32_t first = 0; first < r.indexCount; first += 3 * triangles) {
            const uint32_t count = std::min(3 * triangles, r.indexCount - first);
            scene::Bounds b;
            for (uint32_t i = first; i < first + count; ++i) b.extend(m.positions[m.indices[i]]);
            CasterCluster c;
            c.firstIndex = r.firstIndex + first;
            c.indexCount = count;
            c.vertexOffset = r.vertexOffset;
            c.lo = glm::vec4(b.min, 0.0f);
            c.hi = glm::vec4(b.max, 0.0f);
            out.push_back(c);
        }
    }
    return out;
}

CasterCulling::CasterCulling(gpu::Device& device, const render::GpuScene& scene,
                             uint32_t clusterTriangles) {
    const std::vector<CasterCluster> clusters = makeClusters(scene, clusterTriangles);
    m_count = uint32_t(clusters.size());
    m_clusters = gpu::Buffer(device, std::max<size_t>(clusters.size(), 1) * sizeof(CasterCluster),
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
    if (!clusters.empty())
        m_clusters.upload(clusters.data(), clusters.size() * sizeof(CasterCluster));
    m_pipeline = gpu::createComputePipeline(device, kCasterCullCompSpv, sizeof(CullPush));
}

CullResult CasterCulling::add(graph::RenderGraph& g, graph::BufferHandle xforms, uint32_t views,
                              graph::BufferHandle active, const glm::vec3& sceneOffset,
                              const std::string& name, bool frustumTest,
                              bool viewAsInstance) const {
    using graph::Usage;
    struct Data {
        graph::BufferHandle commands, stats;
    };
    graph::BufferHandle clusters = g.importBuffer(name + ".clusters", {m_clusters.size()},
                                                  {m_clusters.handle(), m_clusters.usage()});
    graph::BufferHandle commands = g.createBuffer(
        name + ".commands",
        {std::max<VkDeviceSize>(VkDeviceSize(views) * m_count, 1) * 5 * sizeof(uint32_t)});
    graph::BufferHandle stats = g.createBuffer(name + ".stats", {VkDeviceSize(views) * 8});
    struct Cleared {
        graph::BufferHandle stats;
    };
    stats = graph::addTypedPass<Cleared>(
                g, name + ".clear", graph::PassKind::Transfer,
                [&](graph::PassBuilder& b, Cleared& d) {
                    d.stats = b.write(stats, Usage::TransferDst, graph::Contents::Discard);
                },
                [](const Cleared& d, graph::PassContext& c) {
                    vkCmdFillBuffer(c.commandBuffer(), c.buffer(d.stats), 0, VK_WHOLE_SIZE, 0u);
                })
                .stats;
    const CullPush pc{
        glm::vec4(sceneOffset, 0.0f),
        glm::uvec4(m_count, views, (active.valid() ? 1u : 0u) | (viewAsInstance ? 2u : 0u),
                   frustumTest ? 0u : 1u)};
    Data out = graph::addTypedPass<Data>(
        g, name, graph::PassKind::Compute,
        [&](graph::PassBuilder& b, Data& d) {
            b.read(clusters, Usage::Storage);
            b.read(xforms, Usage::Storage);
            if (active.valid()) b.read(active, Usage::Storage);
            d.commands = b.write(commands, Usage::Storage, graph::Contents::Discard);
            d.stats = b.write(stats, Usage::Storage);
        },
        [this, clusters, xforms, active, pc](const Data& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            m_pipeline.bind(cmd);
            m_pipeline.pushBuffer(cmd, 0, kSsbo, c.buffer(clusters));
            m_pipeline.pushBuffer(cmd, 1, kSsbo, c.buffer(xforms));
            // Without an active buffer the binding holds the transforms: valid, never read.
            m_pipeline.pushBuffer(cmd, 2, kSsbo, c.buffer(active.valid() ? active : xforms));
            m_pipeline.pushBuffer(cmd, 3, kSsbo, c.buffer(d.commands));
            m_pipeline.pushBuffer(cmd, 4, kSsbo, c.buffer(d.stats));
            m_pipeline.pushConstants(cmd, &pc, sizeof pc);
            if (pc.counts.x > 0)
                vkCmdDispatch(cmd, gpu::groupCount(pc.counts.x, 64), pc.counts.y, 1);
        });
    return {out.commands, out.stats};
}

}  // namespace shadowlab::render
