#include "apps/compare/layer_reduction.h"

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <string_view>

namespace shadowlab::compare {

namespace {

constexpr std::array<const char*, 3> kCounters = {"simt_steps_w32", "triangles_drawn",
                                                  "traverse_fragments"};

// Parameters the baseline differs in from the rows by design, so they do not count against a
// candidate baseline.
constexpr std::array<std::string_view, 3> kCompared = {"izb.fit", "izb.hotspot", "izb.cascades"};

std::string param(const Json& run, std::string_view name) {
    return textAt(run, {"params", name});
}

// A measured IZB run with every counter the comparison divides.
bool takesPart(const Json& run) {
    if (runFailed(run) || textAt(run, {"technique"}) != "izb") return false;
    if (!numberAt(run, {"samples_per_pixel"})) return false;
    return std::all_of(kCounters.begin(), kCounters.end(), [&](const char* c) {
        return numberAt(run, {"counters", c}).has_value();
    });
}

// Parameters are strings: "0", "0.0" and "00" all switch the hot spot off.
bool hotspotOff(const Json& run) {
    const auto value = parseNumber(param(run, "izb.hotspot"));
    return value && *value == 0.0;
}

bool isBaseline(const Json& run) {
    return param(run, "izb.fit") == "samples" && hotspotOff(run);
}

// Layers, or a hot spot that is on (a value that is given and does not read as 0).
bool isLayered(const Json& run) {
    return param(run, "izb.fit") == "cascades" ||
           (!param(run, "izb.hotspot").empty() && !hotspotOff(run));
}

std::optional<double> ratio(std::optional<double> numerator, std::optional<double> denominator) {
    if (!numerator || !denominator || *denominator <= 0.0) return std::nullopt;
    return *numerator / *denominator;
}

std::optional<double> counter(const Json& run, const char* name) {
    return numberAt(run, {"counters", name});
}

// The value of each parameter most of `group` holds (the smallest such value on a tie, so the
// choice does not depend on the order of the runs).
std::map<std::string, std::string> commonValues(const std::vector<const Json*>& group) {
    std::map<std::string, std::map<std::string, int>> counts;
    for (const Json* run : group) {
        for (const auto& [name, value] : stringPairs(*run, "params")) ++counts[name][value];
    }
    std::map<std::string, std::string> common;
    for (const auto& [name, values] : counts) {
        const auto most = std::max_element(values.begin(), values.end(),
                                           [](auto& a, auto& b) { return a.second < b.second; });
        common[name] = most->first;
    }
    return common;
}

const Json* chooseBaseline(const std::vector<const Json*>& group) {
    const std::map<std::string, std::string> common = commonValues(group);
    const Json* best = nullptr;
    size_t bestDifferences = 0;
    for (const Json* run : group) {
        if (!isBaseline(*run)) continue;
        size_t differences = 0;
        for (const auto& [name, value] : common) {
            const bool compared =
                std::find(kCompared.begin(), kCompared.end(), name) != kCompared.end();
            if (!compared && param(*run, name) != value) ++differences;
        }
        if (!best || differences < bestDifferences) {
            best = run;
            bestDifferences = differences;
        }
    }
    return best;
}

LayerReductionRow row(const Json& run, const Json& baseline) {
    LayerReductionRow r;
    r.run = &run;
    r.stepsCut = ratio(counter(baseline, "simt_steps_w32"), counter(run, "simt_steps_w32"));
    r.triangles = ratio(counter(run, "triangles_drawn"), counter(baseline, "triangles_drawn"));
    r.fragments =
        ratio(counter(run, "traverse_fragments"), counter(baseline, "traverse_fragments"));
    r.time = ratio(numberAt(run, {"timing", "technique_ms"}),
                   numberAt(baseline, {"timing", "technique_ms"}));
    return r;
}

std::optional<LayerReduction> groupReduction(const Json& view,
                                             const std::vector<const Json*>& group, double spp) {
    LayerReduction out{&view, spp, chooseBaseline(group), {}};
    if (!out.baseline) return std::nullopt;
    // A different grid changes the steps by itself: only the layers and the hot spot may differ.
    const std::string grid = param(*out.baseline, "izb.grid");
    for (const Json* run : group) {
        if (run == out.baseline || !isLayered(*run) || param(*run, "izb.grid") != grid) continue;
        out.rows.push_back(row(*run, *out.baseline));
    }
    if (out.rows.empty()) return std::nullopt;
    return out;
}

}  // namespace

std::vector<LayerReduction> layerReductions(const ReportIndex& index) {
    std::vector<LayerReduction> reductions;
    for (const Json* view : index.views) {
        std::map<double, std::vector<const Json*>> bySpp;  // ascending samples per pixel
        for (const Json* run : index.runsOf(textAt(*view, {"id"}))) {
            if (takesPart(*run)) bySpp[*numberAt(*run, {"samples_per_pixel"})].push_back(run);
        }
        for (const auto& [spp, group] : bySpp) {
            if (auto reduction = groupReduction(*view, group, spp)) {
                reductions.push_back(std::move(*reduction));
            }
        }
    }
    return reductions;
}

}  // namespace shadowlab::compare
