// The virtual shadow map's passes (vsm_technique.h): page marking and the pool's allocation,
// the casters binned to the new pages, the apply through the page table, and the texel-density
// statistics. The frame's order is VsmTechnique::addPasses's (vsm_technique.cpp).

#include "framework/graph/typed_pass.h"
#include "framework/render/gbuffer_pass.h"
#include "framework/render/readback.h"
#include "framework/render/shade_pass.h"
#include "techniques/vsm/vsm_technique.h"

namespace shadowlab::vsm {

namespace {
using graph::Usage;
using shadowmap::FilterKind;
}  // namespace

// The allocation shader's bindings (vsm_alloc.comp); `request` at binding 3.
void VsmTechnique::bindAlloc(VkCommandBuffer cmd, graph::PassContext& c, const Bufs& d,
                             graph::BufferHandle request) const {
    m_alloc.bind(cmd);
    m_alloc.pushBuffer(cmd, 0, kSsbo, m_levels.handle());
    m_alloc.pushBuffer(cmd, 3, kSsbo, c.buffer(request));
    m_alloc.pushBuffer(cmd, 5, kSsbo, c.buffer(d.table));
    m_alloc.pushBuffer(cmd, 6, kSsbo, c.buffer(d.state));
    m_alloc.pushBuffer(cmd, 7, kSsbo, c.buffer(d.free));
    m_alloc.pushBuffer(cmd, 8, kSsbo, c.buffer(d.dirty));
    m_alloc.pushBuffer(cmd, 9, kSsbo, m_moved.handle());
    m_alloc.pushBuffer(cmd, 16, kSsbo, c.buffer(d.owner));
    m_alloc.pushBuffer(cmd, 17, kSsbo, c.buffer(d.requests));
}

// COMPACT, SETTLE, RELEASE, GRANT (coarsest level first: the fallback), SETTLE, GRANT (the
// rest), SETTLE, EVICT, GRANT, SETTLE (vsm_alloc.comp); INIT first on the first frame. The
// grants run over the listed requests (an indirect dispatch SETTLE writes).
void VsmTechnique::recordAlloc(graph::PassContext& c, const Bufs& d, VsmPush pc, bool init) const {
    VkCommandBuffer cmd = c.commandBuffer();
    bindAlloc(cmd, c, d, d.request);
    const uint32_t slots = m_levelCount * pc.pages.x * pc.pages.x;
    const uint32_t last = m_levelCount - 1;
    auto run = [&](uint32_t mode, uint32_t w, uint32_t count) {
        pc.frame.z = mode;
        pc.frame.w = w;
        m_alloc.pushConstants(cmd, &pc, sizeof pc);
        if (mode == VSM_ALLOC_GRANT)
            vkCmdDispatchIndirect(cmd, c.buffer(d.state), offsetof(VsmState, grantDispatch));
        else
            vkCmdDispatch(cmd, gpu::groupCount(count, 64), 1, 1);
        computeBarrier(cmd);
    };
    if (init) run(VSM_ALLOC_INIT, 0, m_poolPages);
    run(VSM_ALLOC_COMPACT, 0, slots);
    run(VSM_ALLOC_SETTLE, 0, 1);
    run(VSM_ALLOC_RELEASE, 0, m_poolPages);
    run(VSM_ALLOC_GRANT, (last << 8) | (last + 1), 0);
    run(VSM_ALLOC_SETTLE, 0, 1);
    run(VSM_ALLOC_GRANT, last, 0);
    run(VSM_ALLOC_SETTLE, 0, 1);
    run(VSM_ALLOC_EVICT, 0, m_poolPages);
    run(VSM_ALLOC_GRANT, 0x10000u | (last + 1), 0);
    run(VSM_ALLOC_SETTLE, 0, 1);
}

Bufs VsmTechnique::importBuffers(graph::RenderGraph& g, uint64_t requestBytes) const {
    auto imp = [&](const char* name, const gpu::Buffer& b) {
        return g.importBuffer(name, {b.size()}, {b.handle(), b.usage()});
    };
    Bufs b;
    b.state = imp("vsm.state", m_state);
    b.table = imp("vsm.table", m_table);
    b.free = imp("vsm.free", m_free);
    b.dirty = imp("vsm.dirty", m_dirty);
    b.pairs = imp("vsm.pairs", m_pairs);
    b.owner = imp("vsm.owner", m_owner);
    b.request = g.createBuffer("vsm.request", {requestBytes});
    b.requests = g.createBuffer("vsm.requests", {requestBytes});
    return b;
}

VsmPush VsmTechnique::framePush(const shadow::FrameContext& ctx) const {
    const uint32_t h = ctx.view.height;
    VsmPush pc{};
    pc.size = glm::uvec4(ctx.view.width, h, m_layout.virtualTexels, m_layout.pageTexels);
    pc.pages = glm::uvec4(m_layout.pagesPerSide(), m_levelCount, m_poolPages, m_tilesPerRow);
    pc.frame = glm::uvec4(m_frame, m_invalidate ? 1u : 0u, 0u, 0u);
    const float reach = m_filter.reach();
    pc.params =
        glm::vec4(m_filter.normalOffset * reach, m_filter.tapParameter(),
                  2.0f * std::tan(0.5f * ctx.view.camera.fovY) / float(h) / m_texelsPerFootprint,
                  m_filter.kind == FilterKind::Hard ? 0.0f : std::ceil(reach));
    pc.sceneOffset = glm::vec4(ctx.view.sceneOffset, m_filter.receiverPlane ? 1.0f : 0.0f);
    pc.fit = glm::uvec4(m_fitSteps, 0u, 0u, 0u);
    return pc;
}

Bufs VsmTechnique::addMarkAndAlloc(shadow::FrameContext& ctx, Bufs in, const VsmPush& pc) {
    graph::RenderGraph& g = ctx.graph;
    const bool init = m_needInit;
    // The frame's counters and requests start at 0; the first frame also empties the table.
    Bufs cleared = graph::addTypedPass<Bufs>(
        g, "vsm.frame", graph::PassKind::Transfer,
        [&](graph::PassBuilder& b, Bufs& d) {
            d = in;
            d.request = b.write(in.request, Usage::TransferDst, graph::Contents::Discard);
            d.state = b.write(in.state, Usage::TransferDst);
            d.table = b.write(in.table, Usage::TransferDst);
        },
        [init](const Bufs& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            vkCmdFillBuffer(cmd, c.buffer(d.request), 0, VK_WHOLE_SIZE, 0u);
            if (init) {
                vkCmdFillBuffer(cmd, c.buffer(d.state), 0, VK_WHOLE_SIZE, 0u);
                vkCmdFillBuffer(cmd, c.buffer(d.table), 0, VK_WHOLE_SIZE, 0u);
            } else {
                vkCmdFillBuffer(cmd, c.buffer(d.state), VSM_FRAME_COUNTERS_FIRST * 4,
                                VSM_FRAME_COUNTERS_COUNT * 4, 0u);
                vkCmdFillBuffer(cmd, c.buffer(d.state), VSM_STEP_PAGES_FIRST * 4, VSM_FIT_STEPS * 4,
                                0u);
            }
        });
    const render::GBuffer gb = ctx.gbuffer;
    const uint32_t w = ctx.view.width, h = ctx.view.height;
    Bufs marked = graph::addTypedPass<Bufs>(
        g, "vsm.mark", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, Bufs& d) {
            d = cleared;
            b.read(gb.position, Usage::Sampled);
            b.read(gb.geoNormal, Usage::Sampled);
            d.request = b.write(cleared.request, Usage::Storage);
        },
        [this, gb, pc, w, h](const Bufs& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            m_mark.bind(cmd);
            m_mark.pushBuffer(cmd, 0, kSsbo, m_levels.handle());
            m_mark.pushImage(cmd, 1, kTex, c.imageView(gb.position), kRead, m_sampler);
            m_mark.pushImage(cmd, 2, kTex, c.imageView(gb.geoNormal), kRead, m_sampler);
            m_mark.pushBuffer(cmd, 3, kSsbo, c.buffer(d.request));
            m_mark.pushBuffer(cmd, 4, kSsbo, m_light.handle());
            m_mark.pushConstants(cmd, &pc, sizeof pc);
            vkCmdDispatch(cmd, gpu::groupCount(w, 8), gpu::groupCount(h, 8), 1);
        });
    return graph::addTypedPass<Bufs>(
        g, "vsm.alloc", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, Bufs& d) {
            d = marked;
            b.read(marked.request, Usage::Storage);
            d.state = b.write(marked.state, Usage::Storage);
            d.table = b.write(marked.table, Usage::Storage);
            d.free = b.write(marked.free, Usage::Storage);
            d.dirty = b.write(marked.dirty, Usage::Storage);
            d.owner = b.write(marked.owner, Usage::Storage);
            d.requests = b.write(marked.requests, Usage::Storage, graph::Contents::Discard);
        },
        [this, pc, init](const Bufs& d, graph::PassContext& c) { recordAlloc(c, d, pc, init); });
}

