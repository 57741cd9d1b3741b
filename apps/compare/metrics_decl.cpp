#include "apps/compare/metrics_decl.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace shadowlab::compare {

namespace {

constexpr const char* kMetricsFormat = "shadowlab-metrics-1";

std::vector<MetricDecl> makeDecls() {
    using enum MetricFormat;
    std::vector<MetricDecl> decls = {
        // The supersampled truth's primary rays also antialias the geometry's silhouettes,
        // which no 1 spp shadow technique can match: its MAE mixes both kinds of aliasing.
        {.name = "truth_mae",
         .unit = "visibility",
         .help = "visibility MAE against the antialiased truth (includes geometric aliasing)",
         .source = "error_truth",
         .field = "mae",
         .splits = {"all", "edge", "interior"},
         .tableTitle = "truth MAE (antialiased)",
         .format = Number,
         .digits = 3},
        // Shadow aliasing apart from geometric aliasing: the same-samples reference at 32 spp,
        // averaged per pixel (compare_runner.cpp's kShadowTruthSpp).
        {.name = "shadow_mae",
         .unit = "visibility",
         .help = "visibility MAE against the shadow-only truth (same samples at 32 spp)",
         .source = "error_shadow",
         .field = "mae",
         .splits = {"all", "edge", "interior"},
         .tableTitle = "shadow-only MAE",
         .format = Number,
         .digits = 3,
         .onlyWhenPresent = true},
        // Perceived difference of the lit images (metrics/flip.h, 67 pixels per degree).
        {.name = "flip_mean",
         .unit = "FLIP (0..1)",
         .help = "mean LDR-FLIP of the lit image against the truth's lit image",
         .source = "flip",
         .field = "mean",
         .splits = {"all", "edge", "interior"},
         .tableTitle = "FLIP",
         .format = Number,
         .digits = 3,
         .onlyWhenPresent = true},
        {.name = "same_wrong_fraction",
         .unit = "fraction of pixels",
         .help = "share of pixels more than 1/64 off the same-samples reference",
         .source = "error_same",
         .field = "wrong_fraction",
         .splits = {"interior", "edge"},
         .tableTitle = "same-samples wrong",
         .format = Percent,
         .digits = 3},
        // Light leaking (moment filters, biases): lit where the same samples are shadowed.
        {.name = "same_false_lit",
         .unit = "fraction of pixels",
         .help = "share of pixels lit (more than 1/64) where the same-samples reference is "
                 "shadowed: light leaking",
         .source = "error_same",
         .field = "false_lit_fraction",
         .splits = {"interior"}},
        {.name = "same_mae",
         .unit = "visibility",
         .help = "visibility MAE against the same-samples reference",
         .source = "error_same",
         .field = "mae",
         .splits = {"all"}},
        {.name = "truth_rmse",
         .unit = "visibility",
         .help = "visibility RMSE against the truth",
         .source = "error_truth",
         .field = "rmse",
         .splits = {"all"}},
        // Views in motion (sweep "sequence", sequence_runner.h): per-pixel excess flicker
        // against each frame's same-samples reference, and the frame-time spread.
        {.name = "flicker_excess",
         .unit = "visibility per frame",
         .help = "per pixel, the frame-to-frame visibility change beyond the reference's, "
                 "mean over pixels and frame pairs (metrics::excessFlicker)",
         .source = "error_sequence",
         .field = "flicker.excess",
         .scope = MetricScope::PerSequence,
         .tableTitle = "flicker excess",
         .format = Number,
         .digits = 3,
         .onlyWhenPresent = true},
        {.name = "flicker_edge",
         .unit = "visibility per frame",
         .help = "flicker_excess over the pixels a shadow edge crosses in some frame",
         .source = "error_sequence",
         .field = "flicker.edge",
         .scope = MetricScope::PerSequence,
         .onlyWhenPresent = true},
        {.name = "flicker_interior",
         .unit = "visibility per frame",
         .help = "flicker_excess over the other pixels",
         .source = "error_sequence",
         .field = "flicker.interior",
         .scope = MetricScope::PerSequence,
         .onlyWhenPresent = true},
        {.name = "flicker_pixels",
         .unit = "fraction",
         .help = "share of pixels whose excess flicker over the sequence exceeds 1/64",
         .source = "error_sequence",
         .field = "flicker.flickering",
         .scope = MetricScope::PerSequence,
         .tableTitle = "flickering pixels",
         .format = Percent,
         .digits = 3,
         .onlyWhenPresent = true},
        {.name = "sequence_worst_wrong",
         .unit = "fraction",
         .help = "the sequence's worst frame: wrong pixels against its same-samples reference",
         .source = "error_sequence",
         .field = "error_same.worst_wrong_fraction",
         .scope = MetricScope::PerSequence,
         .onlyWhenPresent = true},
        {.name = "sequence_truth_mae",
         .unit = "visibility",
         .help = "visibility MAE against each frame's truth, mean over the sequence's frames",
         .source = "error_sequence",
         .field = "error_truth.mean_mae",
         .scope = MetricScope::PerSequence,
         .tableTitle = "sequence truth MAE",
         .format = Number,
         .digits = 4,
         .onlyWhenPresent = true},
        {.name = "frame_p95_ms",
         .unit = "ms",
         .help = "technique time, 95th percentile over the sequence's frames",
         .source = "error_sequence",
         .field = "time_ms.p95",
         .scope = MetricScope::PerSequence,
         .tableTitle = "p95 ms",
         .format = Number,
         .digits = 3,
         .onlyWhenPresent = true},
        {.name = "frame_max_ms",
         .unit = "ms",
         .help = "technique time, slowest frame of the sequence",
         .source = "error_sequence",
         .field = "time_ms.max",
         .scope = MetricScope::PerSequence,
         .onlyWhenPresent = true},
        {.name = "frame_cv",
         .unit = "ratio",
         .help = "technique time over the sequence: standard deviation / mean",
         .source = "error_sequence",
         .field = "time_ms.cv",
         .scope = MetricScope::PerSequence,
         .onlyWhenPresent = true},
    };
    checkMetricDecls(decls);
    return decls;
}

std::vector<std::string> splitKeys(const std::string& dotted) {
    std::vector<std::string> keys;
    size_t from = 0;
    for (size_t dot = dotted.find('.'); dot != std::string::npos; dot = dotted.find('.', from)) {
        keys.push_back(dotted.substr(from, dot - from));
        from = dot + 1;
    }
    keys.push_back(dotted.substr(from));
    return keys;
}

MetricColumn makeColumn(const MetricDecl& decl, const std::string& split) {
    MetricColumn column{&decl, split, decl.name, splitKeys(decl.source)};
    if (!split.empty()) {
        const size_t word = decl.name.find('_');
        column.name = decl.name.substr(0, word) + "_" + split + decl.name.substr(word);
        column.path.push_back(split);
    }
    for (std::string& key : splitKeys(decl.field)) column.path.push_back(std::move(key));
    return column;
}

[[noreturn]] void fail(const MetricDecl& decl, const std::string& why) {
    throw std::logic_error("metric declaration '" + decl.name + "' " + why + ".");
}

void checkDecl(const MetricDecl& decl) {
    if (decl.name.empty() || decl.source.empty() || decl.field.empty()) {
        fail(decl, "needs a name, a source and a field");
    }
    if (decl.digits < 1 || decl.digits > 17) fail(decl, "needs 1 to 17 digits");
    if (decl.scope == MetricScope::PerSequence) {
        if (!decl.splits.empty()) fail(decl, "is per sequence and so has no splits");
        return;
    }
    if (decl.splits.empty()) fail(decl, "is per frame and needs at least one split");
    const size_t word = decl.name.find('_');
    if (word == 0 || word == std::string::npos || word + 1 == decl.name.size()) {
        fail(decl, "needs a name of two words (the split goes between them)");
    }
    std::set<std::string> seen;
    for (const std::string& split : decl.splits) {
        if (split != "all" && split != "edge" && split != "interior") {
            fail(decl, "has the unknown split '" + split + "'");
        }
        if (!seen.insert(split).second) fail(decl, "names the split '" + split + "' twice");
    }
}

}  // namespace

