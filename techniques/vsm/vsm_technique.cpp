// A virtual shadow map (as Unreal Engine 5 ships for sun shadows): clipmap levels of
// `vsm.virtual` texels per side for a directional light (mips of one map for a spot), in pages
// of `vsm.page` texels that exist only where the visible samples need them, rendered into a
// physical pool and cached between frames while the light and the casters that touch them
// stay still. Per frame: mark the pages the samples need (vsm.mark), allocate them from the
// pool (vsm.alloc), bin the triangles to the new pages (vsm.bin), draw those pages
// (vsm.render), and filter through the page table (vsm.apply). See docs/ARCHITECTURE.md,
// "Virtual shadow maps".

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"
#include "framework/render/draw_table.h"
#include "framework/render/light_depth_pass.h"
#include "framework/render/light_xform.h"
#include "framework/render/readback.h"
#include "framework/render/shade_pass.h"
#include "framework/shadow/registry.h"
#include "shaders/light_depth_alpha_frag.h"
#include "shaders/vsm_alloc_comp.h"
#include "shaders/vsm_apply_comp_hard.h"
#include "shaders/vsm_apply_comp_pcf.h"
#include "shaders/vsm_apply_comp_poisson.h"
#include "shaders/vsm_bin_comp.h"
#include "shaders/vsm_clear_vert.h"
#include "shaders/vsm_density_comp.h"
#include "shaders/vsm_mark_comp.h"
#include "shaders/vsm_render_vert_alpha.h"
#include "shaders/vsm_render_vert_opaque.h"
#include "techniques/shadowmap/map_filter.h"
#include "techniques/shadowmap/moment_maps.h"
#include "techniques/vsm/vsm_layout.h"
#include "techniques/vsm/vsm_technique.h"

namespace shadowlab::vsm {

namespace {

using graph::Usage;
using shadow::ParamDecl;
using shadowmap::FilterKind;
using Out = shadow::OutputDecl;

constexpr size_t kMaxMovedBoxes = 16;
// The (triangle, page) pair buffer starts at kPairsPerTriangle a triangle (at least kMinPairs)
// and grows to twice what a frame asked for; a frame that asked for more than it held misses
// casters, so it is counted (pairs_dropped) and every page is drawn again the next frame.
constexpr uint64_t kPairsPerTriangle = 8, kMinPairs = 1u << 18;

std::span<const uint32_t> applySpirv(FilterKind f) {
    switch (f) {
        case FilterKind::Hard:
            return kVsmApplyCompHardSpv;
        case FilterKind::Poisson:
            return kVsmApplyCompPoissonSpv;
        default:
            return kVsmApplyCompPcfSpv;
    }
}

bool powerOfTwo(int64_t v) {
    return v > 0 && (v & (v - 1)) == 0;
}

// The casters' pipeline; with the alpha test (a scene with alpha-tested meshes), the shadow
// map's fragment stage discards transparent texels.
gpu::Pipeline renderPipeline(gpu::Device& device, bool alpha) {
    gpu::GraphicsPipelineBuilder b(device);
    b.vertex(alpha ? std::span<const uint32_t>(kVsmRenderVertAlphaSpv)
                   : std::span<const uint32_t>(kVsmRenderVertOpaqueSpv))
        .depthFormat(VK_FORMAT_D32_SFLOAT)
        .depthTest(true, true, VK_COMPARE_OP_LESS)
        .depthClamp(device.features().depthClamp)
        .dynamicDepthBias(true)
        .pushConstantBytes(sizeof(VsmPush));
    if (alpha) b.fragment(kLightDepthAlphaFragSpv);
    return b.build();
}

}  // namespace

// Compute -> compute and indirect-command visibility between the dispatches of one pass.
void computeBarrier(VkCommandBuffer cmd) {
    VkMemoryBarrier m{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr,
                      VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT,
                      VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                          VK_ACCESS_INDIRECT_COMMAND_READ_BIT};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT,
                         0, 1, &m, 0, nullptr, 0, nullptr);
}

