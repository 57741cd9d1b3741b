#include "techniques/izb/izb_traverse_passes.h"

#include <vector>

#include "framework/graph/typed_pass.h"
#include "framework/render/light_depth_pass.h"
#include "framework/render/shade_pass.h"

namespace shadowlab::izb {

using graph::Usage;

void bindWalk(const gpu::Pipeline& p, VkCommandBuffer cmd, graph::PassContext& c, const IzbFrame& f,
              const IzbPipelines& pipes, bool linked, const Lists& d,
              const render::SceneBuffers& sb) {
    p.pushBuffer(cmd, 0, kSsbo, c.buffer(f.xform));
    if (linked) {
        p.pushImage(cmd, 1, kTex, c.imageView(f.gbuffer.position), kRead, pipes.sampler);
        p.pushBuffer(cmd, 2, kSsbo, c.buffer(d.head));
        p.pushBuffer(cmd, 3, kSsbo, c.buffer(d.nodes));
        p.pushBuffer(cmd, 4, kSsbo, c.buffer(d.shadowed));
        p.pushImage(cmd, 5, kTex, c.imageView(f.gbuffer.geoNormal), kRead, pipes.sampler);
        p.pushBuffer(cmd, 6, kSsbo, c.buffer(d.counters));
        if (f.lut.valid()) p.pushBuffer(cmd, 7, kSsbo, c.buffer(f.lut));
    } else {
        p.pushBuffer(cmd, 1, kSsbo, c.buffer(d.head));
        p.pushBuffer(cmd, 2, kSsbo, c.buffer(d.nodes));
        p.pushBuffer(cmd, 3, kSsbo, c.buffer(d.shadowed));
        p.pushBuffer(cmd, 4, kSsbo, c.buffer(d.counters));
    }
    if (sb.hasAlpha()) {
        p.pushBuffer(cmd, 11, kSsbo, c.buffer(sb.alphaMaterials));
        p.pushBuffer(cmd, 12, kSsbo, c.buffer(sb.alphaTexels));
        p.pushBuffer(cmd, 13, kSsbo, c.buffer(sb.alphaVertices));
    }
}

graph::ImageHandle addCullPrepass(IzbFrame& f, const Lists& lists, bool cull) {
    graph::RenderGraph& g = f.graph;
    struct DepthData {
        graph::ImageHandle depth;
    };
    const uint32_t grid = f.grid(), layers = f.layers;
    return graph::addTypedPass<DepthData>(
               g, "izb.cull", graph::PassKind::Transfer,
               [&](graph::PassBuilder& b, DepthData& d) {
                   if (cull) b.read(lists.maxDepth, Usage::TransferSrc);
                   d.depth = b.write(
                       g.createImage("izb.lightDepth", {grid, grid, layers, kLightDepthFormat}),
                       Usage::TransferDst, graph::Contents::Discard);
               },
               [cull, maxDepth = lists.maxDepth, grid, layers](const DepthData& d,
                                                               graph::PassContext& c) {
                   VkCommandBuffer cmd = c.commandBuffer();
                   constexpr auto kLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
                   if (cull) {
                       // The farthest depths are D32 values already (in [0, 1]: copyable
                       // into a depth aspect): a copy, not a full-grid draw writing
                       // gl_FragDepth (53 ms at 4096^2 on lavapipe).
                       // One region per layer: layer l's depths follow layer l - 1's.
                       std::vector<VkBufferImageCopy> regions(layers);
                       for (uint32_t l = 0; l < layers; ++l) {
                           regions[l].bufferOffset = VkDeviceSize(l) * grid * grid * 4;
                           regions[l].imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, l, 1};
                           regions[l].imageExtent = {grid, grid, 1};
                       }
                       vkCmdCopyBufferToImage(cmd, c.buffer(maxDepth), c.image(d.depth), kLayout,
                                              layers, regions.data());
                   } else {
                       VkClearDepthStencilValue one{1.0f, 0};
                       VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, layers};
                       vkCmdClearDepthStencilImage(cmd, c.image(d.depth), kLayout, &one, 1, &range);
                   }
               })
        .depth;
}

