#include "techniques/izb/izb_lists.h"

#include <algorithm>

#include "framework/graph/typed_pass.h"

namespace shadowlab::izb {

namespace {
using graph::Usage;

// Records one of the per-pixel build shaders (they share a binding layout): the layers'
// light transforms and the G-buffer samplers at bindings 0-2, `buffers` from binding 3 on, one
// invocation per pixel. The linked build also takes the routing (f.route) after `buffers`:
// every pixel goes into its own layer's lists in the same dispatch.
void dispatchPerPixel(const gpu::Pipeline& p, graph::PassContext& c, const IzbFrame& f,
                      const IzbPipelines& pipes, std::initializer_list<graph::BufferHandle> buffers,
                      bool routed = false) {
    VkCommandBuffer cmd = c.commandBuffer();
    p.bind(cmd);
    p.pushBuffer(cmd, 0, kSsbo, c.buffer(f.xform));
    p.pushImage(cmd, 1, kTex, c.imageView(f.gbuffer.position), kRead, pipes.sampler);
    p.pushImage(cmd, 2, kTex, c.imageView(f.gbuffer.geoNormal), kRead, pipes.sampler);
    uint32_t binding = 3;
    for (graph::BufferHandle h : buffers) p.pushBuffer(cmd, binding++, kSsbo, c.buffer(h));
    if (routed) p.pushBuffer(cmd, binding, kSsbo, c.buffer(f.route));
    const IzbPush pc = f.layerPush(0);
    p.pushConstants(cmd, &pc, sizeof pc);
    vkCmdDispatch(cmd, gpu::groupCount(f.width(), 8), gpu::groupCount(f.height(), 8), 1);
}

void readSamples(graph::PassBuilder& b, const IzbFrame& f) {
    b.read(f.xform, Usage::Storage);
    if (f.route.valid()) b.read(f.route, Usage::Storage);
    b.read(f.gbuffer.position, Usage::Sampled);
    b.read(f.gbuffer.geoNormal, Usage::Sampled);
}

struct Cleared {
    graph::BufferHandle perTexel, maxDepth, counters;
};

// Zeroes the per-texel buffer (linked heads or compact counts), the farthest depths and the
// counters: 0 is both the empty list and "no sample" for the culling prepass.
Cleared addClear(IzbFrame& f, const char* perTexelName, VkDeviceSize texelBytes) {
    graph::RenderGraph& g = f.graph;
    return graph::addTypedPass<Cleared>(
        g, "izb.clear", graph::PassKind::Transfer,
        [&](graph::PassBuilder& b, Cleared& d) {
            d.perTexel = b.write(g.createBuffer(perTexelName, {texelBytes}), Usage::TransferDst,
                                 graph::Contents::Discard);
            d.maxDepth = b.write(g.createBuffer("izb.maxDepth", {texelBytes}), Usage::TransferDst,
                                 graph::Contents::Discard);
            d.counters = b.write(g.createBuffer("izb.counters", {sizeof(IzbCounters)}),
                                 Usage::TransferDst, graph::Contents::Discard);
        },
        [](const Cleared& d, graph::PassContext& c) {
            for (graph::BufferHandle h : {d.perTexel, d.maxDepth, d.counters})
                vkCmdFillBuffer(c.commandBuffer(), c.buffer(h), 0, VK_WHOLE_SIZE, 0u);
        });
}
}  // namespace

VkDeviceSize ListBytes::largest() const {
    return std::max({head, nodes, maxDepth, shadowed, slots, counts});
}

ListBytes listBytes(const ListShape& s) {
    const VkDeviceSize texels = VkDeviceSize(s.grid) * s.grid * s.layers;
    const VkDeviceSize pixels = VkDeviceSize(s.width) * s.height;
    ListBytes b;
    b.maxDepth = texels * 4;
    // 32 spp: per pixel its mask and its footprint's crease levels (izb_footprint.glsl).
    b.shadowed = pixels * (s.spp32 ? 8 : 4);
    if (s.layout == Layout::Linked) {
        b.head = texels * 4;
        // 1 spp: next pointers only (index = pixel); 32 spp: a pool of {pixel, next}.
        b.nodes = s.spp32 ? s.poolNodes * kPoolNodeBytes : pixels * 4;
    } else {
        b.counts = texels * 4;
        b.head = (texels + 1) * 4;  // offsets, with the total at the end
        b.slots = pixels * 8;       // texel and rank per sample
        b.nodes = pixels * 16;      // shadow-ray origin + pixel
    }
    return b;
}

Lists addLinkedBuild(IzbFrame& f, const IzbPipelines& pipes) {
    graph::RenderGraph& g = f.graph;
    const ListBytes bytes = listBytes({Layout::Linked, f.grid(), f.width(), f.height(),
                                       (f.pc.size.w & kFlagSpp32) != 0, f.layers, f.poolNodes});
    Cleared cleared = addClear(f, "izb.head", bytes.head);
    return graph::addTypedPass<Lists>(
        g, "izb.build", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, Lists& d) {
            readSamples(b, f);
            d.head = b.write(cleared.perTexel, Usage::Storage);
            d.maxDepth = b.write(cleared.maxDepth, Usage::Storage);
            d.counters = b.write(cleared.counters, Usage::Storage);
            d.nodes = b.write(g.createBuffer("izb.next", {bytes.nodes}), Usage::Storage,
                              graph::Contents::Discard);
            d.shadowed = b.write(g.createBuffer("izb.shadowed", {bytes.shadowed}), Usage::Storage,
                                 graph::Contents::Discard);
        },
        [f, &pipes](const Lists& d, graph::PassContext& c) {
            dispatchPerPixel(pipes.build, c, f, pipes,
                             {d.head, d.nodes, d.maxDepth, d.shadowed, d.counters}, true);
        });
}

