#pragma once
// The filter block every map-based technique shares (shadowmap, cascades): the filter and its
// kernel or radius, the rasteriser's depth biases, the normal offset and the receiver-plane
// bias, declared once (mapFilterParams) and read once (MapFilter::read), with the reach and
// margin rules that follow from them.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "framework/shadow/params.h"

namespace shadowlab::shadowmap {

// shadow_filter.glsl's SM_FILTER_* values.
enum class FilterKind : uint32_t { Hard = 0, Pcf2x2 = 1, Pcf = 2, Poisson = 3, Evsm = 4, Msm = 5 };
constexpr std::array<std::pair<FilterKind, const char*>, 6> enumNames(FilterKind) {
    return {{{FilterKind::Hard, "hard"},
             {FilterKind::Pcf2x2, "pcf2x2"},
             {FilterKind::Pcf, "pcf"},
             {FilterKind::Poisson, "poisson"},
             {FilterKind::Evsm, "evsm"},
             {FilterKind::Msm, "msm"}}};
}

// Filters that blur a moment map instead of comparing depths.
constexpr bool isMomentFilter(FilterKind k) {
    return k == FilterKind::Evsm || k == FilterKind::Msm;
}

// The block's declarations, in this order: filter (one of `kinds`, default pcf), kernel,
// radius, bias_constant, bias_slope, normal_offset, receiver_plane.
std::vector<shadow::ParamDecl> mapFilterParams(const std::vector<FilterKind>& kinds);

struct MapFilter {
    FilterKind kind = FilterKind::Pcf;
    int kernel = 3;                               // pcf: taps per axis
    float radius = 1.5f;                          // poisson: disc radius, texels
    float biasConstant = 4.0f, biasSlope = 1.5f;  // the rasteriser's, in Vulkan's units
    float normalOffset = 1.0f;  // world sizes of one texel at the receiver, times reach()
    bool receiverPlane = false;

    static MapFilter read(const shadow::ParamSet& p);
    // How far the filter's taps reach from the lookup, in texels (at least 1): a tap r texels
    // out samples the receiver's own surface r texels away, so the normal offset scales with it
    // (measured: Poisson r = 1.5 with a 1-texel offset darkened 3.9 % of a grazed face's pixels).
    float reach() const;
    // The apply pass's filter parameter: the Poisson radius, else the PCF kernel.
    float tapParameter() const;
    // The light frustum's margin, texels: the widest footprint plus the normal offset;
    // `momentBlur` is the EVSM or MSM blur radius (0 without them).
    float marginTexels(int momentBlur = 0) const;
};

}  // namespace shadowlab::shadowmap
