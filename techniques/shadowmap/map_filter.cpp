#include "techniques/shadowmap/map_filter.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace shadowlab::shadowmap {

using shadow::ParamDecl;

std::vector<ParamDecl> mapFilterParams(const std::vector<FilterKind>& kinds) {
    // One line per filter, so that a technique offering some of them describes only those.
    static const std::map<FilterKind, const char*> kHelp = {
        {FilterKind::Hard, "hard: one compare"},
        {FilterKind::Pcf2x2, "pcf2x2: hardware bilinear comparison"},
        {FilterKind::Pcf, "pcf: n x n texels (kernel)"},
        {FilterKind::Poisson, "poisson: 16-tap disc rotated per pixel (radius)"},
        {FilterKind::Evsm, "evsm: exponential variance shadow map, 4 moments, separable blur"},
        {FilterKind::Msm,
         "msm: moment shadow map (Hamburger 4MSM, 64-bit quantised moments), separable blur"},
    };
    std::vector<std::string> names;
    std::string help;
    for (FilterKind k : kinds) {
        for (const auto& [value, name] : enumNames(FilterKind{}))
            if (value == k) names.emplace_back(name);
        help += (help.empty() ? "" : "; ") + std::string(kHelp.at(k));
    }
    // A parameter of some filters applies when the filter is one of those on offer.
    auto onlyFor = [&](ParamDecl d, const std::vector<FilterKind>& some) {
        std::vector<std::string> values;
        for (FilterKind k : some)
            if (std::find(kinds.begin(), kinds.end(), k) != kinds.end())
                for (const auto& [value, name] : enumNames(FilterKind{}))
                    if (value == k) values.emplace_back(name);
        return values.empty() ? d : d.when("filter", values);
    };
    return {
        ParamDecl::choice("filter", "pcf", names, help, true),
        onlyFor(ParamDecl::integer("kernel", 3, 2, 9, "pcf: taps per axis (n x n)"),
                {FilterKind::Pcf}),
        onlyFor(ParamDecl::real("radius", 1.5, 0.5, 8.0, "poisson: disc radius, texels"),
                {FilterKind::Poisson}),
        ParamDecl::real("bias_constant", 4.0, 0.0, 1e6,
                        "rasteriser constant depth bias, in the depth format's minimum "
                        "resolvable difference"),
        ParamDecl::real("bias_slope", 1.5, 0.0, 16.0,
                        "rasteriser slope-scaled depth bias (times the triangle's depth slope)"),
        ParamDecl::real("normal_offset", 1.0, 0.0, 8.0,
                        "receiver moved along its geometric normal before the lookup, in world "
                        "sizes of one texel (of its map) at the receiver, times the filter's "
                        "reach in texels (at least 1)"),
        // Off by default: measured on Sponza (tests/shadowmap), extending the receiver's plane
        // 1-1.5 texels out to a PCF or Poisson tap crosses concave creases onto the next facet
        // and shadows lit roof tiles (up to 0.9 % of interior pixels at 512^2; 0.01 % without).
        onlyFor(ParamDecl::boolean("receiver_plane", false,
                                   "receiver-plane depth bias: each tap compares against the "
                                   "receiver plane's depth under it (hard, pcf, poisson); off by "
                                   "default, since the plane extended to a tap crosses creases"),
                {FilterKind::Hard, FilterKind::Pcf, FilterKind::Poisson}),
    };
}

MapFilter MapFilter::read(const shadow::ParamSet& p) {
    MapFilter f;
    f.kind = p.get<FilterKind>("filter");
    f.kernel = int(p.getInt("kernel"));
    f.radius = float(p.getFloat("radius"));
    f.biasConstant = float(p.getFloat("bias_constant"));
    f.biasSlope = float(p.getFloat("bias_slope"));
    f.normalOffset = float(p.getFloat("normal_offset"));
    f.receiverPlane = p.getBool("receiver_plane");
    return f;
}

float MapFilter::reach() const {
    switch (kind) {
        case FilterKind::Poisson:
            return std::max(1.0f, radius);
        case FilterKind::Pcf:
            return std::max(1.0f, 0.5f * float(kernel - 1));
        case FilterKind::Hard:
        case FilterKind::Pcf2x2:
        case FilterKind::Evsm:
        case FilterKind::Msm:
            return 1.0f;
    }
    return 1.0f;
}

float MapFilter::tapParameter() const {
    return kind == FilterKind::Poisson ? radius : float(kernel);
}

float MapFilter::marginTexels(int momentBlur) const {
    float footprint = 1.0f;
    switch (kind) {
        case FilterKind::Pcf:
            footprint = 0.5f * float(kernel);
            break;
        case FilterKind::Poisson:
            footprint = radius;
            break;
        case FilterKind::Evsm:
        case FilterKind::Msm:
            footprint = float(momentBlur);
            break;
        case FilterKind::Hard:
        case FilterKind::Pcf2x2:
            break;
    }
    return 2.0f + std::ceil(normalOffset * std::max(1.0f, radius)) + footprint;
}

}  // namespace shadowlab::shadowmap
