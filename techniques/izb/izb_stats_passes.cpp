#include "techniques/izb/izb_stats_passes.h"

#include "framework/graph/typed_pass.h"
#include "framework/render/readback.h"

namespace shadowlab::izb {

using graph::Usage;

std::vector<std::pair<std::string, graph::ImageHandle>> addStatistics(
    IzbFrame& f, const IzbPipelines& pipes, const Lists& lists, const gpu::Buffer& statsHost) {
    graph::RenderGraph& g = f.graph;
    struct StatsData {
        graph::BufferHandle stats;
        graph::ImageHandle lengths;
    };
    graph::BufferHandle statsBuf = g.createBuffer("izb.stats", {sizeof(ListStats)});
    graph::BufferHandle zeroed =
        graph::addTypedPass<StatsData>(
            g, "izb.stats.clear", graph::PassKind::Transfer,
            [&](graph::PassBuilder& b, StatsData& d) {
                d.stats = b.write(statsBuf, Usage::TransferDst, graph::Contents::Discard);
            },
            [](const StatsData& d, graph::PassContext& c) {
                vkCmdFillBuffer(c.commandBuffer(), c.buffer(d.stats), 0, VK_WHOLE_SIZE, 0u);
            })
            .stats;
    const bool compact = (f.pc.size.w & kFlagCompact) != 0;
    const StatsData counted = graph::addTypedPass<StatsData>(
        g, "izb.stats", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, StatsData& d) {
            b.read(lists.head, Usage::Storage);
            if (!compact) b.read(lists.nodes, Usage::Storage);
            d.stats = b.write(zeroed, Usage::Storage);
            d.lengths =
                b.write(g.createImage("izb.listLength", {f.grid(), f.grid(), 1, kDebugFormat}),
                        Usage::Storage, graph::Contents::Discard);
        },
        [&pipes, compact, lists, f](const StatsData& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            const gpu::Pipeline& p = pipes.stats;
            p.bind(cmd);
            // The compact layout's lengths come from the offsets alone.
            p.pushBuffer(cmd, 1, kSsbo, c.buffer(compact ? lists.head : lists.nodes));
            p.pushBuffer(cmd, 2, kSsbo, c.buffer(d.stats));
            p.pushImage(cmd, 3, kImage, c.imageView(d.lengths), VK_IMAGE_LAYOUT_GENERAL);
            // Every layer's grid (fit = cascades) adds to the same statistics.
            const VkDeviceSize texels = f.texelBytes();
            for (uint32_t l = 0; l < f.layers; ++l) {
                if (f.layers > 1)
                    p.pushBuffer(cmd, 0, kSsbo, c.buffer(lists.head), l * texels, texels);
                else
                    p.pushBuffer(cmd, 0, kSsbo, c.buffer(lists.head));
                const IzbPush pc = f.layerPush(l);
                p.pushConstants(cmd, &pc, sizeof pc);
                vkCmdDispatch(cmd, gpu::groupCount(pc.size.x, 64), pc.size.x,
                              1);  // a row per texel row
            }
        });
    render::addBufferReadback(g, counted.stats, statsHost);

    if ((f.pc.size.w & kFlagSpp32) != 0) return {{"list_length", counted.lengths}};
    struct DualityData {
        graph::ImageHandle image;
    };
    // The per-pixel view of a 32 spp pixel would need one length per sample: left out.
    graph::ImageHandle lengths = counted.lengths;
    graph::ImageHandle perPixel =
        graph::addTypedPass<DualityData>(
            g, "izb.stats.duality", graph::PassKind::Compute,
            [&](graph::PassBuilder& b, DualityData& d) {
                b.read(f.xform, Usage::Storage);
                b.read(f.route, Usage::Storage);
                b.read(f.gbuffer.position, Usage::Sampled);
                b.read(f.gbuffer.geoNormal, Usage::Sampled);
                // The lists as built: the traversal's unlinking comes after.
                b.read(lists.head, Usage::Storage);
                if (!compact) b.read(lists.nodes, Usage::Storage);
                d.image = b.write(
                    g.createImage("izb.pixelListLength", {f.width(), f.height(), 1, kDebugFormat}),
                    Usage::Storage, graph::Contents::Discard);
            },
            [&pipes, f, lists, compact](const DualityData& d, graph::PassContext& c) {
                VkCommandBuffer cmd = c.commandBuffer();
                const gpu::Pipeline& p = pipes.duality;
                p.bind(cmd);
                p.pushImage(cmd, 1, kTex, c.imageView(f.gbuffer.position), kRead, pipes.sampler);
                p.pushImage(cmd, 2, kTex, c.imageView(f.gbuffer.geoNormal), kRead, pipes.sampler);
                p.pushBuffer(cmd, 4, kSsbo, c.buffer(compact ? lists.head : lists.nodes));
                p.pushImage(cmd, 5, kImage, c.imageView(d.image), VK_IMAGE_LAYOUT_GENERAL);
                // Every pixel in its own layer (the build's routing), in one dispatch.
                p.pushBuffer(cmd, 0, kSsbo, c.buffer(f.xform));
                p.pushBuffer(cmd, 3, kSsbo, c.buffer(lists.head));
                p.pushBuffer(cmd, 6, kSsbo, c.buffer(f.route));
                const IzbPush pc = f.layerPush(0);
                p.pushConstants(cmd, &pc, sizeof pc);
                vkCmdDispatch(cmd, gpu::groupCount(f.width(), 8), gpu::groupCount(f.height(), 8),
                              1);
            })
            .image;
    return {{"list_length", lengths}, {"pixel_list_length", perPixel}};
}

std::vector<std::pair<std::string, graph::ImageHandle>> addMaskImages(IzbFrame& f,
                                                                      const IzbPipelines& pipes,
                                                                      graph::BufferHandle masks) {
    graph::RenderGraph& g = f.graph;
    struct MaskData {
        graph::ImageHandle low, high;
    };
    const MaskData out = graph::addTypedPass<MaskData>(
        g, "izb.mask", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, MaskData& d) {
            b.read(masks, Usage::Storage);
            graph::ImageDesc desc{f.width(), f.height(), 1, kDebugFormat};
            d.low = b.write(g.createImage("izb.maskLow", desc), Usage::Storage,
                            graph::Contents::Discard);
            d.high = b.write(g.createImage("izb.maskHigh", desc), Usage::Storage,
                             graph::Contents::Discard);
        },
        [&pipes, masks, pc = f.pc](const MaskData& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            const gpu::Pipeline& p = pipes.maskImage;
            p.bind(cmd);
            p.pushBuffer(cmd, 0, kSsbo, c.buffer(masks));
            p.pushImage(cmd, 1, kImage, c.imageView(d.low), VK_IMAGE_LAYOUT_GENERAL);
            p.pushImage(cmd, 2, kImage, c.imageView(d.high), VK_IMAGE_LAYOUT_GENERAL);
            p.pushConstants(cmd, &pc, sizeof pc);
            vkCmdDispatch(cmd, gpu::groupCount(pc.size.y, 8), gpu::groupCount(pc.size.z, 8), 1);
        });
    return {{"mask_low", out.low}, {"mask_high", out.high}};
}

}  // namespace shadowlab::izb
