// A filtered shadow map: the light's depth map (fitted to the scene or, on the GPU, to the
// visible samples), rasteriser biases (constant, slope-scaled), a normal offset scaled by the
// world size of a texel, receiver-plane depth bias, and one of five filters: hard compare,
// hardware 2x2 PCF, n x n PCF, a rotated Poisson disc, or EVSM (exponential variance shadow
// maps, 4 moments, separable blur). See docs/ARCHITECTURE.md, "Shadow maps".

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "framework/gpu/device.h"
#include "framework/gpu/pipeline.h"
#include "framework/graph/typed_pass.h"
#include "framework/render/shade_pass.h"
#include "framework/shadow/registry.h"
#include "shaders/shadowmap_apply_comp_evsm.h"
#include "shaders/shadowmap_apply_comp_hard.h"
#include "shaders/shadowmap_apply_comp_msm.h"
#include "shaders/shadowmap_apply_comp_pcf.h"
#include "shaders/shadowmap_apply_comp_pcf2x2.h"
#include "shaders/shadowmap_apply_comp_poisson.h"
#include "techniques/shadowmap/map_filter.h"
#include "techniques/shadowmap/map_interface.h"
#include "techniques/shadowmap/map_samplers.h"
#include "techniques/shadowmap/moment_maps.h"
#include "techniques/shadowmap/shadow_map_renderer.h"
#include "techniques/shadowmap/texel_density.h"

namespace shadowlab::shadowmap {

namespace {

using graph::Usage;
using shadow::ParamDecl;
using Out = shadow::OutputDecl;

constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr auto kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
constexpr auto kImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
constexpr auto kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
using Filter = FilterKind;  // map_filter.h

// shadowmap.fit: the light frustum fitted to the scene's bounds or to the visible samples.
enum class MapFit { Scene, Samples };
constexpr std::array<std::pair<MapFit, const char*>, 2> enumNames(MapFit) {
    return {{{MapFit::Scene, "scene"}, {MapFit::Samples, "samples"}}};
}

// The apply pass compiled for one filter (a pipeline per filter: see shadowmap_apply.comp).
std::span<const uint32_t> applySpirv(Filter f) {
    switch (f) {
        case Filter::Hard:
            return kShadowmapApplyCompHardSpv;
        case Filter::Pcf2x2:
            return kShadowmapApplyCompPcf2x2Spv;
        case Filter::Pcf:
            return kShadowmapApplyCompPcfSpv;
        case Filter::Poisson:
            return kShadowmapApplyCompPoissonSpv;
        case Filter::Evsm:
            return kShadowmapApplyCompEvsmSpv;
        case Filter::Msm:
            return kShadowmapApplyCompMsmSpv;
    }
    return kShadowmapApplyCompPcfSpv;
}

class ShadowMapTechnique final : public shadow::ShadowTechnique {
  public:
    ShadowMapTechnique(gpu::Device& device, const shadow::ParamSet& p)
        : m_device(device),
          m_resolution(uint32_t(p.getInt("resolution"))),
          m_filter(MapFilter::read(p)),
          m_moment(MomentSettings::read(p, m_filter.kind)),
          m_renderer(device, p.get<MapFit>("fit") == MapFit::Samples),
          m_samplers(device) {
        m_options.fitSamples = p.get<MapFit>("fit") == MapFit::Samples;
        m_options.cullCasters = p.getBool("cull");
        m_options.depth.depthBiasConstant = m_filter.biasConstant;
        m_options.depth.depthBiasSlope = m_filter.biasSlope;
        m_options.depth.depthClamp = device.features().depthClamp;
        m_options.marginTexels = m_filter.marginTexels(m_moment.blur);
        m_apply = gpu::createComputePipeline(device, applySpirv(m_filter.kind), sizeof(ApplyPush));
        if (isMomentFilter(m_filter.kind))
            m_momentMaps.emplace(device, m_filter.kind, m_moment, false);
        if (p.getBool("stats")) m_density.emplace(device, TexelDensityPass::Source::LightXform);
    }

    shadow::TechniqueOutput addPasses(shadow::FrameContext& ctx) override;

