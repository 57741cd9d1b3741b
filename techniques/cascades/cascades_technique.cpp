// Cascaded shadow maps for directional lights: the view depth range split into 1-8 cascades
// (uniform, logarithmic, practical / PSSM, or SDSM from the visible samples' depth range on the
// GPU), each with its own light frustum (stable: bounding sphere snapped to texels; tight: the
// slice's light-space box; samples: its partition's samples, on the GPU), rendered into one
// array map with techniques/shadowmap's culling and depth pass, filtered with its filter
// library, blended across cascade boundaries. Cascades that hold no sample draw nothing.

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "framework/gpu/device.h"
#include "framework/gpu/pipeline.h"
#include "framework/graph/typed_pass.h"
#include "framework/render/cascade_partition_pass.h"
#include "framework/render/caster_culling.h"
#include "framework/render/light_depth_pass.h"
#include "framework/render/readback.h"
#include "framework/render/shade_pass.h"
#include "framework/shadow/registry.h"
#include "shaders/cascades_apply_comp_evsm.h"
#include "shaders/cascades_apply_comp_hard.h"
#include "shaders/cascades_apply_comp_msm.h"
#include "shaders/cascades_apply_comp_pcf.h"
#include "shaders/cascades_apply_comp_pcf2x2.h"
#include "shaders/cascades_apply_comp_poisson.h"
#include "techniques/shadowmap/map_filter.h"
#include "techniques/shadowmap/map_interface.h"
#include "techniques/shadowmap/map_samplers.h"
#include "techniques/shadowmap/moment_maps.h"
#include "techniques/shadowmap/texel_density.h"

namespace shadowlab::cascades {

namespace {

using graph::Usage;
using render::CascadeFit;
using render::CascadeSet;
using render::kMaxCascades;
using render::SplitScheme;
using shadow::ParamDecl;
using Out = shadow::OutputDecl;

constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr auto kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
constexpr auto kImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
constexpr auto kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkFormat kDebugFormat = VK_FORMAT_R32_SFLOAT;
constexpr auto kRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

// One pipeline per filter (cascades_apply.comp).
std::span<const uint32_t> applySpirv(shadowmap::FilterKind f) {
    switch (f) {
        case shadowmap::FilterKind::Hard:
            return kCascadesApplyCompHardSpv;
        case shadowmap::FilterKind::Pcf2x2:
            return kCascadesApplyCompPcf2x2Spv;
        case shadowmap::FilterKind::Pcf:
            return kCascadesApplyCompPcfSpv;
        case shadowmap::FilterKind::Poisson:
            return kCascadesApplyCompPoissonSpv;
        case shadowmap::FilterKind::Evsm:
            return kCascadesApplyCompEvsmSpv;
        case shadowmap::FilterKind::Msm:
            return kCascadesApplyCompMsmSpv;
    }
    throw std::logic_error("cascades: unhandled filter");
}

using shadowmap::ApplyPush;  // map_interface.h
using shadowmap::checkMapBytes;

gpu::Pipeline compute(gpu::Device& device, std::span<const uint32_t> spirv, uint32_t pushBytes) {
    return gpu::createComputePipeline(device, spirv, pushBytes);
}

// The parameters' own refusals (TechniqueInfo::check): the split scheme, fit, count, lambda
// and blend as one cascade layout, before any device exists.
void checkCascades(const shadow::ParamSet& p) {
    render::CascadeLayoutOptions o;
    o.count = int(p.getInt("count"));
    o.splits = p.get<SplitScheme>("splits");
    o.lambda = float(p.getFloat("lambda"));
    o.fit = p.get<CascadeFit>("fit");
    o.blend = float(p.getFloat("blend"));
    render::checkCascadeLayout(o);
}

class CascadesTechnique final : public shadow::ShadowTechnique {
  public:
    CascadesTechnique(gpu::Device& device, const shadow::ParamSet& p)
        : m_device(device),
          m_count((checkCascades(p), int(p.getInt("count")))),  // before any Vulkan object
          m_resolution(uint32_t(p.getInt("resolution"))),
          m_splits(p.get<SplitScheme>("splits")),
          m_lambda(float(p.getFloat("lambda"))),
          m_fit(p.get<CascadeFit>("fit")),
          m_blend(float(p.getFloat("blend"))),
          m_filter(shadowmap::MapFilter::read(p)),
          m_moment(shadowmap::MomentSettings::read(p, m_filter.kind)),
          m_cull(p.getBool("cull")),
          m_stats(p.getBool("stats")),
          m_depth(device),
          m_layout(device, m_splits == SplitScheme::Sdsm),
          m_setHost(device, sizeof(CascadeSet),
                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                    gpu::MemoryUse::Upload),
          m_setReadback(device, sizeof(CascadeSet), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        gpu::MemoryUse::Readback),
          m_cullReadback(device, 8 * kMaxCascades, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         gpu::MemoryUse::Readback),
          m_samplers(device) {
        m_depthOptions.depthBiasConstant = m_filter.biasConstant;
        m_depthOptions.depthBiasSlope = m_filter.biasSlope;
        m_depthOptions.depthClamp = device.features().depthClamp;
        m_apply = compute(device, applySpirv(m_filter.kind), sizeof(ApplyPush));
        if (shadowmap::isMomentFilter(m_filter.kind))
            m_momentMaps.emplace(device, m_filter.kind, m_moment, true);
        if (m_stats) m_density.emplace(device, shadowmap::TexelDensityPass::Source::CascadeSet);
    }

