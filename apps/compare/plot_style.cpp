#include "apps/compare/plot_style.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "apps/compare/gnuplot.h"
#include "apps/compare/report_data.h"

namespace shadowlab::compare {

namespace {

// Families in the colours of the "tab10" set, distinct for the common colour-vision
// deficiencies as far as a few colours can be.
constexpr std::array<std::pair<std::string_view, const char*>, 6> kFamilies = {{
    {"izb", "#1f77b4"},
    {"shadowmap", "#ff7f0e"},
    {"cascades", "#2ca02c"},
    {"vsm", "#9467bd"},
    {"raytraced", "#d62728"},
    {"reference", "#404040"},
}};
constexpr std::array<const char*, 4> kSpareFamilies = {"#8c564b", "#e377c2", "#17becf", "#bcbd22"};

// Build blue, cull green, depth orange, traverse red, resolve purple, apply brown, debug grey.
constexpr std::array<std::array<int, 3>, 7> kStageRgb = {{
    {31, 119, 180},
    {44, 160, 44},
    {255, 127, 14},
    {214, 39, 40},
    {148, 103, 189},
    {140, 86, 75},
    {150, 150, 150},
}};

bool contains(std::string_view text, std::string_view part) {
    return text.find(part) != std::string_view::npos;
}

std::string hexColour(int r, int g, int b) {
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", std::clamp(r, 0, 255), std::clamp(g, 0, 255),
                  std::clamp(b, 0, 255));
    return text;
}

struct Box {
    double x0, y0, x1, y1;
    double overlap(const Box& o) const {
        const double w = std::min(x1, o.x1) - std::max(x0, o.x0);
        const double h = std::min(y1, o.y1) - std::max(y0, o.y0);
        return w > 0.0 && h > 0.0 ? w * h : 0.0;
    }
};

Box boxAt(double cx, double cy, double w, double h) {
    return {cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
}

// A tick's text: whole numbers as they are (100, not 1e+02), small ones in two digits with a
// short exponent (0.002, 1e-5).
std::string tickText(double v) {
    if (v >= 1.0 && v < 1e7 && v == std::floor(v)) return formatFixed(v, 0);
    if (v >= 1e-3) return formatNumber(v, 2);
    char text[32];
    const int exponent = int(std::floor(std::log10(v) + 1e-9));
    const double mantissa = v / std::pow(10.0, exponent);
    if (std::abs(mantissa - std::round(mantissa)) < 1e-6)
        std::snprintf(text, sizeof text, "%.0fe%d", mantissa, exponent);
    else
        std::snprintf(text, sizeof text, "%.1fe%d", mantissa, exponent);
    return text;
}

}  // namespace

std::string familyColour(std::string_view technique) {
    for (const auto& [name, colour] : kFamilies)
        if (name == technique) return colour;
    size_t hash = 0;
    for (char c : technique) hash = hash * 31 + size_t(static_cast<unsigned char>(c));
    return kSpareFamilies[hash % kSpareFamilies.size()];
}

PassStage passStage(std::string_view name) {
    // Order matters: "izb.layers.cull" is culling, "cascades.density.count" debug output.
    if (contains(name, ".stats") || contains(name, ".density")) return PassStage::Debug;
    if (contains(name, ".cull")) return PassStage::Cull;
    if (contains(name, ".depth")) return PassStage::Depth;
    if (contains(name, ".traverse") || contains(name, ".trace")) return PassStage::Traverse;
    if (contains(name, ".resolve") || contains(name, ".blur") || contains(name, ".moments") ||
        contains(name, ".mask"))
        return PassStage::Resolve;
    if (contains(name, ".apply") || name.starts_with("upload.")) return PassStage::Apply;
    return PassStage::Build;  // fit, bounds, setup, partition, build, clears, hot spots
}

const char* stageName(PassStage stage) {
    switch (stage) {
        case PassStage::Build:
            return "build";
        case PassStage::Cull:
            return "cull";
        case PassStage::Depth:
            return "depth";
        case PassStage::Traverse:
            return "traverse";
        case PassStage::Resolve:
            return "resolve";
        case PassStage::Apply:
            return "apply";
        case PassStage::Debug:
            return "debug";
    }
    return "build";  // not reached: the switch names every stage
}

std::string stageColour(PassStage stage, size_t k, size_t n) {
    const auto& rgb = kStageRgb[size_t(stage)];
    // From 35 % darker to 45 % lighter across the stage's passes; the base colour for one.
    const double t = n <= 1 ? 0.5 : double(k) / double(n - 1);
    const double shade = -0.35 + 0.8 * t;
    std::array<int, 3> out{};
    for (size_t c = 0; c < 3; ++c) {
        const double v = shade < 0.0 ? rgb[c] * (1.0 + shade) : rgb[c] + (255 - rgb[c]) * shade;
        out[c] = int(std::lround(v));
    }
    return hexColour(out[0], out[1], out[2]);
}

std::string logTics(char axis, double lo, double hi, double zeroAt, int base) {
    std::vector<double> ticks;
    if (base == 2) {
        for (int p = int(std::floor(std::log2(lo))); p <= int(std::ceil(std::log2(hi))); ++p) {
            const double v = std::ldexp(1.0, p);
            if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
        }
        // Every other power when there are many: labels stay apart.
        while (ticks.size() > 8) {
            std::vector<double> kept;
            for (size_t i = 0; i < ticks.size(); i += 2) kept.push_back(ticks[i]);
            ticks = kept;
        }
    }
    for (int p = int(std::floor(std::log10(lo))) - 1;
         base != 2 && p <= int(std::ceil(std::log10(hi))); ++p) {
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, p);
            if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
        }
    }
    if (base != 2 && ticks.size() > 8) {
        std::erase_if(ticks, [](double v) {
            const double m = v / std::pow(10.0, std::floor(std::log10(v) + 1e-9));
            return std::abs(m - 1.0) > 1e-6;
        });
    }
    if (ticks.size() < 2) ticks = {lo, hi};
    std::string s = "set " + std::string(1, axis) + "tics (";
    for (size_t i = 0; i < ticks.size(); ++i)
        s += (i ? ", " : "") + gnuplotString(tickText(ticks[i])) + " " + formatNumber(ticks[i], 10);
    if (zeroAt > 0.0) s += ", '0' " + formatNumber(zeroAt, 10);
    return s + ")\nset m" + std::string(1, axis) + "tics default\n";
}