Bufs VsmTechnique::addBin(shadow::FrameContext& ctx, Bufs in, VsmPush pc) {
    const render::SceneBuffers sb = ctx.sceneBuffers;
    const uint32_t triangles = m_triangles, capacity = m_pairCapacity;
    return graph::addTypedPass<Bufs>(
        ctx.graph, "vsm.bin", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, Bufs& d) {
            d = in;
            b.read(sb.vertices, Usage::Storage);
            b.read(sb.indices, Usage::Storage);
            b.read(in.table, Usage::Storage);
            b.read(in.dirty, Usage::Storage);
            // Bound for the SETTLE dispatch after the bins (vsm_alloc.comp), which reads none.
            for (graph::BufferHandle h : {in.free, in.owner, in.requests})
                b.read(h, Usage::Storage);
            d.state = b.write(in.state, Usage::Storage);
            d.pairs = b.write(in.pairs, Usage::Storage, graph::Contents::Discard);
        },
        [this, pc, sb, triangles, capacity](const Bufs& d, graph::PassContext& c) mutable {
            VkCommandBuffer cmd = c.commandBuffer();
            m_bin.bind(cmd);
            m_bin.pushBuffer(cmd, 0, kSsbo, m_levels.handle());
            m_bin.pushBuffer(cmd, 5, kSsbo, c.buffer(d.table));
            m_bin.pushBuffer(cmd, 6, kSsbo, c.buffer(d.state));
            m_bin.pushBuffer(cmd, 8, kSsbo, c.buffer(d.dirty));
            m_bin.pushBuffer(cmd, 10, kSsbo, c.buffer(d.pairs));
            m_bin.pushBuffer(cmd, 11, kSsbo, c.buffer(sb.indices));
            m_bin.pushBuffer(cmd, 12, kSsbo, c.buffer(sb.vertices));
            m_bin.pushBuffer(cmd, 13, kSsbo, m_drawTable.handle());
            pc.frame.w = triangles;
            m_bin.pushConstants(cmd, &pc, sizeof pc);
            const uint32_t groups = std::max(1u, gpu::groupCount(triangles, 64));
            vkCmdDispatch(cmd, std::min(groups, 65535u), gpu::groupCount(groups, 65535), 1);
            computeBarrier(cmd);
            // The draw commands from the pairs binned (SETTLE reads no request).
            bindAlloc(cmd, c, d, d.dirty);
            pc.frame.z = VSM_ALLOC_SETTLE;
            pc.frame.w = capacity;
            m_alloc.pushConstants(cmd, &pc, sizeof pc);
            vkCmdDispatch(cmd, 1, 1, 1);
        });
}