Lists addCompactBuild(IzbFrame& f, const IzbPipelines& pipes, const render::PrefixSum& scan) {
    graph::RenderGraph& g = f.graph;
    const ListBytes bytes = listBytes({Layout::Compact, f.grid(), f.width(), f.height()});
    Cleared cleared = addClear(f, "izb.count", bytes.counts);
    struct Counted {
        graph::BufferHandle counts, slots, maxDepth, shadowed, counters;
    };
    const Counted counted = graph::addTypedPass<Counted>(
        g, "izb.build.count", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, Counted& d) {
            readSamples(b, f);
            d.counts = b.write(cleared.perTexel, Usage::Storage);
            d.maxDepth = b.write(cleared.maxDepth, Usage::Storage);
            d.counters = b.write(cleared.counters, Usage::Storage);
            d.slots = b.write(g.createBuffer("izb.slots", {bytes.slots}), Usage::Storage,
                              graph::Contents::Discard);
            d.shadowed = b.write(g.createBuffer("izb.shadowed", {bytes.shadowed}), Usage::Storage,
                                 graph::Contents::Discard);
        },
        [f, &pipes](const Counted& d, graph::PassContext& c) {
            dispatchPerPixel(pipes.count, c, f, pipes,
                             {d.counts, d.slots, d.maxDepth, d.shadowed, d.counters});
        });
    graph::BufferHandle offsets =
        scan.add(g, counted.counts, f.grid() * f.grid(), "izb.build.scan");
    struct Scattered {
        graph::BufferHandle nodes;
    };
    graph::BufferHandle slots = counted.slots;
    graph::BufferHandle nodes =
        graph::addTypedPass<Scattered>(
            g, "izb.build.scatter", graph::PassKind::Compute,
            [&](graph::PassBuilder& b, Scattered& d) {
                readSamples(b, f);
                b.read(offsets, Usage::Storage);
                b.read(slots, Usage::Storage);
                d.nodes = b.write(g.createBuffer("izb.nodes", {bytes.nodes}), Usage::Storage,
                                  graph::Contents::Discard);
            },
            [f, &pipes, offsets, slots](const Scattered& d, graph::PassContext& c) {
                dispatchPerPixel(pipes.scatter, c, f, pipes, {offsets, slots, d.nodes});
            })
            .nodes;
    return {offsets, nodes, counted.maxDepth, counted.shadowed, counted.counters};
}

}  // namespace shadowlab::izb
