#pragma once
// The filterable maps both map techniques offer (shadowmap, cascades): the depth map's texels
// as moments (EVSM: exponentially warped, RGBA32F; MSM: msm.h's quantised power moments,
// RGBA16_UNORM), blurred by a separable box, so the apply pass filters with one bilinear
// lookup. One map, or an array of maps (a layer per cascade). Its parameters are declared and
// read once (momentParams, MomentSettings::read).

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "framework/gpu/pipeline.h"
#include "framework/graph/render_graph.h"
#include "framework/shadow/params.h"
#include "techniques/shadowmap/map_filter.h"

namespace shadowlab::shadowmap {

class MapSamplers;

// Refuses, in one sentence naming `what` (e.g. "shadowmap.resolution=8192"), maps of `bytes`
// (depth and moments) over three quarters of the device's largest device-local heap (the rest
// holds the G-buffer and the scene), before anything is allocated. lavapipe has one 2 GiB heap:
// 1536 MiB.
void checkMapBytes(const gpu::Device& device, const std::string& what, uint64_t bytes);

// evsm_blur, evsm_bleed, evsm_positive, evsm_negative, msm_blur, msm_bias, msm_bleed.
std::vector<shadow::ParamDecl> momentParams();

// The parameters of the filter in use (only the moment filter's own are read).
struct MomentSettings {
    int blur = 0;             // box blur radius, texels (2 r + 1 taps per axis)
    float bleed = 0.0f;       // light-bleeding reduction
    glm::vec2 exponents{0};   // EVSM: positive and negative exponents
    float momentBias = 0.0f;  // MSM

    static MomentSettings read(const shadow::ParamSet& p, FilterKind kind);
    // The apply pass's `evsm` push member: the exponents and the MSM moment bias.
    glm::vec4 applyMembers() const { return glm::vec4(exponents, momentBias, 0.0f); }
};

class MomentMaps {
  public:
    // kind: Evsm or Msm; arrays: the depth maps are array images (cascades).
    MomentMaps(gpu::Device& device, FilterKind kind, const MomentSettings& settings, bool arrays);

    // The moments of `depth` (res x res, `layers` layers), blurred: passes `<name>.moments`,
    // `<name>.blur_x` and `<name>.blur_y`.
    [[nodiscard]] graph::ImageHandle add(graph::RenderGraph& g, graph::ImageHandle depth,
                                         uint32_t res, uint32_t layers, const MapSamplers& samplers,
                                         const std::string& name) const;
    // Bytes of the moment images add() creates (the blur's two targets included).
    [[nodiscard]] uint64_t bytes(uint32_t res, uint32_t layers) const;

  private:
    FilterKind m_kind;
    MomentSettings m_settings;
    bool m_arrays;
    gpu::Pipeline m_moments, m_blur;
};

}  // namespace shadowlab::shadowmap