std::vector<LabelPlacement> placeLabels(const std::vector<LabelRequest>& labels, double widthPx,
                                        double heightPx, double markerPx) {
    std::vector<size_t> order(labels.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return labels[a].x < labels[b].x; });
    std::vector<Box> taken;
    for (const LabelRequest& l : labels) taken.push_back(boxAt(l.x, l.y, markerPx, markerPx));
    constexpr std::array<std::pair<double, double>, 8> kDirections = {
        {{1, 1}, {1, 0}, {0, 1}, {-1, 1}, {1, -1}, {-1, 0}, {0, -1}, {-1, -1}}};
    std::vector<LabelPlacement> placed(labels.size());
    for (size_t i : order) {
        const LabelRequest& l = labels[i];
        double bestOverlap = std::numeric_limits<double>::infinity();
        LabelPlacement best{l.x, l.y, false};
        for (double ring = 0; ring < 14 && bestOverlap > 0.0; ++ring) {
            const double gap = markerPx / 2 + 2.0 + ring * 0.6 * l.height;
            for (const auto& [dx, dy] : kDirections) {
                const double cx = l.x + dx * (gap + l.width / 2);
                const double cy = l.y + dy * (gap + l.height / 2);
                const Box box = boxAt(cx, cy, l.width + 2.0, l.height + 2.0);
                if (box.x0 < 0 || box.y0 < 0 || box.x1 > widthPx || box.y1 > heightPx) continue;
                double overlap = 0.0;
                for (const Box& t : taken) overlap += t.overlap(box);
                if (overlap < bestOverlap) {
                    bestOverlap = overlap;
                    best = {cx, cy, ring >= 2};
                    if (overlap == 0.0) break;
                }
            }
        }
        placed[i] = best;
        taken.push_back(boxAt(best.x, best.y, l.width + 2.0, l.height + 2.0));
    }
    return placed;
}

}  // namespace shadowlab::compare
