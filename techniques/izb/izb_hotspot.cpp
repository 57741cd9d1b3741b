#include "techniques/izb/izb_hotspot.h"

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"

namespace shadowlab::izb {

using graph::Usage;

glm::uvec2 hotspotTiling(uint32_t grid) {
    const uint32_t side = (grid + kHotspotTilesPerRow - 1) / kHotspotTilesPerRow;
    return {side, (grid + side - 1) / side};
}

HotspotLayers addHotspot(IzbFrame& f, const IzbPipelines& pipes, float threshold) {
    graph::RenderGraph& g = f.graph;
    const glm::uvec2 tiles = hotspotTiling(f.grid());
    IzbPush pc = f.pc;
    pc.layer = glm::vec4(float(tiles.x), float(tiles.y), threshold, kHotspotMarginTexels);
    struct Counted {
        graph::BufferHandle route, texels;
    };
    const VkDeviceSize routeBytes = sizeof(IzbRouteHeader) + VkDeviceSize(tiles.y) * tiles.y * 4;
    const Counted cleared = graph::addTypedPass<Counted>(
        g, "izb.hotspot.clear", graph::PassKind::Transfer,
        [&](graph::PassBuilder& b, Counted& d) {
            d.route = b.write(g.createBuffer("izb.route", {routeBytes}), Usage::TransferDst,
                              graph::Contents::Discard);
            d.texels = b.write(g.createBuffer("izb.hotspot.texelCount", {f.texelBytes()}),
                               Usage::TransferDst, graph::Contents::Discard);
        },
        [](const Counted& d, graph::PassContext& c) {
            for (graph::BufferHandle h : {d.route, d.texels})
                vkCmdFillBuffer(c.commandBuffer(), c.buffer(h), 0, VK_WHOLE_SIZE, 0u);
        });
    const graph::BufferHandle counted =
        graph::addTypedPass<Counted>(
            g, "izb.hotspot.count", graph::PassKind::Compute,
            [&](graph::PassBuilder& b, Counted& d) {
                b.read(f.xform, Usage::Storage);
                b.read(f.gbuffer.position, Usage::Sampled);
                b.read(f.gbuffer.geoNormal, Usage::Sampled);
                d.route = b.write(cleared.route, Usage::Storage);
                d.texels = b.write(cleared.texels, Usage::Storage);
            },
            [&pipes, f, pc](const Counted& d, graph::PassContext& c) {
                VkCommandBuffer cmd = c.commandBuffer();
                const gpu::Pipeline& p = pipes.hotspotCount;
                p.bind(cmd);
                p.pushBuffer(cmd, 0, kSsbo, c.buffer(f.xform));
                p.pushImage(cmd, 1, kTex, c.imageView(f.gbuffer.position), kRead, pipes.sampler);
                p.pushImage(cmd, 2, kTex, c.imageView(f.gbuffer.geoNormal), kRead, pipes.sampler);
                p.pushBuffer(cmd, 3, kSsbo, c.buffer(d.route));
                p.pushBuffer(cmd, 4, kSsbo, c.buffer(d.texels));
                p.pushConstants(cmd, &pc, sizeof pc);
                vkCmdDispatch(cmd, gpu::groupCount(f.width(), 8), gpu::groupCount(f.height(), 8),
                              1);
            })
            .route;
    HotspotLayers out;
    struct Setup {
        graph::BufferHandle route, xforms, found;
    };
    const Setup s = graph::addTypedPass<Setup>(
        g, "izb.hotspot.setup", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, Setup& d) {
            b.read(f.xform, Usage::Storage);
            d.route = b.write(counted, Usage::Storage);
            d.xforms = b.write(g.createBuffer("izb.hotspot.xforms", {2 * sizeof(LightXform)}),
                               Usage::Storage, graph::Contents::Discard);
            d.found = b.write(g.createBuffer("izb.hotspot.found", {16}), Usage::Storage,
                              graph::Contents::Discard);
        },
        [&pipes, xform = f.xform, pc](const Setup& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            const gpu::Pipeline& p = pipes.hotspotSetup;
            p.bind(cmd);
            p.pushBuffer(cmd, 0, kSsbo, c.buffer(xform));
            p.pushBuffer(cmd, 1, kSsbo, c.buffer(d.route));
            p.pushBuffer(cmd, 2, kSsbo, c.buffer(d.xforms));
            p.pushBuffer(cmd, 3, kSsbo, c.buffer(d.found));
            p.pushConstants(cmd, &pc, sizeof pc);
            vkCmdDispatch(cmd, 1, 1, 1);
        });
    out.xforms = s.xforms;
    out.route = s.route;
    out.found = s.found;
    return out;
}

}  // namespace shadowlab::izb