VsmTechnique::VsmTechnique(gpu::Device& device, const shadow::ParamSet& p)
    : m_device(device),
      m_filter(shadowmap::MapFilter::read(p)),
      m_poolPages(uint32_t(p.getInt("pool"))),
      m_cache(p.getBool("cache")),
      m_texelsPerFootprint(float(p.getFloat("density"))),
      m_fitSteps(uint32_t(p.getInt("fit"))) {
    m_layout.virtualTexels = uint32_t(p.getInt("virtual"));
    m_layout.pageTexels = uint32_t(p.getInt("page"));
    m_layout.levels = uint32_t(p.getInt("levels"));
    m_layout.extent = p.getFloat("extent");
    if (!powerOfTwo(m_layout.virtualTexels) || !powerOfTwo(m_layout.pageTexels))
        throw std::invalid_argument("vsm.virtual and vsm.page must be powers of two, got " +
                                    std::to_string(m_layout.virtualTexels) + " and " +
                                    std::to_string(m_layout.pageTexels));
    if (m_layout.pageTexels > m_layout.virtualTexels)
        throw std::invalid_argument("vsm.page (" + std::to_string(m_layout.pageTexels) +
                                    ") exceeds vsm.virtual (" +
                                    std::to_string(m_layout.virtualTexels) + ")");
    // A window of fewer pages is no window: the camera's page sits at index P / 2, so P >= 8
    // keeps at least 3 pages of the level's extent on each side of it.
    if (m_layout.pagesPerSide() < 8)
        throw std::invalid_argument(
            "vsm.virtual / vsm.page must be at least 8 pages per side, got " +
            std::to_string(m_layout.virtualTexels) + " / " + std::to_string(m_layout.pageTexels));
    if (!device.features().clipDistance)
        throw std::runtime_error(
            "the vsm technique needs clip distances (shaderClipDistance), "
            "which this device lacks");
    m_tilesPerRow = uint32_t(std::ceil(std::sqrt(double(m_poolPages))));
    const uint64_t atlas = uint64_t(m_tilesPerRow) * m_layout.pageTexels;
    if (atlas > device.features().maxImageDimension2D)
        throw std::runtime_error("vsm.pool=" + std::to_string(m_poolPages) + " pages of " +
                                 std::to_string(m_layout.pageTexels) + "^2 texels need a " +
                                 std::to_string(atlas) + "^2 atlas, beyond the device's " +
                                 std::to_string(device.features().maxImageDimension2D));
    const uint64_t p2 = uint64_t(m_layout.pagesPerSide()) * m_layout.pagesPerSide();
    const uint64_t tableBytes = uint64_t(VSM_MAX_LEVELS) * p2 * 16;
    m_poolBytes = atlas * atlas * 4;
    if (tableBytes > device.features().maxStorageBufferRange)
        throw std::runtime_error("vsm.virtual=" + std::to_string(m_layout.virtualTexels) +
                                 " with vsm.page=" + std::to_string(m_layout.pageTexels) +
                                 " needs a page table of " + std::to_string(tableBytes >> 20) +
                                 " MiB, beyond one storage buffer on this device");
    shadowmap::checkMapBytes(device, "vsm.pool=" + std::to_string(m_poolPages),
                             m_poolBytes + tableBytes);
    if (p.getBool("stats")) {
        if (m_poolBytes > device.features().maxStorageBufferRange)
            throw std::runtime_error("vsm.stats counts samples per pool texel, and the " +
                                     std::to_string(m_poolBytes >> 20) +
                                     " MiB of counts exceed one storage buffer on this device: "
                                     "give a smaller vsm.pool");
        m_density = gpu::createComputePipeline(device, kVsmDensityCompSpv, sizeof(VsmPush));
    }
    m_sampler = gpu::createNearestSampler(device);
    m_mark = gpu::createComputePipeline(device, kVsmMarkCompSpv, sizeof(VsmPush));
    m_alloc = gpu::createComputePipeline(device, kVsmAllocCompSpv, sizeof(VsmPush));
    m_bin = gpu::createComputePipeline(device, kVsmBinCompSpv, sizeof(VsmPush));
    m_apply = gpu::createComputePipeline(device, applySpirv(m_filter.kind), sizeof(VsmPush));
    m_clear = gpu::GraphicsPipelineBuilder(device)
                  .vertex(kVsmClearVertSpv)
                  .depthFormat(VK_FORMAT_D32_SFLOAT)
                  .depthTest(true, true, VK_COMPARE_OP_ALWAYS)
                  .pushConstantBytes(sizeof(VsmPush))
                  .build();
    m_render = renderPipeline(device, false);
    const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    const VkBufferUsageFlags filled = storage | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    m_table = gpu::Buffer(device, tableBytes, filled);
    m_state = gpu::Buffer(
        device, sizeof(VsmState),
        filled | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    m_free = gpu::Buffer(device, uint64_t(m_poolPages) * 4, storage);
    m_dirty = gpu::Buffer(device, uint64_t(m_poolPages) * 4, storage);
    m_owner = gpu::Buffer(device, uint64_t(m_poolPages) * 4, storage);
    m_pairs = gpu::Buffer(device, 8, storage);  // sized for the scene (prepareFrame)
    m_stateHost = gpu::Buffer(device, sizeof(VsmState), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              gpu::MemoryUse::Readback);
    m_levels =
        gpu::Buffer(device, sizeof(VsmLevel) * VSM_MAX_LEVELS, storage, gpu::MemoryUse::Upload);
    m_light = gpu::Buffer(device, sizeof(render::LightXform), storage, gpu::MemoryUse::Upload);
    m_moved = gpu::Buffer(device, sizeof(glm::vec4) * (kMaxMovedBoxes + 1), storage,
                          gpu::MemoryUse::Upload);
    gpu::ImageCreate pool;
    pool.width = pool.height = uint32_t(atlas);
    pool.format = VK_FORMAT_D32_SFLOAT;
    pool.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    pool.name = "the vsm.pool atlas";
    m_pool = gpu::Image(device, pool);
}

// The host's part of a frame: the epoch (a new one drops every page), the levels, the
// casters that moved, the scene's draw table.
void VsmTechnique::prepareFrame(const shadow::FrameContext& ctx) {
    const scene::Scene& scene = ctx.scene.scene();
    const scene::Bounds local = scene.bounds();
    const glm::dvec3 lo = glm::dvec3(local.min) + scene.origin;
    const glm::dvec3 hi = glm::dvec3(local.max) + scene.origin;
    m_invalidate = !m_cache || m_needInit || m_invalidate;
    const double pixelAngle = 2.0 * std::tan(0.5 * double(ctx.view.camera.fovY)) / ctx.view.height;
    if (!m_epoch || !(m_epoch->light == ctx.view.light) || m_epoch->pixelAngle != pixelAngle ||
        !epochHolds(*m_epoch, lo, hi)) {
        m_epoch = makeEpoch(ctx.view.light, lo, hi, m_layout, pixelAngle);
        m_invalidate = true;
    }
    std::vector<glm::vec4> moved = {glm::vec4(0.0f)};
    if (m_scene != &ctx.scene) {
        std::vector<MeshPrint> prints = meshPrints(scene);
        auto boxes = movedBoxes(*m_epoch, m_prints, prints, kMaxMovedBoxes);
        if (!boxes)
            m_invalidate = true;
        else
            moved.insert(moved.end(), boxes->begin(), boxes->end());
        m_prints = std::move(prints);
        const render::DrawTable table = render::makeDrawTable(ctx.scene);
        m_drawTable = gpu::Buffer(m_device, table.words.size() * sizeof(glm::uvec4),
                                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
        m_drawTable.upload(table.words.data(), m_drawTable.size());
        m_triangles = table.triangles;
        m_scene = &ctx.scene;
        const uint64_t want =
            std::min<uint64_t>(std::max<uint64_t>(kMinPairs, kPairsPerTriangle * m_triangles),
                               m_device.features().maxStorageBufferRange / 8);
        if (want > m_pairCapacity) {
            m_pairCapacity = uint32_t(want);
            m_pairs = gpu::Buffer(m_device, want * 8, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        }
    }
    moved[0].x = float(moved.size() - 1);
    m_moved.upload(moved.data(), moved.size() * sizeof(glm::vec4));
    view::Box box;
    box.extend(local.min + ctx.view.sceneOffset);
    box.extend(local.max + ctx.view.sceneOffset);
    const std::vector<VsmLevel> levels =
        makeLevels(*m_epoch, ctx.view.camera.position, m_layout, box);
    m_levelCount = uint32_t(levels.size());
    m_levels.upload(levels.data(), levels.size() * sizeof(VsmLevel));
    const render::LightXform light = render::hostLightXform(ctx.view, local, false);
    m_light.upload(&light, sizeof light);
    ++m_frame;
}

shadow::TechniqueOutput VsmTechnique::addPasses(shadow::FrameContext& ctx) {
    prepareFrame(ctx);
    const VsmPush pc = framePush(ctx);
    graph::RenderGraph& g = ctx.graph;
    const uint32_t pages = m_layout.pagesPerSide();
    Bufs bufs = importBuffers(g, uint64_t(m_levelCount) * pages * pages * 4);
    const bool init = m_needInit;
    bufs = addMarkAndAlloc(ctx, bufs, pc);
    bufs = addBin(ctx, bufs, pc);
    graph::ImageHandle poolImage = g.importImage(
        "vsm.pool", {m_pool.desc().width, m_pool.desc().height, 1, VK_FORMAT_D32_SFLOAT},
        {m_pool.handle(), m_pool.view(), init ? VK_IMAGE_LAYOUT_UNDEFINED : kRead, kRead,
         m_pool.desc().usage});
    const render::SceneBuffers sb = ctx.sceneBuffers;
    if (sb.hasAlpha() && !m_renderAlpha) m_renderAlpha = renderPipeline(m_device, true);
    const gpu::Pipeline& casters = sb.hasAlpha() ? *m_renderAlpha : m_render;
    const float biasConstant = m_filter.biasConstant, biasSlope = m_filter.biasSlope;
    struct Drawn {
        graph::ImageHandle pool;
    };
    graph::ImageHandle pool =
        graph::addTypedPass<Drawn>(
            g, "vsm.render", graph::PassKind::Graphics,
            [&](graph::PassBuilder& b, Drawn& d) {
                b.read(sb.vertices, Usage::Storage);
                b.read(sb.indices, Usage::Storage);
                b.read(bufs.state, Usage::Indirect);
                b.read(bufs.table, Usage::Storage);
                b.read(bufs.dirty, Usage::Storage);
                b.read(bufs.pairs, Usage::Storage);
                if (sb.hasAlpha())
                    for (graph::BufferHandle h :
                         {sb.alphaMaterials, sb.alphaTexels, sb.alphaVertices})
                        b.read(h, Usage::Storage);
                d.pool = b.write(poolImage, Usage::DepthAttachment, graph::Contents::Keep);
            },
            [this, pc, sb, bufs, biasConstant, biasSlope, pipe = &casters](const Drawn& d,
                                                                           graph::PassContext& c) {
                const gpu::Pipeline& casters = *pipe;
                VkCommandBuffer cmd = c.commandBuffer();
                render::beginSquareDepthRendering(cmd, c.imageView(d.pool), m_pool.desc().width,
                                                  render::DepthTarget::Keep);
                m_clear.bind(cmd);
                m_clear.pushBuffer(cmd, 0, kSsbo, m_levels.handle());
                m_clear.pushBuffer(cmd, 5, kSsbo, c.buffer(bufs.table));
                m_clear.pushBuffer(cmd, 8, kSsbo, c.buffer(bufs.dirty));
                m_clear.pushConstants(cmd, &pc, sizeof pc);
                vkCmdDrawIndirect(cmd, c.buffer(bufs.state), offsetof(VsmState, clearDraw), 1, 0);
                casters.bind(cmd);
                casters.pushBuffer(cmd, 0, kSsbo, m_levels.handle());
                casters.pushBuffer(cmd, 5, kSsbo, c.buffer(bufs.table));
                casters.pushBuffer(cmd, 10, kSsbo, c.buffer(bufs.pairs));
                casters.pushBuffer(cmd, 11, kSsbo, c.buffer(sb.indices));
                casters.pushBuffer(cmd, 12, kSsbo, c.buffer(sb.vertices));
                casters.pushBuffer(cmd, 13, kSsbo, m_drawTable.handle());
                if (sb.hasAlpha()) {
                    casters.pushBuffer(cmd, 1, kSsbo, c.buffer(sb.alphaMaterials));
                    casters.pushBuffer(cmd, 2, kSsbo, c.buffer(sb.alphaTexels));
                    casters.pushBuffer(cmd, 3, kSsbo, c.buffer(sb.alphaVertices));
                }
                casters.pushConstants(cmd, &pc, sizeof pc);
                // Bias off is a disabled stage, not a zero bias (light_depth_pass.cpp).
                const bool bias = biasConstant != 0.0f || biasSlope != 0.0f;
                vkCmdSetDepthBiasEnable(cmd, bias ? VK_TRUE : VK_FALSE);
                vkCmdSetDepthBias(cmd, biasConstant, 0.0f, biasSlope);
                vkCmdDrawIndirect(cmd, c.buffer(bufs.state), offsetof(VsmState, renderDraw), 1, 0);
                vkCmdEndRendering(cmd);
            })
            .pool;
    shadow::TechniqueOutput out;
    // The density pass reads the state before the apply pass's counters write it.
    if (m_density) out.debugImages.push_back({"texel_density", addDensity(ctx, bufs, pc)});
    out.visibility = addApply(ctx, bufs, pool, pc);
    m_needInit = false;
    m_invalidate = false;
    return out;
}

std::map<std::string, double> VsmTechnique::counters() const {
    VsmState s{};
    m_stateHost.download(&s, sizeof s);
    auto* self = const_cast<VsmTechnique*>(this);
    // More pairs than the buffer held: grow it, and draw every page again next frame (this
    // frame's new pages missed casters).
    const uint32_t capacity = m_pairCapacity;
    if (s.pairs > m_pairCapacity) {
        const uint64_t limit = m_device.features().maxStorageBufferRange / 8;
        self->m_pairCapacity = uint32_t(std::min<uint64_t>(2ull * s.pairs, limit));
        self->m_pairs = gpu::Buffer(m_device, uint64_t(self->m_pairCapacity) * 8,
                                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        self->m_invalidate = true;
    }
    self->m_last = s;
    const double requested = s.requested;
    return {
        {"pages_requested", requested},
        {"pages_cached", double(s.cached)},
        {"pages_rendered", double(s.dirtyCount)},
        {"pages_evicted", double(s.evicted)},
        {"pages_released", double(s.released)},
        {"pool_short", double(s.poolShort)},
        {"unresolved_samples", double(s.unresolved)},
        {"caster_pairs", double(s.pairs)},
        {"pairs_dropped", double(s.pairs > capacity ? s.pairs - capacity : 0)},
        {"cache_hit_rate", requested > 0 ? double(s.cached) / requested : 0.0},
        {"pool_pages", double(m_poolPages)},
        {"fit_step", double(s.fitStep)},
        {"density_used", double(m_texelsPerFootprint) * std::exp2(-0.5 * double(s.fitStep))},
        {"pages_resident", double(m_poolPages - s.freeCount)},
        {"bytes_pool", double(m_poolBytes)},
        {"levels", double(m_levelCount)},
        {"virtual", double(m_layout.virtualTexels)},
    };
}

namespace {

const shadow::TechniqueInfo kVsm{
    "vsm",
    "virtual shadow map: clipmap levels of sparse pages allocated where the visible samples need "
    "them, drawn into a physical pool and cached while light and casters stay still",
    shadow::concatParams(
        {
            ParamDecl::integer("virtual", 16384, 1024, 65536,
                               "virtual texels per side of each level (a power of two)"),
            ParamDecl::integer("page", 128, 32, 512, "texels per side of a page (a power of two)"),
            ParamDecl::integer("levels", 12, 1, VSM_MAX_LEVELS,
                               "levels, each of twice the last's texel: a directional light's "
                               "clipmap (each level twice the last's extent), a spot light's "
                               "mips of one virtual map over its cone"),
            ParamDecl::real("extent", 0.0, 0.0, 1e7,
                            "world side of level 0 (directional); 0 = auto: the coarsest level "
                            "spans twice the scene's diameter"),
            ParamDecl::real("density", 2.0, 0.25, 16.0,
                            "texels per pixel footprint a sample's level gives at least (the "
                            "footprint: view depth times the angle of one pixel, times "
                            "|n.l| / |n.v| where that is below 1, down to 1/4)"),
            ParamDecl::integer("pool", 1024, 16, 16384,
                               "physical pages (the pool's memory: pool x page^2 x 4 bytes)"),
            ParamDecl::integer("fit", VSM_FIT_STEPS - 1, 0, VSM_FIT_STEPS - 1,
                               "pool fit: half-level steps every sample's level may coarsen by "
                               "together, the first whose pages the pool holds (0: none; what "
                               "the pool cannot hold falls back to the coarsest level)"),
            ParamDecl::boolean("stats", false,
                               "the texel_density debug image: eye samples per VSM texel, per "
                               "pixel (the IZB list length's twin, for the duality plot)",
                               true),
            ParamDecl::boolean("cache", true,
                               "keep drawn pages between frames while the light and the casters "
                               "over them stay still (off: every page drawn every frame)"),
        },
        shadowmap::mapFilterParams({FilterKind::Hard, FilterKind::Pcf, FilterKind::Poisson})),
    [](gpu::Device& device, const shadow::ParamSet& p) {
        return std::make_unique<VsmTechnique>(device, p);
    },
    {
        Out::counter("pages_requested", "pages", "pages the frame's samples asked for"),
        Out::counter("pages_cached", "pages", "of them, drawn in an earlier frame and kept"),
        Out::counter("pages_rendered", "pages", "pages allocated and drawn this frame"),
        Out::counter("pages_evicted", "pages", "cached pages given up for newly asked ones"),
        Out::counter("pages_released", "pages", "pages freed as stale (moved casters, light)"),
        Out::counter("pool_short", "pages", "pages asked for that the full pool could not hold"),
        Out::counter("unresolved_samples", "samples",
                     "samples no level could serve (pool full): lit"),
        Out::counter("caster_pairs", "pairs", "(triangle, page) pairs drawn this frame"),
        Out::counter("pairs_dropped", "pairs",
                     "pairs beyond the pair buffer: casters missing this frame (grown, and "
                     "every page drawn again, the next)"),
        Out::counter("cache_hit_rate", "fraction", "pages_cached / pages_requested"),
        Out::counter("pool_pages", "pages", "the physical pool's pages"),
        Out::counter("fit_step", "half levels",
                     "the pool fit's step: levels coarser than vsm.density asks, in halves"),
        Out::counter("density_used", "texels per footprint",
                     "vsm.density after the pool fit: density / 2^(fit_step / 2)"),
        Out::counter("pages_resident", "pages", "pool pages holding a page after the frame"),
        Out::counter("bytes_pool", "bytes", "the pool atlas (D32)"),
        Out::counter("levels", "levels", "virtual maps in use (clipmap levels or spot mips)"),
        Out::counter("virtual", "texels", "virtual texels per side of a level"),
        Out::image("texel_density", "samples per texel",
                   "eye samples per VSM texel, per pixel (the IZB list length's twin)",
                   {"vsm.stats=true"}),
    }};
SHADOWLAB_REGISTER_TECHNIQUE(kVsm);

}  // namespace

}  // namespace shadowlab::vsm