const std::vector<MetricDecl>& metricDecls() {
    static const std::vector<MetricDecl> kDecls = makeDecls();
    return kDecls;
}

const std::vector<MetricColumn>& errorTimeMetrics() {
    static const std::vector<MetricColumn> kColumns = [] {
        const std::vector<MetricColumn> columns = metricColumns(metricDecls());
        std::vector<MetricColumn> plotted;
        for (std::string_view name : kErrorTimeMetrics) {
            const MetricColumn* found = findColumn(columns, name);
            if (!found) {
                throw std::logic_error("the error-time metric '" + std::string(name) +
                                       "' is not declared in metricDecls().");
            }
            plotted.push_back(*found);
        }
        return plotted;
    }();
    return kColumns;
}

const MetricColumn& errorTimeMetric() {
    return errorTimeMetrics().front();
}

const MetricColumn& errorTimeMetricNamed(std::string_view name) {
    for (const MetricColumn& column : errorTimeMetrics())
        if (column.name == name) return column;
    std::string known;
    for (const MetricColumn& column : errorTimeMetrics())
        known += (known.empty() ? "" : ", ") + column.name;
    throw std::invalid_argument("unknown error-time metric '" + std::string(name) +
                                "' (known: " + known + ").");
}

std::string metricShortTitle(const MetricColumn& column) {
    const std::string title =
        column.decl->tableTitle.empty() ? column.decl->name : column.decl->tableTitle;
    return column.split.empty() || column.split == "all" ? title : title + ", " + column.split;
}

