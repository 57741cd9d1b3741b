#include "techniques/izb/izb_compute_traversal.h"

#include <stdexcept>

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"
#include "framework/render/draw_table.h"
#include "framework/render/readback.h"
#include "techniques/izb/izb_traverse_passes.h"

namespace shadowlab::izb {

using graph::Usage;

ComputeDraws makeComputeDraws(const render::GpuScene& scene) {
    const render::DrawTable table = render::makeDrawTable(scene);  // the draws, in order
    ComputeDraws d{table.words, table.triangles};
    d.words[0].z = kQueueChunks;
    return d;
}

namespace {

struct TileMaps {
    graph::BufferHandle fine, coarse;
};

// Every binding of izb_traverse.comp (both phases have the same).
void bindAll(const gpu::Pipeline& p, VkCommandBuffer cmd, graph::PassContext& c, const IzbFrame& f,
             const IzbPipelines& pipes, bool linked, const Lists& d, const render::SceneBuffers& sb,
             const ComputeInputs& in, graph::BufferHandle queue, const TileMaps& tiles) {
    bindWalk(p, cmd, c, f, pipes, linked, d, sb);
    p.pushBuffer(cmd, 14, kSsbo, c.buffer(sb.indices));
    p.pushBuffer(cmd, 15, kSsbo, c.buffer(sb.vertices));
    p.pushBuffer(cmd, 16, kSsbo, c.buffer(d.maxDepth));
    p.pushBuffer(cmd, 17, kSsbo, c.buffer(in.draws));
    p.pushBuffer(cmd, 18, kSsbo, c.buffer(queue));
    // Phase 0 reads the layers' activity and the coarse tiles, phase 1 the fine tiles.
    const std::pair<uint32_t, graph::BufferHandle> phaseBuffers[] = {
        {19, in.active}, {20, tiles.fine}, {21, tiles.coarse}};
    for (const auto& [binding, buffer] : phaseBuffers)
        if (p.declares(binding)) p.pushBuffer(cmd, binding, kSsbo, c.buffer(buffer));
}

graph::BufferHandle addQueueClear(graph::RenderGraph& g, uint32_t chunks) {
    struct QueueData {
        graph::BufferHandle queue;
    };
    return graph::addTypedPass<QueueData>(
               g, "izb.traverse.clear", graph::PassKind::Transfer,
               [&](graph::PassBuilder& b, QueueData& d) {
                   d.queue = b.write(g.createBuffer("izb.traverse.queue", {queueBytes(chunks)}),
                                     Usage::TransferDst, graph::Contents::Discard);
               },
               [](const QueueData& d, graph::PassContext& c) {
                   // The header only: the items below count are written before they are read.
                   vkCmdFillBuffer(c.commandBuffer(), c.buffer(d.queue), 0, 16, 0u);
               })
        .queue;
}

uint32_t tilesPerSide(uint32_t grid, uint32_t side) {
    return (grid + side - 1) / side;
}

// izb.traverse.tiles: the farthest sample depth per fine and coarse tile of every layer.
TileMaps addTileMaps(IzbFrame& f, const IzbPipelines& pipes, graph::BufferHandle maxDepth) {
    graph::RenderGraph& g = f.graph;
    const uint32_t fine = tilesPerSide(f.grid(), IZB_COMPUTE_FINE);
    const uint32_t coarse = tilesPerSide(f.grid(), IZB_COMPUTE_COARSE);
    return graph::addTypedPass<TileMaps>(
        g, "izb.traverse.tiles", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, TileMaps& d) {
            b.read(maxDepth, Usage::Storage);
            const VkDeviceSize layers = f.layers;
            d.fine = b.write(g.createBuffer("izb.tiles.fine", {layers * fine * fine * 4}),
                             Usage::Storage, graph::Contents::Discard);
            d.coarse = b.write(g.createBuffer("izb.tiles.coarse", {layers * coarse * coarse * 4}),
                               Usage::Storage, graph::Contents::Discard);
        },
        [&pipes, maxDepth, coarse, pc = f.layerPush(0), layers = f.layers](const TileMaps& d,
                                                                           graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            const gpu::Pipeline& p = pipes.traverseTiles;
            p.bind(cmd);
            p.pushBuffer(cmd, 0, kSsbo, c.buffer(maxDepth));
            p.pushBuffer(cmd, 1, kSsbo, c.buffer(d.fine));
            p.pushBuffer(cmd, 2, kSsbo, c.buffer(d.coarse));
            p.pushConstants(cmd, &pc, sizeof pc);
            vkCmdDispatch(cmd, coarse, coarse, layers);
        });
}

}  // namespace