    shadow::TechniqueOutput addPasses(shadow::FrameContext& ctx) override;
    std::map<std::string, double> counters() const override;
    uint64_t persistentBytes() const override {
        return m_setHost.size() + m_setReadback.size() + m_cullReadback.size() +
               (m_culling ? m_culling->persistentBytes() : 0);
    }

  private:
    render::CascadeLayoutOptions layoutOptions(uint32_t res) const;

    gpu::Device& m_device;
    int m_count;
    uint32_t m_resolution;
    SplitScheme m_splits;
    float m_lambda;
    CascadeFit m_fit;
    float m_blend;
    shadowmap::MapFilter m_filter;
    shadowmap::MomentSettings m_moment;  // EVSM, MSM
    bool m_cull, m_stats;
    render::LightDepthPass m_depth;
    render::LightDepthOptions m_depthOptions;
    render::CascadePartitionPass m_layout;
    std::optional<render::CasterCulling> m_culling;
    const render::GpuScene* m_cullingScene = nullptr;
    gpu::Buffer m_setHost, m_setReadback, m_cullReadback;
    shadowmap::MapSamplers m_samplers;
    gpu::Pipeline m_apply;
    std::optional<shadowmap::MomentMaps> m_momentMaps;     // EVSM, MSM
    std::optional<shadowmap::TexelDensityPass> m_density;  // cascades.stats
    uint32_t m_used = 0;
    uint64_t m_depthBytes = 0, m_momentBytes = 0;
};

render::CascadeLayoutOptions CascadesTechnique::layoutOptions(uint32_t res) const {
    render::CascadeLayoutOptions o;
    o.count = m_count;
    o.splits = m_splits;
    o.lambda = m_lambda;
    o.fit = m_fit;
    o.blend = m_blend;
    o.resolution = res;
    // The margin holds the filter footprint and the normal offset.
    o.marginTexels = m_filter.marginTexels(m_moment.blur);
    return o;
}

shadow::TechniqueOutput CascadesTechnique::addPasses(shadow::FrameContext& ctx) {
    if (ctx.view.light.type != view::LightType::Directional) {
        throw std::invalid_argument(
            "cascades need a directional light (a spot light's cone is one frustum: use "
            "shadowmap)");
    }
    const uint32_t w = ctx.view.width, h = ctx.view.height;
    const uint32_t res = m_resolution ? m_resolution : 2048;
    m_depthBytes = uint64_t(res) * res * 4 * uint64_t(m_count);
    m_momentBytes = m_momentMaps ? m_momentMaps->bytes(res, uint32_t(m_count)) : 0;
    checkMapBytes(m_device,
                  "cascades.resolution=" + std::to_string(res) + " with " +
                      std::to_string(m_count) + " cascades",
                  m_depthBytes + m_momentBytes);
    if (m_stats &&
        uint64_t(res) * res * 4 * uint64_t(m_count) > m_device.features().maxStorageBufferRange) {
        throw std::runtime_error("cascades.stats at cascades.resolution=" + std::to_string(res) +
                                 " with " + std::to_string(m_count) +
                                 " cascades needs a texel-count buffer over the device's " +
                                 std::to_string(m_device.features().maxStorageBufferRange >> 20) +
                                 " MiB storage-buffer limit");
    }
    if (res > m_device.features().maxImageDimension2D) {
        throw std::runtime_error(
            "cascades.resolution=" + std::to_string(res) + " exceeds the device's " +
            std::to_string(m_device.features().maxImageDimension2D) + " texel image limit");
    }
    m_used = res;
    m_depthOptions.resolution = res;
    const CascadeSet host =
        render::hostCascadeSet(ctx.view, ctx.scene.scene().bounds(), layoutOptions(res));
    m_setHost.upload(&host, sizeof host);
    graph::RenderGraph& g = ctx.graph;
    graph::BufferHandle set =
        g.importBuffer("cascades.set", {m_setHost.size()}, {m_setHost.handle(), m_setHost.usage()});
    const render::CascadePartitionPass::Result layout =
        m_layout.add(g, ctx.view, ctx.gbuffer.position, set, "cascades");
    set = layout.set;
    const graph::BufferHandle active = layout.active;
    if (!m_culling || m_cullingScene != &ctx.scene) {
        m_culling.emplace(m_device, ctx.scene);
        m_cullingScene = &ctx.scene;
    }
    render::CullResult cull = m_culling->add(g, set, uint32_t(m_count), active,
                                             ctx.view.sceneOffset, "cascades.cull", m_cull);
    render::addBufferReadback(g, cull.stats, m_cullReadback);
    // An array map even with one cascade: the apply pass samples a sampler2DArray.
    render::LightDepthPass::Layers layers{set, uint32_t(m_count), cull.indirect,
                                          m_culling->clusterCount(), true};
    graph::ImageHandle maps = m_depth.add(g, ctx.scene, ctx.sceneBuffers, layers,
                                          ctx.view.sceneOffset, m_depthOptions, "cascades.depth");
    const graph::ImageHandle moments =
        m_momentMaps ? m_momentMaps->add(g, maps, res, uint32_t(m_count), m_samplers, "cascades")
                     : maps;

    ApplyPush pc{glm::uvec4(w, h, res, uint32_t(m_filter.kind)),
                 // As shadowmap: the normal offset grows with the filter's reach.
                 glm::vec4(m_filter.normalOffset * m_filter.reach(), m_filter.tapParameter(),
                           m_filter.receiverPlane ? 1.0f : 0.0f, m_moment.bleed),
                 m_moment.applyMembers()};
    struct Data {
        graph::ImageHandle visibility, index;
    };
    graph::ImageHandle vis =
        g.createImage("visibility/cascades", {w, h, 1, render::kVisibilityFormat});
    graph::ImageHandle index = g.createImage("cascades.cascade_index", {w, h, 1, kDebugFormat});
    const render::GBuffer gb = ctx.gbuffer;
    Data out = graph::addTypedPass<Data>(
        g, "cascades.apply", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, Data& d) {
            b.read(set, Usage::Storage);
            b.read(gb.position, Usage::Sampled);
            b.read(gb.geoNormal, Usage::Sampled);
            b.read(maps, Usage::Sampled);
            if (moments != maps) b.read(moments, Usage::Sampled);
            d.visibility = b.write(vis, Usage::Storage, graph::Contents::Discard);
            d.index = b.write(index, Usage::Storage, graph::Contents::Discard);
        },
        [this, set, gb, maps, moments, pc](const Data& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            m_apply.bind(cmd);
            m_apply.pushBuffer(cmd, 0, kSsbo, c.buffer(set));
            m_apply.pushImage(cmd, 1, kTex, c.imageView(gb.position), kRead, m_samplers.nearest());
            m_apply.pushImage(cmd, 2, kTex, c.imageView(gb.geoNormal), kRead, m_samplers.nearest());
            m_apply.pushImage(cmd, 3, kTex, c.imageView(maps), kRead, m_samplers.nearest());
            m_apply.pushImage(cmd, 4, kTex, c.imageView(maps), kRead, m_samplers.compare());
            m_apply.pushImage(cmd, 5, kImage, c.imageView(d.visibility), VK_IMAGE_LAYOUT_GENERAL,
                              VK_NULL_HANDLE);
            m_apply.pushImage(cmd, 6, kImage, c.imageView(d.index), VK_IMAGE_LAYOUT_GENERAL,
                              VK_NULL_HANDLE);
            // Without moments the binding holds the depth maps: valid, never read.
            m_apply.pushImage(cmd, 7, kTex, c.imageView(moments), kRead,
                              moments != maps ? m_samplers.linear() : m_samplers.nearest());
            m_apply.pushConstants(cmd, &pc, sizeof pc);
            vkCmdDispatch(cmd, gpu::groupCount(pc.size.x, 8), gpu::groupCount(pc.size.y, 8), 1);
        });
    render::addBufferReadback(g, set, m_setReadback);
    shadow::TechniqueOutput result;
    result.visibility = out.visibility;
    result.debugImages.push_back({"cascade_index", out.index});
    if (m_density)
        result.debugImages.push_back(
            {"texel_density",
             m_density->add(ctx, set, res, uint32_t(m_count), m_samplers.nearest(), "cascades")});
    return result;
}

std::map<std::string, double> CascadesTechnique::counters() const {
    CascadeSet s;
    m_setReadback.download(&s, sizeof s);
    uint32_t cull[2 * kMaxCascades] = {};
    m_cullReadback.download(cull, sizeof cull);
    std::map<std::string, double> c;
    c["resolution"] = m_used;
    c["cascades"] = m_count;
    c["bytes_depth"] = double(m_depthBytes);
    c["bytes_moments"] = double(m_momentBytes);
    c["caster_clusters"] = m_culling ? double(m_culling->clusterCount()) : 0.0;
    int active = 0;
    for (int k = 0; k < m_count; ++k) {
        const std::string p = "cascade" + std::to_string(k) + "_";
        c[p + "samples"] = s.samples[k];
        c[p + "clusters_drawn"] = cull[2 * k];
        c[p + "triangles_drawn"] = cull[2 * k + 1];
        c[p + "far"] = s.splits[(k + 1) / 4][(k + 1) % 4];
        active += s.samples[k] > 0;
    }
    c["split_near"] = s.splits[0][0];
    c["cascades_active"] = active;
    c["cascades_skipped"] = m_count - active;
    return c;
}

const shadow::TechniqueInfo kCascades{
    "cascades",
    "cascaded shadow maps (directional lights): uniform, logarithmic, practical or SDSM splits; "
    "stable, tight or per-partition fits; blended cascades; techniques/shadowmap's filters "
    "(EVSM and MSM included)",
    shadow::concatParams(
        {
            ParamDecl::integer("count", 4, 1, kMaxCascades, "number of cascades", true),
            ParamDecl::resolution("resolution", 2048, 256, 8192,
                                  "texels per side of each cascade's map; auto = 2048"),
            ParamDecl::enumeration(
                "splits", SplitScheme::Practical,
                "split scheme over the view depth: uniform, logarithmic, practical "
                "(PSSM: lambda log + (1 - lambda) uniform), or sdsm (practical over the "
                "visible samples' depth range, on the GPU; needs fit=samples)"),
            ParamDecl::real("lambda", 0.7, 0.0, 1.0,
                            "practical / sdsm: weight of the logarithmic split")
                .when("splits", {"practical", "sdsm"}),
            ParamDecl::enumeration(
                "fit", CascadeFit::Stable,
                "per-cascade light frustum: stable (bounding sphere, texel-snapped: no "
                "shimmer), tight (the slice's light-space box: sharper, shimmers), "
                "samples (each partition's visible samples, on the GPU)"),
            ParamDecl::real("blend", 0.1, 0.0, 0.5,
                            "blend band at the far end of each cascade, as a fraction of it"),
        },
        shadowmap::mapFilterParams({shadowmap::FilterKind::Hard, shadowmap::FilterKind::Pcf2x2,
                                    shadowmap::FilterKind::Pcf, shadowmap::FilterKind::Poisson,
                                    shadowmap::FilterKind::Evsm, shadowmap::FilterKind::Msm}),
        shadowmap::momentParams(),
        {
            ParamDecl::boolean("cull", true,
                               "draw only the caster clusters inside each cascade's light volume "
                               "(cascades without samples draw nothing either way)"),
            ParamDecl::boolean("stats", false,
                               "the texel_density debug image: eye samples per shadow texel, per "
                               "pixel (the IZB list length's twin)",
                               true),
        }),
    [](gpu::Device& device, const shadow::ParamSet& p) {
        return std::make_unique<CascadesTechnique>(device, p);
    },
    {
        Out::counter("cascades", "", "cascades declared"),
        Out::counter("cascades_active", "", "cascades holding samples"),
        Out::counter("cascades_skipped", "", "cascades without samples (draw nothing)"),
        Out::counter("resolution", "texels", "texels per side of each cascade's map"),
        Out::counter("split_near", "world units", "view depth the first cascade starts at"),
        Out::counter("cascade*_far", "world units", "view depth cascade k ends at"),
        Out::counter("cascade*_samples", "pixels", "samples in cascade k"),
        Out::counter("cascade*_clusters_drawn", "clusters", "caster clusters cascade k draws"),
        Out::counter("cascade*_triangles_drawn", "triangles", "their triangles"),
        Out::counter("caster_clusters", "clusters", "the scene's caster clusters"),
        Out::counter("bytes_depth", "bytes", "the array of cascade maps"),
        Out::counter("bytes_moments", "bytes",
                     "EVSM (16 bytes a texel) or MSM (8) moment arrays and blur targets; 0 "
                     "otherwise"),
        Out::image("cascade_index", "cascade", "cascade per pixel, fractional in blend bands"),
        Out::image("texel_density", "samples per texel",
                   "eye samples per shadow texel of the pixel's cascade", {"cascades.stats=true"}),
    },
    {},
    checkCascades};
SHADOWLAB_REGISTER_TECHNIQUE(kCascades);

}  // namespace

}  // namespace shadowlab::cascades