    std::map<std::string, double> counters() const override {
        std::map<std::string, double> c = m_renderer.counters();
        c["resolution"] = double(m_used);
        c["bytes_depth"] = double(m_depthBytes);
        c["bytes_moments"] = double(m_momentBytes);
        c["taps"] = double(taps());
        return c;
    }
    uint64_t persistentBytes() const override { return m_renderer.persistentBytes(); }

  private:
    int taps() const {
        switch (m_filter.kind) {
            case Filter::Hard:
                return 1;
            case Filter::Pcf2x2:
                return 4;
            case Filter::Pcf:
                return m_filter.kernel * m_filter.kernel;
            case Filter::Poisson:
                return 16;
            case Filter::Evsm:
            case Filter::Msm:
                return 4;  // one bilinear lookup of the blurred moments
        }
        return 0;
    }
    gpu::Device& m_device;
    uint32_t m_resolution;
    MapFilter m_filter;
    MomentSettings m_moment;  // EVSM, MSM
    ShadowMapRenderer m_renderer;
    ShadowMapOptions m_options;
    MapSamplers m_samplers;
    gpu::Pipeline m_apply;
    std::optional<MomentMaps> m_momentMaps;     // EVSM, MSM
    std::optional<TexelDensityPass> m_density;  // shadowmap.stats
    uint32_t m_used = 0;
    uint64_t m_depthBytes = 0, m_momentBytes = 0;
};

shadow::TechniqueOutput ShadowMapTechnique::addPasses(shadow::FrameContext& ctx) {
    const uint32_t w = ctx.view.width, h = ctx.view.height;
    // auto: about one texel per eye pixel, like the IZB's grid.
    const uint32_t res =
        m_resolution ? m_resolution
                     : uint32_t(std::clamp(std::ceil(std::sqrt(double(w) * h) / 64.0) * 64.0, 256.0,
                                           8192.0));
    const uint64_t texels = uint64_t(res) * res;
    m_depthBytes = texels * 4;
    m_momentBytes = m_momentMaps ? m_momentMaps->bytes(res, 1) : 0;
    checkMapBytes(m_device, "shadowmap.resolution=" + std::to_string(res),
                  m_depthBytes + m_momentBytes);
    if (res > m_device.features().maxImageDimension2D) {
        throw std::runtime_error(
            "shadowmap.resolution=" + std::to_string(res) + " exceeds the device's " +
            std::to_string(m_device.features().maxImageDimension2D) + " texel image limit");
    }
    m_used = res;
    m_options.depth.resolution = res;
    ShadowMap map = m_renderer.add(ctx, m_options, "shadowmap");
    graph::RenderGraph& g = ctx.graph;
    graph::ImageHandle moments =
        m_momentMaps ? m_momentMaps->add(g, map.depth, res, 1, m_samplers, "shadowmap") : map.depth;

    ApplyPush pc{};
    pc.size = glm::uvec4(w, h, res, uint32_t(m_filter.kind));
    pc.params = glm::vec4(m_filter.normalOffset * m_filter.reach(), m_filter.tapParameter(),
                          m_filter.receiverPlane ? 1.0f : 0.0f, m_moment.bleed);
    pc.evsm = m_moment.applyMembers();
    struct Data {
        graph::ImageHandle visibility;
    };
    graph::ImageHandle vis =
        g.createImage("visibility/shadowmap", {w, h, 1, render::kVisibilityFormat});
    const render::GBuffer gb = ctx.gbuffer;
    shadow::TechniqueOutput out;
    out.visibility = graph::addTypedPass<Data>(
                         g, "shadowmap.apply", graph::PassKind::Compute,
                         [&](graph::PassBuilder& b, Data& d) {
                             b.read(map.xform, Usage::Storage);
                             b.read(gb.position, Usage::Sampled);
                             b.read(gb.geoNormal, Usage::Sampled);
                             b.read(map.depth, Usage::Sampled);
                             if (moments != map.depth) b.read(moments, Usage::Sampled);
                             d.visibility = b.write(vis, Usage::Storage, graph::Contents::Discard);
                         },
                         [this, map, moments, gb, pc, w, h](const Data& d, graph::PassContext& c) {
                             VkCommandBuffer cmd = c.commandBuffer();
                             constexpr auto kRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
                             m_apply.bind(cmd);
                             m_apply.pushBuffer(cmd, 0, kSsbo, c.buffer(map.xform));
                             m_apply.pushImage(cmd, 1, kTex, c.imageView(gb.position), kRead,
                                               m_samplers.nearest());
                             m_apply.pushImage(cmd, 2, kTex, c.imageView(gb.geoNormal), kRead,
                                               m_samplers.nearest());
                             m_apply.pushImage(cmd, 3, kTex, c.imageView(map.depth), kRead,
                                               m_samplers.nearest());
                             m_apply.pushImage(cmd, 4, kTex, c.imageView(map.depth), kRead,
                                               m_samplers.compare());
                             // Without moments the binding holds the depth map: valid, never read.
                             m_apply.pushImage(
                                 cmd, 5, kTex, c.imageView(moments), kRead,
                                 moments != map.depth ? m_samplers.linear() : m_samplers.nearest());
                             m_apply.pushImage(cmd, 6, kImage, c.imageView(d.visibility),
                                               VK_IMAGE_LAYOUT_GENERAL, VK_NULL_HANDLE);
                             m_apply.pushConstants(cmd, &pc, sizeof pc);
                             vkCmdDispatch(cmd, gpu::groupCount(w, 8), gpu::groupCount(h, 8), 1);
                         })
                         .visibility;
    if (m_density)
        out.debugImages.push_back(
            {"texel_density",
             m_density->add(ctx, map.xform, res, 1, m_samplers.nearest(), "shadowmap")});
    return out;
}

const shadow::TechniqueInfo kShadowMap{
    "shadowmap",
    "one filtered shadow map: constant, slope, normal-offset and receiver-plane biases; hard, "
    "2x2 hardware PCF, n x n PCF, Poisson-disc PCF, EVSM or MSM",
    shadow::concatParams(
        {
            ParamDecl::resolution("resolution", 2048, 256, 16384,
                                  "depth map texels per side (the device's limit applies); auto = "
                                  "about one texel per eye pixel"),
            ParamDecl::enumeration(
                "fit", MapFit::Samples,
                "light frustum fitted to the scene bounds, or on the GPU to the "
                "visible samples (directional lights; spot lights use their cone)"),
            ParamDecl::boolean("cull", true,
                               "draw only the caster clusters inside the light's volume (GPU "
                               "culling against the fitted frustum, indirect draws)"),
        },
        mapFilterParams({FilterKind::Hard, FilterKind::Pcf2x2, FilterKind::Pcf, FilterKind::Poisson,
                         FilterKind::Evsm, FilterKind::Msm}),
        momentParams(),
        {
            ParamDecl::boolean("stats", false,
                               "the texel_density debug image: eye samples per shadow texel, per "
                               "pixel (the IZB list length's twin)",
                               true),
        }),
    [](gpu::Device& device, const shadow::ParamSet& p) {
        return std::make_unique<ShadowMapTechnique>(device, p);
    },
    {
        Out::counter("resolution", "texels", "map texels per side (auto resolved)"),
        Out::counter("taps", "texels", "depth texels one lookup reads"),
        Out::counter("bytes_depth", "bytes", "the depth map"),
        Out::counter("bytes_moments", "bytes",
                     "EVSM (16 bytes a texel) or MSM (8) moments and blur targets; 0 otherwise"),
        Out::counter("caster_clusters", "clusters", "the scene's caster clusters"),
        Out::counter("caster_clusters_drawn", "clusters", "clusters inside the light's volume"),
        Out::counter("caster_triangles_drawn", "triangles", "their triangles"),
        Out::image("texel_density", "samples per texel",
                   "eye samples per shadow texel, per pixel (the IZB list length's twin)",
                   {"shadowmap.stats=true"}),
    }};
SHADOWLAB_REGISTER_TECHNIQUE(kShadowMap);

}  // namespace

}  // namespace shadowlab::shadowmap
