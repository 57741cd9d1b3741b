#include "techniques/izb/izb_work_passes.h"

#include "framework/graph/typed_pass.h"
#include "framework/render/readback.h"
#include "techniques/izb/izb_work.h"

namespace shadowlab::izb {

using graph::Usage;

namespace {
constexpr VkDeviceSize kGroupHeaderBytes = 16;  // capacity, 3 words of padding

uint32_t warpTiles(uint32_t grid, uint32_t layers) {
    const uint32_t x = (grid + kIzbWarpTileW - 1) / kIzbWarpTileW;
    const uint32_t y = (grid + kIzbWarpTileH - 1) / kIzbWarpTileH;
    return x * y * layers;
}
}  // namespace

VkDeviceSize workGroupBytes(uint32_t capacity) {
    return kGroupHeaderBytes + VkDeviceSize(capacity) * sizeof(IzbGroupSlot);
}

WorkBuffers addWorkLengths(IzbFrame& f, const IzbPipelines& pipes, const Lists& lists,
                           uint32_t capacity) {
    graph::RenderGraph& g = f.graph;
    const VkDeviceSize tileBytes = VkDeviceSize(warpTiles(f.grid(), f.layers)) * 4;
    const bool compact = (f.pc.size.w & kFlagCompact) != 0;
    WorkBuffers w = graph::addTypedPass<WorkBuffers>(
        g, "izb.work.clear", graph::PassKind::Transfer,
        [&](graph::PassBuilder& b, WorkBuffers& d) {
            auto zeroed = [&](const char* name, VkDeviceSize bytes) {
                return b.write(g.createBuffer(name, {bytes}), Usage::TransferDst,
                               graph::Contents::Discard);
            };
            d.counters = zeroed("izb.work.counters", sizeof(IzbWorkCounters));
            d.groups = zeroed("izb.work.groups", workGroupBytes(capacity));
            d.tileNodes = zeroed("izb.work.tileNodes", tileBytes);
            d.tileCost = zeroed("izb.work.tileCost", tileBytes);
        },
        [capacity](const WorkBuffers& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            for (graph::BufferHandle h : {d.counters, d.groups, d.tileNodes, d.tileCost})
                vkCmdFillBuffer(cmd, c.buffer(h), 0, VK_WHOLE_SIZE, 0u);
            // The group buffer's header: its capacity (one fill of one word after the zeroes).
            VkMemoryBarrier2 order{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
            order.srcStageMask = order.dstStageMask = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
            order.srcAccessMask = order.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
            VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
            dep.memoryBarrierCount = 1;
            dep.pMemoryBarriers = &order;
            vkCmdPipelineBarrier2(cmd, &dep);
            vkCmdFillBuffer(cmd, c.buffer(d.groups), 0, 4, capacity);
        });
    const VkDeviceSize lengthBytes = f.texelBytes() * f.layers;
    struct LengthData {
        graph::BufferHandle lengths, tileNodes;
    };
    const LengthData len = graph::addTypedPass<LengthData>(
        g, "izb.work.lengths", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, LengthData& d) {
            b.read(lists.head, Usage::Storage);
            if (!compact) b.read(lists.nodes, Usage::Storage);
            d.lengths = b.write(g.createBuffer("izb.work.lengths", {lengthBytes}), Usage::Storage,
                                graph::Contents::Discard);
            d.tileNodes = b.write(w.tileNodes, Usage::Storage);
        },
        [&pipes, lists, compact, f](const LengthData& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            const gpu::Pipeline& p = pipes.workLengths;
            p.bind(cmd);
            p.pushBuffer(cmd, 0, kSsbo, c.buffer(lists.head));
            p.pushBuffer(cmd, 1, kSsbo, c.buffer(compact ? lists.head : lists.nodes));
            p.pushBuffer(cmd, 2, kSsbo, c.buffer(d.lengths));
            p.pushBuffer(cmd, 3, kSsbo, c.buffer(d.tileNodes));
            const IzbPush pc = f.layerPush(0);
            p.pushConstants(cmd, &pc, sizeof pc);
            vkCmdDispatch(cmd, gpu::groupCount(f.grid(), 64), f.grid(), f.layers);
        });
    w.lengths = len.lengths;
    w.tileNodes = len.tileNodes;
    return w;
}

std::vector<std::pair<std::string, graph::ImageHandle>> addWorkReduce(IzbFrame& f,
                                                                      const IzbPipelines& pipes,
                                                                      const WorkBuffers& work,
                                                                      uint32_t capacity,
                                                                      const gpu::Buffer& host) {
    graph::RenderGraph& g = f.graph;
    struct ReduceData {
        graph::BufferHandle counters, tileCost;
    };
    const ReduceData reduced = graph::addTypedPass<ReduceData>(
        g, "izb.work.reduce", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, ReduceData& d) {
            b.read(work.groups, Usage::Storage);
            d.counters = b.write(work.counters, Usage::Storage);
            d.tileCost = b.write(work.tileCost, Usage::Storage);
        },
        [&pipes, groups = work.groups, capacity, pc = f.layerPush(0)](const ReduceData& d,
                                                                      graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            const gpu::Pipeline& p = pipes.workReduce;
            p.bind(cmd);
            p.pushBuffer(cmd, 0, kSsbo, c.buffer(d.counters));
            p.pushBuffer(cmd, 1, kSsbo, c.buffer(groups));
            p.pushBuffer(cmd, 2, kSsbo, c.buffer(d.tileCost));
            p.pushConstants(cmd, &pc, sizeof pc);
            // Rows of at most 65535 workgroups of 64 slots.
            const uint32_t workgroups = gpu::groupCount(capacity, 64);
            const uint32_t rows = gpu::groupCount(workgroups, 65535);
            vkCmdDispatch(cmd, gpu::groupCount(workgroups, rows), rows, 1);
        });
    render::addBufferReadback(g, reduced.counters, host);
    if ((f.pc.size.w & kFlagSpp32) != 0) return {};  // one share per sample would be needed
    struct PixelData {
        graph::ImageHandle image;
    };
    const graph::ImageHandle image =
        graph::addTypedPass<PixelData>(
            g, "izb.work.pixels", graph::PassKind::Compute,
            [&](graph::PassBuilder& b, PixelData& d) {
                b.read(f.xform, Usage::Storage);
                b.read(f.route, Usage::Storage);
                b.read(f.gbuffer.position, Usage::Sampled);
                b.read(f.gbuffer.geoNormal, Usage::Sampled);
                b.read(reduced.tileCost, Usage::Storage);
                b.read(work.tileNodes, Usage::Storage);
                d.image = b.write(
                    g.createImage("izb.pixelWarpSteps", {f.width(), f.height(), 1, kDebugFormat}),
                    Usage::Storage, graph::Contents::Discard);
            },
            [&pipes, f, cost = reduced.tileCost, nodes = work.tileNodes](const PixelData& d,
                                                                         graph::PassContext& c) {
                VkCommandBuffer cmd = c.commandBuffer();
                const gpu::Pipeline& p = pipes.workPixels;
                p.bind(cmd);
                p.pushBuffer(cmd, 0, kSsbo, c.buffer(f.xform));
                p.pushImage(cmd, 1, kTex, c.imageView(f.gbuffer.position), kRead, pipes.sampler);
                p.pushImage(cmd, 2, kTex, c.imageView(f.gbuffer.geoNormal), kRead, pipes.sampler);
                p.pushBuffer(cmd, 3, kSsbo, c.buffer(cost));
                p.pushBuffer(cmd, 4, kSsbo, c.buffer(nodes));
                p.pushImage(cmd, 5, kImage, c.imageView(d.image), VK_IMAGE_LAYOUT_GENERAL);
                p.pushBuffer(cmd, 6, kSsbo, c.buffer(f.route));
                const IzbPush pc = f.layerPush(0);
                p.pushConstants(cmd, &pc, sizeof pc);
                vkCmdDispatch(cmd, gpu::groupCount(f.width(), 8), gpu::groupCount(f.height(), 8),
                              1);
            })
            .image;
    return {{"pixel_warp_steps", image}};
}

}  // namespace shadowlab::izb