Lists addTraversal(IzbFrame& f, const IzbPipelines& pipes, Layout layout, const Lists& lists,
                   graph::ImageHandle lightDepth, const render::GpuScene& scene,
                   const render::SceneBuffers& sb, gpu::PipelineStatsQuery* fragments,
                   const LayerDraws* layerDraws, WorkBuffers* work) {
    graph::RenderGraph& g = f.graph;
    const bool linked = layout == Layout::Linked;
    struct Traversed {
        Lists lists;
        WorkBuffers work;
    };
    const WorkBuffers workIn = work ? *work : WorkBuffers{};
    const Traversed out = graph::addTypedPass<Traversed>(
        g, "izb.traverse", graph::PassKind::Graphics,
        [&](graph::PassBuilder& b, Traversed& t) {
            Lists& d = t.lists;
            if (work) {
                t.work = workIn;
                t.work.counters = b.write(workIn.counters, Usage::Storage);
                t.work.groups = b.write(workIn.groups, Usage::Storage);
                if (linked) b.read(workIn.lengths, Usage::Storage);
            }
            b.read(f.xform, Usage::Storage);
            if (linked) {
                b.read(f.gbuffer.position, Usage::Sampled);
                b.read(f.gbuffer.geoNormal, Usage::Sampled);
                d.head = b.write(lists.head, Usage::Storage);  // unlinking rewrites heads
            } else {
                b.read(lists.head, Usage::Storage);  // offsets never change
                d.head = lists.head;
            }
            b.read(sb.vertices, Usage::Vertex);
            b.read(sb.indices, Usage::Index);
            if (sb.hasAlpha())
                for (graph::BufferHandle h : {sb.alphaMaterials, sb.alphaTexels, sb.alphaVertices})
                    b.read(h, Usage::Storage);
            b.read(lightDepth, Usage::DepthAttachment);
            if (f.lut.valid()) b.read(f.lut, Usage::Storage);
            if (layerDraws) b.read(layerDraws->indirect, Usage::Indirect);
            d.nodes = b.write(lists.nodes, Usage::Storage);
            d.shadowed = b.write(lists.shadowed, Usage::Storage);
            d.counters = b.write(lists.counters, Usage::Storage);
            d.maxDepth = lists.maxDepth;
        },
        [f, &pipes, linked, lightDepth, sb, &scene, fragments,
         draws = layerDraws ? *layerDraws : LayerDraws{}](const Traversed& t,
                                                          graph::PassContext& c) {
            const Lists& d = t.lists;
            VkCommandBuffer cmd = c.commandBuffer();
            // Query resets are not allowed inside a rendering instance.
            if (fragments) fragments->reset(cmd);
            if (fragments) fragments->begin(cmd);
            // Every layer in one rendering instance: instance l of a triangle covers layer l's
            // grid (the geometry stage routes it with gl_Layer), with that layer's transform
            // and heads; the shaders see one grid, as without layers.
            render::beginSquareDepthRendering(cmd, c.imageView(lightDepth), f.grid(),
                                              render::DepthTarget::ReadOnly, f.layers);
            const bool alpha = sb.hasAlpha();
            const gpu::Pipeline& p = pipes.traversal(alpha);
            p.bind(cmd);
            bindWalk(p, cmd, c, f, pipes, linked, d, sb);
            if (t.work.counters.valid()) {
                p.pushBuffer(cmd, 8, kSsbo, c.buffer(t.work.counters));
                p.pushBuffer(cmd, 9, kSsbo, c.buffer(t.work.groups));
                if (linked) p.pushBuffer(cmd, 10, kSsbo, c.buffer(t.work.lengths));
            }
            const IzbPush pc = f.layerPush(0);
            p.pushConstants(cmd, &pc, sizeof pc);
            VkDeviceSize zero = 0;
            VkBuffer vb = c.buffer(sb.vertices);
            vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
            vkCmdBindIndexBuffer(cmd, c.buffer(sb.indices), 0, VK_INDEX_TYPE_UINT32);
            if (draws.indirect.valid()) {
                // Clusters culled against each layer's frustum (none in an empty layer), each
                // command's first instance its layer: all layers in one multi-draw.
                constexpr uint32_t kStride = sizeof(VkDrawIndexedIndirectCommand);
                const uint32_t count = f.layers * draws.perLayer;
                if (draws.multiDraw) {
                    vkCmdDrawIndexedIndirect(cmd, c.buffer(draws.indirect), 0, count, kStride);
                } else {
                    for (uint32_t k = 0; k < count; ++k)
                        vkCmdDrawIndexedIndirect(cmd, c.buffer(draws.indirect), k * kStride, 1,
                                                 kStride);
                }
            } else {
                // Every triangle in every layer; the geometry stage drops what misses a grid.
                for (const render::DrawRange& r : scene.draws())
                    vkCmdDrawIndexed(cmd, r.indexCount, f.layers, r.firstIndex, r.vertexOffset, 0);
            }
            vkCmdEndRendering(cmd);
            if (fragments) fragments->end(cmd);
        });
    if (work) *work = out.work;
    return out.lists;
}

graph::ImageHandle addResolve(IzbFrame& f, const IzbPipelines& pipes,
                              graph::BufferHandle shadowed) {
    graph::RenderGraph& g = f.graph;
    struct VisData {
        graph::ImageHandle vis;
    };
    return graph::addTypedPass<VisData>(
               g, "izb.resolve", graph::PassKind::Compute,
               [&](graph::PassBuilder& b, VisData& d) {
                   b.read(shadowed, Usage::Storage);
                   d.vis = b.write(g.createImage("visibility/izb", {f.width(), f.height(), 1,
                                                                    render::kVisibilityFormat}),
                                   Usage::Storage, graph::Contents::Discard);
               },
               [&pipes, shadowed, pc = f.pc](const VisData& d, graph::PassContext& c) {
                   VkCommandBuffer cmd = c.commandBuffer();
                   pipes.resolve.bind(cmd);
                   pipes.resolve.pushBuffer(cmd, 0, kSsbo, c.buffer(shadowed));
                   pipes.resolve.pushImage(cmd, 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                           c.imageView(d.vis), VK_IMAGE_LAYOUT_GENERAL);
                   pipes.resolve.pushConstants(cmd, &pc, sizeof pc);
                   // 8x8 invocations of 4 pixels of a row (izb_resolve.comp): 32x8 pixels.
                   vkCmdDispatch(cmd, gpu::groupCount(pc.size.y, 32), gpu::groupCount(pc.size.z, 8),
                                 1);
               })
        .vis;
}

}  // namespace shadowlab::izb