graph::ImageHandle VsmTechnique::addApply(shadow::FrameContext& ctx, Bufs bufs,
                                          graph::ImageHandle pool, const VsmPush& pc) {
    graph::RenderGraph& g = ctx.graph;
    const render::GBuffer gb = ctx.gbuffer;
    const uint32_t w = ctx.view.width, h = ctx.view.height;
    struct Applied {
        graph::ImageHandle vis;
        graph::BufferHandle state;
    };
    Applied applied = graph::addTypedPass<Applied>(
        g, "vsm.apply", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, Applied& d) {
            b.read(gb.position, Usage::Sampled);
            b.read(gb.geoNormal, Usage::Sampled);
            b.read(pool, Usage::Sampled);
            b.read(bufs.table, Usage::Storage);
            d.state = b.write(bufs.state, Usage::Storage);
            d.vis = b.write(g.createImage("visibility/vsm", {w, h, 1, render::kVisibilityFormat}),
                            Usage::Storage, graph::Contents::Discard);
        },
        [this, gb, pc, w, h, pool, table = bufs.table](const Applied& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            m_apply.bind(cmd);
            m_apply.pushBuffer(cmd, 0, kSsbo, m_levels.handle());
            m_apply.pushImage(cmd, 1, kTex, c.imageView(gb.position), kRead, m_sampler);
            m_apply.pushImage(cmd, 2, kTex, c.imageView(gb.geoNormal), kRead, m_sampler);
            m_apply.pushBuffer(cmd, 4, kSsbo, m_light.handle());
            m_apply.pushBuffer(cmd, 5, kSsbo, c.buffer(table));
            m_apply.pushBuffer(cmd, 6, kSsbo, c.buffer(d.state));
            m_apply.pushImage(cmd, 14, kTex, c.imageView(pool), kRead, m_sampler);
            m_apply.pushImage(cmd, 15, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, c.imageView(d.vis),
                              VK_IMAGE_LAYOUT_GENERAL, VK_NULL_HANDLE);
            m_apply.pushConstants(cmd, &pc, sizeof pc);
            vkCmdDispatch(cmd, gpu::groupCount(w, 8), gpu::groupCount(h, 8), 1);
        });
    render::addBufferReadback(g, applied.state, m_stateHost);
    return applied.vis;
}