ComputeTraversal addComputeTraversal(IzbFrame& f, const IzbPipelines& pipes, Layout layout,
                                     const Lists& lists, const render::SceneBuffers& sb,
                                     const ComputeInputs& in) {
    graph::RenderGraph& g = f.graph;
    const bool linked = layout == Layout::Linked;
    const bool alpha = sb.hasAlpha();
    const graph::BufferHandle queueIn = addQueueClear(g, in.queueChunks);
    const TileMaps tiles = addTileMaps(f, pipes, lists.maxDepth);
    return graph::addTypedPass<ComputeTraversal>(
        g, "izb.traverse", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, ComputeTraversal& t) {
            Lists& d = t.lists;
            b.read(f.xform, Usage::Storage);
            if (linked) {
                b.read(f.gbuffer.position, Usage::Sampled);
                b.read(f.gbuffer.geoNormal, Usage::Sampled);
                d.head = b.write(lists.head, Usage::Storage);  // unlinking rewrites heads
            } else {
                b.read(lists.head, Usage::Storage);
                d.head = lists.head;
            }
            b.read(sb.vertices, Usage::Storage);
            b.read(sb.indices, Usage::Storage);
            if (alpha)
                for (graph::BufferHandle h : {sb.alphaMaterials, sb.alphaTexels, sb.alphaVertices})
                    b.read(h, Usage::Storage);
            b.read(lists.maxDepth, Usage::Storage);
            b.read(in.draws, Usage::Storage);
            b.read(in.active, Usage::Storage);
            b.read(tiles.fine, Usage::Storage);
            b.read(tiles.coarse, Usage::Storage);
            if (f.lut.valid()) b.read(f.lut, Usage::Storage);
            t.queue = b.write(queueIn, Usage::Storage);
            d.nodes = b.write(lists.nodes, Usage::Storage);
            d.shadowed = b.write(lists.shadowed, Usage::Storage);
            d.counters = b.write(lists.counters, Usage::Storage);
            d.maxDepth = lists.maxDepth;
        },
        [f, &pipes, linked, alpha, sb, in, tiles](const ComputeTraversal& t,
                                                  graph::PassContext& c) {
            const Lists& d = t.lists;
            VkCommandBuffer cmd = c.commandBuffer();
            const IzbPush pc = f.layerPush(0);
            for (int phase : {0, 1}) {
                if (phase == 1) {
                    // Phase 1 reads the queue phase 0 wrote, and walks the same lists.
                    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr,
                                            VK_ACCESS_SHADER_WRITE_BIT,
                                            VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
                    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0,
                                         nullptr, 0, nullptr);
                }
                const gpu::Pipeline& p = pipes.computeTraversal(alpha, phase);
                p.bind(cmd);
                bindAll(p, cmd, c, f, pipes, linked, d, sb, in, t.queue, tiles);
                p.pushConstants(cmd, &pc, sizeof pc);
                if (phase == 0) {
                    // A lane per triangle, in rows of at most kRow workgroups (x limit 65535).
                    constexpr uint32_t kRow = 4096;
                    const uint32_t groups = gpu::groupCount(std::max(in.triangles, 1u), 64);
                    vkCmdDispatch(cmd, std::min(groups, kRow), gpu::groupCount(groups, kRow),
                                  f.layers);
                } else {
                    vkCmdDispatch(cmd, kQueueGroups, 1, 1);  // persistent: they share the queue
                }
            }
        });
}

ComputeTraverser::ComputeTraverser(gpu::Device& device) : m_device(device) {
    const uint32_t ones[8] = {1, 1, 1, 1, 1, 1, 1, 1};  // at least the layers a fitting has
    m_allActive = gpu::Buffer(device, sizeof ones, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                              gpu::MemoryUse::Upload);
    m_allActive.upload(ones, sizeof ones);
    m_queueHost =
        gpu::Buffer(device, 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
}

Lists ComputeTraverser::add(IzbFrame& f, const IzbPipelines& pipes, Layout layout,
                            const Lists& lists, const render::GpuScene& scene,
                            const render::SceneBuffers& sceneBuffers, graph::BufferHandle active) {
    graph::RenderGraph& g = f.graph;
    if (m_scene != &scene) {
        const ComputeDraws table = makeComputeDraws(scene);
        const VkDeviceSize bytes = table.words.size() * sizeof(glm::uvec4);
        m_draws = gpu::Buffer(m_device, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                              gpu::MemoryUse::Upload);
        m_draws.upload(table.words.data(), bytes);
        m_scene = &scene;
        m_triangles = table.triangles;
    }
    // The previous frame completed (counters() ran): its readers of the header are done.
    m_frameQueueChunks = m_queueChunks;
    constexpr VkDeviceSize kCapacityOffset = 2 * sizeof(uint32_t);  // the header's z
    m_draws.upload(&m_frameQueueChunks, sizeof m_frameQueueChunks, kCapacityOffset);
    ComputeInputs in;
    in.draws = g.importBuffer("izb.draws", {m_draws.size()}, {m_draws.handle(), m_draws.usage()});
    in.active = active.valid() ? active
                               : g.importBuffer("izb.allActive", {m_allActive.size()},
                                                {m_allActive.handle(), m_allActive.usage()});
    in.triangles = m_triangles;
    in.queueChunks = m_frameQueueChunks;
    const ComputeTraversal t = addComputeTraversal(f, pipes, layout, lists, sceneBuffers, in);
    render::addBufferReadback(g, t.queue, m_queueHost);
    return t.lists;
}

void ComputeTraverser::addCounters(std::map<std::string, double>& c) const {
    uint32_t queue[4];
    m_queueHost.download(queue, sizeof queue);
    c["traverse_queue_tiles"] = queue[0];
    c["traverse_queue_spills"] = queue[1];
    c["bytes_traverse_queue"] = double(queueBytes(m_frameQueueChunks));
    const VkDeviceSize limit = m_device.features().maxStorageBufferRange;
    while (uint64_t(queue[0]) * 2 > m_queueChunks && queueBytes(m_queueChunks * 2) <= limit)
        m_queueChunks *= 2;
}

}  // namespace shadowlab::izb
