// Frustum-traced irregular z-buffer at 1 sample per pixel (Wyman, Hoetzlein, Lefohn 2015/2016):
// fit -> build (linked or compact lists) -> culling prepass -> conservative light-space
// traversal -> resolve. See ../shared/research/paper.md sections 2-5 and docs/ARCHITECTURE.md.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "framework/gpu/device.h"
#include "framework/gpu/queries.h"
#include "framework/gpu/resources.h"
#include "framework/graph/typed_pass.h"
#include "framework/render/cascade_partition_pass.h"
#include "framework/render/caster_culling.h"
#include "framework/render/light_fit_pass.h"
#include "framework/render/readback.h"
#include "framework/shadow/registry.h"
#include "framework/shadow/sampling.h"
#include "framework/view/light_space.h"
#include "techniques/izb/izb_compute_traversal.h"
#include "techniques/izb/izb_coverage_lut.h"
#include "techniques/izb/izb_hotspot.h"
#include "techniques/izb/izb_lists.h"
#include "techniques/izb/izb_stats_passes.h"
#include "techniques/izb/izb_technique.h"
#include "techniques/izb/izb_traverse_passes.h"
#include "techniques/izb/izb_work.h"

namespace shadowlab::izb {

namespace {

using graph::Usage;

// About one light texel per eye pixel (the paper's 1400^2-2500^2 at 1080p), in steps of 64.
uint32_t autoGrid(uint32_t width, uint32_t height) {
    double side = std::sqrt(double(width) * height);
    return uint32_t(std::clamp(std::ceil(side / 64.0) * 64.0, 64.0, 8192.0));
}

// approx: the 32 spp approximate insertion, whose one-texel dilation the hardware
// rasteriser cannot give (its overestimation is at most a fraction of a texel).
Path choosePath(const gpu::Device& device, Conservative asked, bool approx) {
    const bool hw = device.features().conservativeRasterization && !approx;
    switch (asked) {
        case Conservative::Auto:
            return hw ? Path::Hardware : Path::Geometry;
        case Conservative::Hardware:
            if (approx)
                throw std::invalid_argument(
                    "izb.insert=approx needs a one-texel dilation: use "
                    "izb.conservative=geometry or bbox");
            if (!hw)
                throw std::runtime_error(
                    "izb.conservative=hardware needs VK_EXT_conservative_rasterization, which "
                    "device '" +
                    device.info().name + "' lacks (use auto, geometry or bbox)");
            return Path::Hardware;
        case Conservative::Geometry:
            return Path::Geometry;
        case Conservative::Bbox:
            return Path::Bbox;
    }
    throw std::logic_error("izb.conservative: unhandled value");
}

// izb.traverse: auto is the path measured faster (docs/BENCHMARKS.md, "Raster or compute
// traversal"): raster, on lavapipe faster on the default scene and the hairball at 720p and
// 1080p (1.1-1.3x), slower only on Sponza at 720p (1.6x); a GPU with conservative
// rasterisation is yet to be measured (scripts/device_check.sh runs both).
bool chooseCompute(Traverse asked) {
    switch (asked) {
        case Traverse::Raster:
        case Traverse::Auto:
            return false;
        case Traverse::Compute:
            return true;
    }
    throw std::logic_error("izb.traverse: unhandled value");
}

}  // namespace

bool requireLinkedFor32(const shadow::ParamSet& p) {
    const bool spp32 = p.get<shadow::Spp>("spp") == shadow::Spp::ThirtyTwo;
    const bool compact = p.get<Layout>("layout") == Layout::Compact;
    const bool cascades = p.get<Fit>("fit") == Fit::Cascades;
    if (spp32 && compact) throw std::invalid_argument("izb.spp=32 supports izb.layout=linked only");
    if (cascades && compact)
        throw std::invalid_argument("izb.fit=cascades supports izb.layout=linked only");
    if (p.getFloat("hotspot") > 0.0 && compact)
        throw std::invalid_argument("izb.hotspot supports izb.layout=linked only");
    if (p.getFloat("hotspot") > 0.0 && cascades)
        throw std::invalid_argument(
            "izb.hotspot reprojects one fitted grid: use it with izb.fit=scene or samples, not "
            "cascades");
    return spp32;
}

void checkIzb(const shadow::ParamSet& p) {
    requireLinkedFor32(p);
    const bool approx = p.get<shadow::Spp>("spp") == shadow::Spp::ThirtyTwo &&
                        p.get<Insertion>("insert") == Insertion::Approx;
    if (approx && p.get<Conservative>("conservative") == Conservative::Hardware) {
        throw std::invalid_argument(
            "izb.insert=approx needs a one-texel dilation: use izb.conservative=geometry or bbox");
    }
    if (p.getBool("work") && p.get<Traverse>("traverse") == Traverse::Compute)
        throw std::invalid_argument(
            "izb.work models the raster traversal's warps: use it with izb.traverse=raster");
}

namespace {

const gpu::Device& requireFeatures(const gpu::Device& device) {
    const gpu::Features& f = device.features();
    if (!f.geometryShader || !f.fragmentStoresAndAtomics || !f.storageImageExtendedFormats ||
        !f.depthClamp) {
        throw std::runtime_error(
            "izb needs geometry shaders, fragment stores and atomics, r16f storage images and "
            "depth clamp; device '" +
            device.info().name + "' lacks one");
    }
    return device;
}

// izb.work needs atomics in the geometry stage, 64-bit buffer atomics and fragment-stage
// subgroup ballots and arithmetic; refused with the reason before any Vulkan object exists.
bool requireWork(const gpu::Device& device, bool work) {
    const gpu::Features& f = device.features();
    if (work && !(f.vertexPipelineStoresAndAtomics && f.bufferInt64Atomics && f.shaderInt64 &&
                  f.fragmentSubgroupOps)) {
        throw std::runtime_error(
            "izb.work needs geometry-stage atomics, 64-bit buffer atomics and fragment-stage "
            "subgroup ballot and arithmetic operations; device '" +
            device.info().name + "' lacks one");
    }
    return work;
}

// The warp model's group table a frame starts with (slots, a power of two: 16 MiB); a frame
// that fills more than half grows the next one's (IzbTechnique::addWorkCounters).
constexpr uint32_t kInitialGroupSlots = 1u << 20;

// Clusters of the traversal's per-layer caster culling. A layer draws every cluster that
// reaches into its frustum whole, so smaller clusters draw fewer triangles per layer (izb.work's
// triangles_drawn; lavapipe pays about 0.7 us per triangle) for more cluster tests and draw
// commands. docs/BENCHMARKS.md has the measurement.
constexpr uint32_t kLayerClusterTriangles = 256;

class IzbTechnique final : public shadow::ShadowTechnique {
  public:
    IzbTechnique(gpu::Device& device, const shadow::ParamSet& p)
        : m_device(device),
          m_gridParam(uint32_t(p.getInt("grid"))),
          m_layout(p.get<Layout>("layout")),
          m_fitSamples(p.get<Fit>("fit") == Fit::Samples),
          m_fitCascades(p.get<Fit>("fit") == Fit::Cascades),
          m_cascades(int(p.getInt("cascades"))),
          m_splits(p.get<render::SplitScheme>("splits")),
          m_lambda(float(p.getFloat("lambda"))),
          m_hotspot(float(p.getFloat("hotspot"))),
          m_cull(p.getBool("cull")),
          m_nlCull(p.getBool("nlcull")),
          m_earlyOut(p.getBool("earlyout")),
          m_stats(p.getBool("stats")),
          m_work(requireWork(device, p.getBool("work"))),
          m_epsilon(float(p.getFloat("epsilon"))),
          m_spp32(requireLinkedFor32(p)),
          m_lutCoverage(p.get<Coverage>("coverage") == Coverage::Lut),
          m_approxInsert(m_spp32 && p.get<Insertion>("insert") == Insertion::Approx),
          // Checked before any Vulkan object exists: a throwing constructor runs no destructor.
          m_path(choosePath(requireFeatures(device), p.get<Conservative>("conservative"),
                            m_approxInsert)),
          // izb.work counts the raster path's warps: auto keeps it there.
          m_compute(!m_work && chooseCompute(p.get<Traverse>("traverse"))),
          m_pipes(device, {m_layout, m_path, m_stats, m_spp32, m_approxInsert,
                           m_spp32 && m_lutCoverage, m_fitCascades || m_hotspot > 0.0f,
                           m_hotspot > 0.0f, m_work, p.get<AlphaTest>("alpha"), m_compute}),
          m_fragments(device),
          m_base(device, sizeof(LightXform), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                 gpu::MemoryUse::Upload),
          m_countersHost(device, sizeof(IzbCounters), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         gpu::MemoryUse::Readback) {
        m_route = gpu::Buffer(device, sizeof(IzbRouteHeader), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                              gpu::MemoryUse::Upload);
        if (m_fitSamples) m_fit.emplace(device);
        if (m_fitCascades) {
            m_partition.emplace(device, false);
            m_set =
                gpu::Buffer(device, sizeof(render::CascadeSet),
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            gpu::MemoryUse::Upload);
        }
        if (m_hotspot > 0.0f) {
            m_foundHost =
                gpu::Buffer(device, 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
        }
        if (m_layout == Layout::Compact) m_scan.emplace(device);
        if (m_spp32) {
            auto table = makeCoverageLut();
            m_lut = gpu::Buffer(device, sizeof table, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                gpu::MemoryUse::Upload);
            m_lut.upload(table.data(), sizeof table);
        }
        if (m_stats) {
            m_statsHost = gpu::Buffer(device, sizeof(ListStats), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                      gpu::MemoryUse::Readback);
        }
        if (m_work) {
            m_workHost = gpu::Buffer(device, sizeof(IzbWorkCounters),
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
        }
        if (m_compute) m_computeTraverser.emplace(device);
    }

    shadow::TechniqueOutput addPasses(shadow::FrameContext& ctx) override;
    LayerDraws addLayers(shadow::FrameContext& ctx, IzbFrame& f);
    LayerDraws addHotspot(shadow::FrameContext& ctx, IzbFrame& f);
    LayerDraws layerDraws(shadow::FrameContext& ctx, graph::BufferHandle xforms,
                          graph::BufferHandle active);

    uint64_t persistentBytes() const override {
        return m_base.size() + m_countersHost.size() + m_route.size() +
               (m_stats ? m_statsHost.size() : 0) + (m_work ? m_workHost.size() : 0) +
               (m_hotspot > 0.0f ? m_foundHost.size() : 0) + (m_spp32 ? m_lut.size() : 0) +
               (m_fitCascades ? m_set.size() : 0) + (m_culling ? m_culling->persistentBytes() : 0) +
               (m_computeTraverser ? m_computeTraverser->persistentBytes() : 0);
    }
    std::map<std::string, double> counters() const override;
    int samplesPerPixel() const override { return m_spp32 ? 32 : 1; }

  private:
    void checkMemory(uint32_t grid, uint32_t width, uint32_t height, uint32_t layers);
    VkDeviceSize poolNodes(uint32_t width, uint32_t height, uint32_t layers) const;
    void addWorkCounters(std::map<std::string, double>& c) const;
    Lists addTraversal(shadow::FrameContext& ctx, IzbFrame& f, const Lists& lists,
                       const std::optional<LayerDraws>& draws, WorkBuffers* work);

    gpu::Device& m_device;
    uint32_t m_gridParam;
    Layout m_layout;
    bool m_fitSamples, m_fitCascades;
    int m_cascades;                // fit = cascades: layers
    render::SplitScheme m_splits;  // fit = cascades: how the view depth is split
    float m_lambda;
    float m_hotspot;  // hot-spot threshold: the list length that makes a tile hot; 0 = off
    bool m_cull, m_nlCull, m_earlyOut, m_stats;
    bool m_work;  // izb.work: the exact work counters (izb_work.h)
    float m_epsilon;
    bool m_spp32;         // 32 samples per pixel (masks) instead of 1
    bool m_lutCoverage;   // 32 spp: coverage from the table
    bool m_approxInsert;  // 32 spp: the paper's approximate insertion
    Path m_path;          // conservative path actually used (raster traversal)
    bool m_compute;       // izb.traverse resolved to compute (izb_compute_traversal.h)
    IzbPipelines m_pipes;
    std::optional<render::LightFitPass> m_fit;  // fit = samples
    // fit = cascades: the partition into layers, its host-written set, and the traversal's
    // per-layer caster culling (built for the first frame's scene).
    std::optional<render::CascadePartitionPass> m_partition;
    gpu::Buffer m_set;
    std::optional<render::CasterCulling> m_culling;
    const render::GpuScene* m_cullingScene = nullptr;
    uint32_t m_layers = 1;
    gpu::Buffer m_route;                      // the routing header when the host writes it
    gpu::Buffer m_foundHost;                  // what the hot-spot setup found (read back)
    std::optional<render::PrefixSum> m_scan;  // layout = compact
    gpu::PipelineStatsQuery m_fragments;      // traversal fragment invocations
    std::optional<ComputeTraverser> m_computeTraverser;  // izb.traverse = compute
    gpu::Buffer m_base;  // host-written light transform (fit = scene) or light view (samples)
    gpu::Buffer m_countersHost, m_statsHost;  // read back every frame
    gpu::Buffer m_lut;                        // 32 spp: the coverage table (4 KiB)
    gpu::Buffer m_workHost;                   // izb.work: IzbWorkCounters, read back
    // izb.work: group slots of this frame; grown after a frame that asked for more (counters()
    // runs after the frame, so the next frame's graph gets the larger buffer).
    mutable uint32_t m_groupSlots = kInitialGroupSlots;
    uint32_t m_frameGroupSlots = kInitialGroupSlots;
    // 32 spp: at least 5/4 of the nodes the last frame of this size and layer count asked for
    // (counters() reads them after the frame, so the next frame's graph gets the larger pool).
    struct PoolDemand {
        VkDeviceSize pixels = 0, nodes = 0;
        uint32_t layers = 0;
    };
    mutable PoolDemand m_poolDemand;
    PoolDemand m_framePool;  // this frame's size, layers and pool (nodes)
    uint32_t m_grid = 0;
    std::map<std::string, double> m_bufferBytes;  // memory per buffer, for the counters
};

void IzbTechnique::checkMemory(uint32_t grid, uint32_t width, uint32_t height, uint32_t layers) {
    // Everything is sized before anything is allocated, so a refusal loses nothing.
    const ListBytes b =
        listBytes({m_layout, grid, width, height, m_spp32, layers, m_framePool.nodes});
    const VkDeviceSize limit = m_device.features().maxStorageBufferRange;
    const VkDeviceSize texelBytes = VkDeviceSize(grid) * grid * 4 * layers;
    if (b.largest() > limit || texelBytes > limit) {
        throw std::runtime_error("izb.grid=" + std::to_string(grid) +
                                 (layers > 1 ? " with " + std::to_string(layers) + " layers" : "") +
                                 " at " + std::to_string(width) + "x" + std::to_string(height) +
                                 " needs a " +
                                 std::to_string(std::max(b.largest(), texelBytes) >> 20) +
                                 " MiB list buffer, over the device's " +
                                 std::to_string(limit >> 20) + " MiB storage-buffer limit");
    }
    if (grid > m_device.features().maxImageDimension2D) {
        throw std::runtime_error("izb.grid=" + std::to_string(grid) + " exceeds the device's " +
                                 std::to_string(m_device.features().maxImageDimension2D) +
                                 " texel image limit");
    }
    const bool linked = m_layout == Layout::Linked;
    m_bufferBytes = {{linked ? "bytes_head" : "bytes_offsets", double(b.head)},
                     {linked ? "bytes_next" : "bytes_nodes", double(b.nodes)},
                     {"bytes_max_depth", double(b.maxDepth)},
                     {"bytes_shadowed", double(b.shadowed)},
                     {"bytes_light_depth", double(texelBytes)}};
    if (!linked) {
        m_bufferBytes["bytes_counts"] = double(b.counts);
        m_bufferBytes["bytes_slots"] = double(b.slots);
    }
}

// The node pool for a frame: kPoolPerPixel per pixel (kLayeredPoolPerPixel with layers), or
// 5/4 of what the last frame of the same size and layers asked for if that is more, within the
// storage-buffer limit (a pool of kPoolPerPixel that does not fit is refused by checkMemory).
VkDeviceSize IzbTechnique::poolNodes(uint32_t width, uint32_t height, uint32_t layers) const {
    const VkDeviceSize pixels = VkDeviceSize(width) * height;
    VkDeviceSize nodes = pixels * (layers > 1 ? kLayeredPoolPerPixel : kPoolPerPixel);
    if (m_poolDemand.pixels == pixels && m_poolDemand.layers == layers)
        nodes = std::max(nodes, m_poolDemand.nodes + m_poolDemand.nodes / 4);
    const VkDeviceSize fits = m_device.features().maxStorageBufferRange / kPoolNodeBytes;
    return std::max(std::min(nodes, fits), pixels * kPoolPerPixel);
}

std::map<std::string, double> IzbTechnique::counters() const {
    std::map<std::string, double> c = m_bufferBytes;
    c["grid"] = m_grid;
    c["layers"] = m_layers;
    if (m_hotspot > 0.0f) {
        uint32_t found[4];
        m_foundHost.download(found, sizeof found);
        float zoom;
        std::memcpy(&zoom, &found[3], sizeof zoom);
        c["hotspot_tiles"] = found[2];  // tiles of 1/64 of the grid's side found hot
        c["hotspot_zoom"] = zoom;       // layer 0's texel size over layer 1's
    }
    c["conservative_hardware"] = !m_compute && m_path == Path::Hardware ? 1.0 : 0.0;
    c["conservative_geometry"] = !m_compute && m_path == Path::Geometry ? 1.0 : 0.0;
    c["traverse_compute"] = m_compute ? 1.0 : 0.0;
    if (m_computeTraverser) m_computeTraverser->addCounters(c);
    IzbCounters k;
    m_countersHost.download(&k, sizeof k);
    c["samples_inserted"] = k.samplesInserted;  // list nodes (32 spp: pixel-texel pairs)
    if (m_spp32) {
        c["insertion_overflows"] = k.overflows;
        c["pool_nodes"] = double(m_framePool.nodes);
        // samplesInserted counts the nodes asked for, the overflowing ones too.
        if (m_layout == Layout::Linked && k.samplesInserted > m_poolDemand.nodes)
            m_poolDemand = {m_framePool.pixels, k.samplesInserted, m_framePool.layers};
    }
    if (m_approxInsert) c["approx_insertion_fallbacks"] = k.approxFallbacks;
    if (m_fragments.supported()) {
        // lavapipe counts 4x4 blocks before the depth test (framework/gpu/queries.h).
        c["traverse_fragment_invocations"] =
            m_compute ? 0.0 : double(m_fragments.results().fragmentInvocations);
    }
    if (m_work) {
        addWorkCounters(c);
        c["build_atomics"] = k.buildAtomics;
        c["node_tests"] = k.nodeTests;
        c["unlinked_nodes"] = k.unlinked;
        c["traverse_depth_passed"] = k.fragments;
        c["traverse_texel_rejects"] = k.texelRejects;
    }
    if (!m_stats) return c;
    c["traverse_depth_passed"] = k.fragments;  // after the early depth test
    c["traverse_texel_rejects"] = k.texelRejects;
    c["node_tests"] = k.nodeTests;
    c["unlinked_nodes"] = k.unlinked;
    ListStats s;
    m_statsHost.download(&s, sizeof s);
    c["nonempty_texels"] = s.nonEmpty;
    c["max_list_length"] = s.maxLength;
    c["mean_list_length"] = s.nonEmpty ? double(s.samples) / s.nonEmpty : 0.0;  // non-empty
    for (int b = 0; b < 16; ++b)
        if (s.histogram[b]) c["lists_len_" + std::to_string(1u << b) + "+"] = s.histogram[b];
    return c;
}

// izb.work's counters (izb_work.h). The group table is kept at most half full: a frame that
// filled more doubles the next frame's (a frame with warp_group_overflows > 0 left some
// groups out of simt_steps_w32: the comparison measures again).
void IzbTechnique::addWorkCounters(std::map<std::string, double>& c) const {
    IzbWorkCounters w;
    m_workHost.download(&w, sizeof w);
    c["triangles_drawn"] = w.trianglesDrawn;
    c["traverse_fragments"] = double(w.fragments);
    c["list_steps"] = double(w.listSteps);
    c["simt_steps_w32"] = double(w.simtW32);
    c["simt_steps_wN"] = double(w.simtWN);
    c["subgroup_size"] = w.subgroupSize ? w.subgroupSize : m_device.features().subgroupSize;
    c["warp_groups"] = w.groupsUsed;
    c["warp_group_overflows"] = w.groupOverflows;
    c["work_incomplete"] = w.groupOverflows > 0 ? 1.0 : 0.0;  // measureWorkCounters runs again
    c["bytes_warp_groups"] = double(workGroupBytes(m_frameGroupSlots));
    const VkDeviceSize limit = m_device.features().maxStorageBufferRange;
    while (uint64_t(w.groupsUsed) * 2 > m_groupSlots && workGroupBytes(m_groupSlots * 2) <= limit)
        m_groupSlots *= 2;
}

// The traversal's draws for every layer: the scene's clusters culled against each layer's
// frustum (none for an inactive layer), each command's first instance its layer, so one
// instanced multi-draw covers all layers. A device without first-instance indirect draws gets
// every draw instanced per layer instead (the geometry stage drops what misses a grid).
LayerDraws IzbTechnique::layerDraws(shadow::FrameContext& ctx, graph::BufferHandle xforms,
                                    graph::BufferHandle active) {
    if (m_compute) return {{}, 0, false, active};  // the compute path culls per triangle
    if (!m_device.features().drawIndirectFirstInstance) return {};
    if (!m_culling || m_cullingScene != &ctx.scene) {
        m_culling.emplace(m_device, ctx.scene, kLayerClusterTriangles);
        m_cullingScene = &ctx.scene;
    }
    render::CullResult cull = m_culling->add(ctx.graph, xforms, m_layers, active,
                                             ctx.view.sceneOffset, "izb.layers.cull", true, true);
    return {cull.indirect, m_culling->clusterCount(), m_device.features().multiDrawIndirect,
            active};
}

// fit = cascades: the visible samples partitioned by view depth (render's cascade layout), one
// grid per partition fitted to its samples with one texel of margin, the pixels routed to
// their layer by the same split depths.
LayerDraws IzbTechnique::addLayers(shadow::FrameContext& ctx, IzbFrame& f) {
    graph::RenderGraph& g = ctx.graph;
    render::CascadeLayoutOptions o;
    o.count = m_cascades;
    o.splits = m_splits;
    o.lambda = m_lambda;
    o.fit = render::CascadeFit::Samples;
    o.blend = 0.0f;  // each sample in exactly one layer
    o.resolution = m_grid;
    o.marginTexels = 1.0f;  // as fit = samples: shadow-ray origins stay inside the grid
    const render::CascadeSet host = render::hostCascadeSet(ctx.view, ctx.scene.scene().bounds(), o);
    m_set.upload(&host, sizeof host);
    m_layers = uint32_t(m_cascades);
    f.layers = m_layers;
    IzbRouteHeader route = singleRoute();
    route.info = glm::uvec4(kRouteDepth, m_layers, 0, 0);
    for (int i = 0; i < 3; ++i) route.splits[i] = host.splits[i];
    m_route.upload(&route, sizeof route);
    f.route = g.importBuffer("izb.route", {m_route.size()}, {m_route.handle(), m_route.usage()});
    graph::BufferHandle set =
        g.importBuffer("izb.cascades", {m_set.size()}, {m_set.handle(), m_set.usage()});
    const render::CascadePartitionPass::Result layout =
        m_partition->add(g, ctx.view, ctx.gbuffer.position, set, "izb.layers");
    f.xform = layout.set;  // CascadeSet begins with its LightXform array
    return layerDraws(ctx, layout.set, layout.active);
}

// izb.hotspot: layer 0 is the fitted grid, layer 1 its crop to the hot tiles (izb_hotspot.h).
LayerDraws IzbTechnique::addHotspot(shadow::FrameContext& ctx, IzbFrame& f) {
    const HotspotLayers hot = izb::addHotspot(f, m_pipes, m_hotspot);
    m_layers = 2;
    f.layers = 2;
    f.xform = hot.xforms;
    f.route = hot.route;
    render::addBufferReadback(ctx.graph, hot.found, m_foundHost);
    return layerDraws(ctx, hot.xforms, hot.found);  // found begins with the layers' activity
}

// The raster traversal (culling prepass, conservative raster) or the compute one.
Lists IzbTechnique::addTraversal(shadow::FrameContext& ctx, IzbFrame& f, const Lists& lists,
                                 const std::optional<LayerDraws>& draws, WorkBuffers* work) {
    if (!m_compute) {
        graph::ImageHandle lightDepth = addCullPrepass(f, lists, m_cull);
        return izb::addTraversal(f, m_pipes, m_layout, lists, lightDepth, ctx.scene,
                                 ctx.sceneBuffers, m_fragments.supported() ? &m_fragments : nullptr,
                                 draws && draws->indirect.valid() ? &*draws : nullptr, work);
    }
    if (m_cull) f.pc.size.w |= kFlagCull;
    const Lists out =
        m_computeTraverser->add(f, m_pipes, m_layout, lists, ctx.scene, ctx.sceneBuffers,
                                draws ? draws->active : graph::BufferHandle{});
    m_bufferBytes["bytes_light_depth"] = 0.0;  // no culling depth image: maxDepth is read
    return out;
}

shadow::TechniqueOutput IzbTechnique::addPasses(shadow::FrameContext& ctx) {
    const uint32_t w = ctx.view.width, h = ctx.view.height;
    m_grid = m_gridParam ? m_gridParam : autoGrid(w, h);
    const bool directional = ctx.view.light.type == view::LightType::Directional;
    const bool cascades = m_fitCascades && directional;
    const bool hotspot = m_hotspot > 0.0f;
    const uint32_t layers = cascades ? uint32_t(m_cascades) : hotspot ? 2u : 1u;
    m_framePool = {VkDeviceSize(w) * h, m_spp32 ? poolNodes(w, h, layers) : 0, layers};
    checkMemory(m_grid, w, h, layers);
    // Samples fitting is directional only: a spot light's cone already is its frustum.
    const bool fitSamples = m_fitSamples && directional;
    LightXform base = render::hostLightXform(ctx.view, ctx.scene.scene().bounds(), fitSamples);
    m_base.upload(&base, sizeof base);

    graph::RenderGraph& g = ctx.graph;
    IzbFrame f{g, {}, {}, ctx.gbuffer};
    f.poolNodes = m_framePool.nodes;
    f.pc.layer = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);  // one layer unless addLayers says more
    f.pc.sceneOffset = glm::vec4(ctx.view.sceneOffset, 0.0f);
    f.pc.size = glm::uvec4(
        m_grid, w, h,
        (m_nlCull ? kFlagNlCull : 0u) | (m_earlyOut ? kFlagEarlyOut : 0u) |
            (m_path == Path::Geometry ? kFlagExpand : 0u) | kFlagExactTexel |
            (m_stats ? kFlagCount : 0u) | (m_layout == Layout::Compact ? kFlagCompact : 0u) |
            (m_spp32 ? kFlagSpp32 : 0u) | (m_spp32 && m_lutCoverage ? kFlagLut : 0u) |
            (m_approxInsert ? kFlagApprox : 0u) | (m_work ? kFlagWork | kFlagCount : 0u));
    scene::Bounds local = ctx.scene.scene().bounds();
    f.pc.misc =
        glm::vec4(glm::length(glm::max(glm::abs(local.min), glm::abs(local.max))), m_epsilon, 0, 0);
    f.pc.misc.z = m_approxInsert ? 1.0f : 0.0f;  // the traversal's extra dilation, texels
    f.pc.invViewProj = glm::inverse(ctx.view.viewProj);

    if (m_spp32) f.lut = g.importBuffer("izb.lut", {m_lut.size()}, {m_lut.handle(), m_lut.usage()});
    graph::BufferHandle baseH =
        g.importBuffer("izb.base", {m_base.size()}, {m_base.handle(), m_base.usage()});
    f.xform = baseH;
    // One texel of margin: the traversal tests shadow-ray origins, lifted off the samples by
    // up to a fraction of a texel, and they must stay inside the grid.
    if (fitSamples)
        f.xform = m_fit->add(g, ctx.gbuffer.position, baseH, base.viewProj, m_grid, 1.0f, "izb");
    std::optional<LayerDraws> draws;
    m_layers = 1;
    if (cascades) {
        draws = addLayers(ctx, f);
    } else if (hotspot) {
        draws = addHotspot(ctx, f);
    } else {
        const IzbRouteHeader single = singleRoute();
        m_route.upload(&single, sizeof single);
        f.route =
            g.importBuffer("izb.route", {m_route.size()}, {m_route.handle(), m_route.usage()});
    }

    Lists lists = m_layout == Layout::Linked ? addLinkedBuild(f, m_pipes)
                                             : addCompactBuild(f, m_pipes, *m_scan);
    shadow::TechniqueOutput out;
    // Before the traversal, which unlinks (or marks) shadowed samples.
    if (m_stats) out.debugImages = addStatistics(f, m_pipes, lists, m_statsHost);
    std::optional<WorkBuffers> work;
    m_frameGroupSlots = m_groupSlots;
    if (m_work) work = addWorkLengths(f, m_pipes, lists, m_frameGroupSlots);
    lists = addTraversal(ctx, f, lists, draws, work ? &*work : nullptr);
    render::addBufferReadback(g, lists.counters, m_countersHost);
    if (work) {
        auto images = addWorkReduce(f, m_pipes, *work, m_frameGroupSlots, m_workHost);
        out.debugImages.insert(out.debugImages.end(), images.begin(), images.end());
    }
    out.visibility = addResolve(f, m_pipes, lists.shadowed);
    if (m_spp32) {
        auto masks = addMaskImages(f, m_pipes, lists.shadowed);
        out.debugImages.insert(out.debugImages.end(), masks.begin(), masks.end());
    }
    return out;
}

}  // namespace

std::unique_ptr<shadow::ShadowTechnique> createIzb(gpu::Device& device,
                                                   const shadow::ParamSet& params) {
    return std::make_unique<IzbTechnique>(device, params);
}

}  // namespace shadowlab::izb
