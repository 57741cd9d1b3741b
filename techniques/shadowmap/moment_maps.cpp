#include "techniques/shadowmap/moment_maps.h"

#include <algorithm>
#include <stdexcept>

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"
#include "shaders/moments_blur_comp_evsm.h"
#include "shaders/moments_blur_comp_evsm_array.h"
#include "shaders/moments_blur_comp_msm.h"
#include "shaders/moments_blur_comp_msm_array.h"
#include "shaders/moments_comp_evsm.h"
#include "shaders/moments_comp_evsm_array.h"
#include "shaders/moments_comp_msm.h"
#include "shaders/moments_comp_msm_array.h"
#include "techniques/shadowmap/map_interface.h"
#include "techniques/shadowmap/map_samplers.h"

namespace shadowlab::shadowmap {

using graph::Usage;
using shadow::ParamDecl;

namespace {

constexpr auto kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
constexpr auto kImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;

// EVSM's moments need fp32 (exponents up to 42); MSM's are quantised to 16 bits (msm.h).
VkFormat formatOf(FilterKind kind) {
    return kind == FilterKind::Msm ? VK_FORMAT_R16G16B16A16_UNORM : VK_FORMAT_R32G32B32A32_SFLOAT;
}

using Spirv = std::span<const uint32_t>;

Spirv momentsSpirv(FilterKind kind, bool arrays) {
    if (kind == FilterKind::Msm)
        return arrays ? Spirv(kMomentsCompMsmArraySpv) : Spirv(kMomentsCompMsmSpv);
    return arrays ? Spirv(kMomentsCompEvsmArraySpv) : Spirv(kMomentsCompEvsmSpv);
}

Spirv blurSpirv(FilterKind kind, bool arrays) {
    if (kind == FilterKind::Msm)
        return arrays ? Spirv(kMomentsBlurCompMsmArraySpv) : Spirv(kMomentsBlurCompMsmSpv);
    return arrays ? Spirv(kMomentsBlurCompEvsmArraySpv) : Spirv(kMomentsBlurCompEvsmSpv);
}

}  // namespace

void checkMapBytes(const gpu::Device& device, const std::string& what, uint64_t bytes) {
    const VkPhysicalDeviceMemoryProperties& m = device.memoryProperties();
    VkDeviceSize largest = 0;
    for (uint32_t i = 0; i < m.memoryHeapCount; ++i)
        if (m.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            largest = std::max(largest, m.memoryHeaps[i].size);
    const uint64_t limit = largest / 4 * 3;
    if (bytes > limit) {
        throw std::runtime_error(what + " needs " + std::to_string(bytes >> 20) +
                                 " MiB of maps, over the " + std::to_string(limit >> 20) +
                                 " MiB (three quarters of the device's memory) it may use");
    }
}

std::vector<ParamDecl> momentParams() {
    return {
        ParamDecl::integer("evsm_blur", 2, 0, 8,
                           "evsm: box blur radius, texels (2 r + 1 taps per axis)", true)
            .when("filter", {"evsm"}),
        ParamDecl::real("evsm_bleed", 0.2, 0.0, 0.9, "evsm: light-bleeding reduction")
            .when("filter", {"evsm"}),
        ParamDecl::real("evsm_positive", 40.0, 1.0, 42.0,
                        "evsm: positive exponent (42 is the fp32 limit)")
            .when("filter", {"evsm"}),
        ParamDecl::real("evsm_negative", 5.0, 1.0, 42.0, "evsm: negative exponent")
            .when("filter", {"evsm"}),
        ParamDecl::integer("msm_blur", 2, 0, 8,
                           "msm: box blur radius, texels (2 r + 1 taps per axis)", true)
            .when("filter", {"msm"}),
        ParamDecl::real("msm_bias", 6e-5, 0.0, 0.01,
                        "msm: moment bias (the moments mixed towards a wide distribution's; "
                        "keeps the 16-bit moments solvable)")
            .when("filter", {"msm"}),
        ParamDecl::real("msm_bleed", 0.0, 0.0, 0.9, "msm: light-bleeding reduction")
            .when("filter", {"msm"}),
    };
}

MomentSettings MomentSettings::read(const shadow::ParamSet& p, FilterKind kind) {
    MomentSettings s;
    if (kind == FilterKind::Evsm) {
        s.blur = int(p.getInt("evsm_blur"));
        s.bleed = float(p.getFloat("evsm_bleed"));
        s.exponents =
            glm::vec2(float(p.getFloat("evsm_positive")), float(p.getFloat("evsm_negative")));
    } else if (kind == FilterKind::Msm) {
        s.blur = int(p.getInt("msm_blur"));
        s.bleed = float(p.getFloat("msm_bleed"));
        s.momentBias = float(p.getFloat("msm_bias"));
    }
    return s;
}

MomentMaps::MomentMaps(gpu::Device& device, FilterKind kind, const MomentSettings& settings,
                       bool arrays)
    : m_kind(kind), m_settings(settings), m_arrays(arrays) {
    if (!isMomentFilter(kind)) throw std::logic_error("MomentMaps: not a moment filter");
    m_moments = gpu::createComputePipeline(device, momentsSpirv(kind, arrays), sizeof(MomentsPush));
    m_blur = gpu::createComputePipeline(device, blurSpirv(kind, arrays), sizeof(MomentsPush));
}

uint64_t MomentMaps::bytes(uint32_t res, uint32_t layers) const {
    const uint64_t texel = m_kind == FilterKind::Msm ? 8 : 16;
    return uint64_t(res) * res * layers * texel * (m_settings.blur > 0 ? 3 : 1);
}

graph::ImageHandle MomentMaps::add(graph::RenderGraph& g, graph::ImageHandle depth, uint32_t res,
                                   uint32_t layers, const MapSamplers& samplers,
                                   const std::string& name) const {
    struct Data {
        graph::ImageHandle out;
    };
    const uint32_t groups = gpu::groupCount(res, 8);
    const VkSampler nearest = samplers.nearest();
    auto pass = [&](const std::string& passName, graph::ImageHandle src, const gpu::Pipeline& pipe,
                    uint32_t direction) {
        graph::ImageHandle dst =
            g.createImage(passName, {res, res, layers, formatOf(m_kind), m_arrays});
        MomentsPush pc{glm::uvec4(res, uint32_t(m_settings.blur), direction, 0),
                       glm::vec4(m_settings.exponents, 0, 0)};
        return graph::addTypedPass<Data>(
                   g, passName, graph::PassKind::Compute,
                   [&](graph::PassBuilder& b, Data& d) {
                       b.read(src, Usage::Sampled);
                       d.out = b.write(dst, Usage::Storage, graph::Contents::Discard);
                   },
                   [&pipe, src, pc, groups, layers, nearest](const Data& d, graph::PassContext& c) {
                       VkCommandBuffer cmd = c.commandBuffer();
                       pipe.bind(cmd);
                       pipe.pushImage(cmd, 0, kTex, c.imageView(src),
                                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, nearest);
                       pipe.pushImage(cmd, 1, kImage, c.imageView(d.out), VK_IMAGE_LAYOUT_GENERAL,
                                      VK_NULL_HANDLE);
                       pipe.pushConstants(cmd, &pc, sizeof pc);
                       vkCmdDispatch(cmd, groups, groups, layers);  // a layer per z
                   })
            .out;
    };
    graph::ImageHandle m = pass(name + ".moments", depth, m_moments, 0);
    if (m_settings.blur == 0) return m;
    m = pass(name + ".blur_x", m, m_blur, 0);
    return pass(name + ".blur_y", m, m_blur, 1);
}

}  // namespace shadowlab::shadowmap