std::vector<MetricColumn> metricColumns(const std::vector<MetricDecl>& decls) {
    std::vector<MetricColumn> columns;
    for (const MetricDecl& decl : decls) {
        if (decl.scope == MetricScope::PerSequence) {
            columns.push_back(makeColumn(decl, ""));
            continue;
        }
        for (const std::string& split : decl.splits) columns.push_back(makeColumn(decl, split));
    }
    return columns;
}

std::vector<MetricColumn> presentColumns(const std::vector<MetricDecl>& decls,
                                         const std::vector<const Json*>& runs) {
    std::vector<MetricColumn> present;
    for (MetricColumn& column : metricColumns(decls)) {
        const bool shown = !column.decl->onlyWhenPresent ||
                           std::any_of(runs.begin(), runs.end(), [&](const Json* run) {
                               return metricValue(*run, column) != nullptr;
                           });
        if (shown) present.push_back(std::move(column));
    }
    return present;
}

const MetricColumn* findColumn(const std::vector<MetricColumn>& columns, std::string_view name) {
    const auto it = std::find_if(columns.begin(), columns.end(),
                                 [&](const MetricColumn& c) { return c.name == name; });
    return it == columns.end() ? nullptr : &*it;
}

const Json* metricValue(const Json& run, const MetricColumn& column) {
    const Json* node = &run;
    for (const std::string& key : column.path) {
        node = findAt(*node, {key});
        if (!node) return nullptr;
    }
    return node->is_null() ? nullptr : node;
}

std::optional<double> metricNumber(const Json& run, const MetricColumn& column) {
    const Json* node = metricValue(run, column);
    if (!node || !node->is_number()) return std::nullopt;
    const double value = node->get<double>();
    if (!std::isfinite(value)) return std::nullopt;
    return value;
}

void checkMetricDecls(const std::vector<MetricDecl>& decls) {
    for (const MetricDecl& decl : decls) checkDecl(decl);
    std::set<std::string> names;
    for (const MetricColumn& column : metricColumns(decls)) {
        if (!names.insert(column.name).second) {
            fail(*column.decl, "gives the column '" + column.name + "', which is already taken");
        }
    }
}

nlohmann::json metricsJson(const std::vector<MetricDecl>& decls,
                           const std::vector<const Json*>& runs) {
    const std::vector<MetricColumn> present = presentColumns(decls, runs);
    nlohmann::json list = nlohmann::json::array();
    for (const MetricDecl& decl : decls) {
        nlohmann::json columns = nlohmann::json::array();
        for (const MetricColumn& column : present) {
            if (column.decl == &decl) columns.push_back(column.name);
        }
        if (columns.empty()) continue;
        list.push_back(
            {{"name", decl.name},
             {"unit", decl.unit},
             {"lower_is_better", decl.lowerIsBetter},
             {"help", decl.help},
             {"source", decl.source},
             {"field", decl.field},
             {"splits", decl.splits},
             {"scope", decl.scope == MetricScope::PerFrame ? "per_frame" : "per_sequence"},
             {"columns", columns}});
    }
    return {{"format", kMetricsFormat}, {"metrics", list}};
}

}  // namespace shadowlab::compare