// vsm.stats: samples per pool texel counted, then read per pixel (vsm_density.comp).
graph::ImageHandle VsmTechnique::addDensity(shadow::FrameContext& ctx, const Bufs& bufs,
                                            VsmPush pc) {
    const graph::BufferHandle table = bufs.table, state = bufs.state;
    graph::RenderGraph& g = ctx.graph;
    const render::GBuffer gb = ctx.gbuffer;
    const uint32_t w = ctx.view.width, h = ctx.view.height;
    struct Data {
        graph::BufferHandle counts;
        graph::ImageHandle image;
    };
    return graph::addTypedPass<Data>(
               g, "vsm.density", graph::PassKind::Compute,
               [&](graph::PassBuilder& b, Data& d) {
                   b.read(gb.position, Usage::Sampled);
                   b.read(gb.geoNormal, Usage::Sampled);
                   b.read(table, Usage::Storage);
                   b.read(state, Usage::Storage);
                   d.counts = b.write(g.createBuffer("vsm.density.counts", {m_poolBytes}),
                                      Usage::Storage, graph::Contents::Discard);
                   d.image =
                       b.write(g.createImage("vsm.texel_density", {w, h, 1, VK_FORMAT_R32_SFLOAT}),
                               Usage::Storage, graph::Contents::Discard);
               },
               [this, gb, pc, w, h, table, state](const Data& d, graph::PassContext& c) mutable {
                   VkCommandBuffer cmd = c.commandBuffer();
                   vkCmdFillBuffer(cmd, c.buffer(d.counts), 0, VK_WHOLE_SIZE, 0u);
                   VkMemoryBarrier m{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr,
                                     VK_ACCESS_TRANSFER_WRITE_BIT,
                                     VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
                   vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                                        VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &m, 0, nullptr,
                                        0, nullptr);
                   m_density->bind(cmd);
                   m_density->pushBuffer(cmd, 0, kSsbo, m_levels.handle());
                   m_density->pushImage(cmd, 1, kTex, c.imageView(gb.position), kRead, m_sampler);
                   m_density->pushImage(cmd, 2, kTex, c.imageView(gb.geoNormal), kRead, m_sampler);
                   m_density->pushBuffer(cmd, 4, kSsbo, m_light.handle());
                   m_density->pushBuffer(cmd, 5, kSsbo, c.buffer(table));
                   m_density->pushBuffer(cmd, 6, kSsbo, c.buffer(state));
                   m_density->pushBuffer(cmd, 18, kSsbo, c.buffer(d.counts));
                   m_density->pushImage(cmd, 19, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                        c.imageView(d.image), VK_IMAGE_LAYOUT_GENERAL,
                                        VK_NULL_HANDLE);
                   for (uint32_t mode = 0; mode < 2; ++mode) {
                       pc.frame.z = mode;
                       m_density->pushConstants(cmd, &pc, sizeof pc);
                       vkCmdDispatch(cmd, gpu::groupCount(w, 8), gpu::groupCount(h, 8), 1);
                       if (mode == 0) computeBarrier(cmd);
                   }
               })
        .image;
}

}  // namespace shadowlab::vsm
