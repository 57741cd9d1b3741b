#include "apps/compare/report_data.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "apps/compare/metrics_decl.h"

namespace shadowlab::compare {

const Json* findAt(const Json& j, std::initializer_list<std::string_view> path) {
    const Json* node = &j;
    for (std::string_view key : path) {
        if (!node->is_object()) return nullptr;
        auto it = node->find(key);
        if (it == node->end()) return nullptr;
        node = &*it;
    }
    return node;
}

std::optional<double> numberAt(const Json& j, std::initializer_list<std::string_view> path) {
    const Json* node = findAt(j, path);
    if (!node || !node->is_number()) return std::nullopt;
    const double value = node->get<double>();
    if (!std::isfinite(value)) return std::nullopt;
    return value;
}

std::string jsonText(const Json& value) {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_number() || value.is_boolean()) return value.dump();
    return "";
}

std::string textAt(const Json& j, std::initializer_list<std::string_view> path) {
    const Json* node = findAt(j, path);
    return node ? jsonText(*node) : std::string();
}

std::string formatNumber(double value, int significantDigits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", significantDigits, value);
    return buffer;
}

std::string formatFixed(double value, int decimals) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

bool runFailed(const Json& run) {
    const Json* failed = findAt(run, {"failed"});
    return failed && failed->is_boolean() && failed->get<bool>();
}

std::vector<std::pair<std::string, double>> overflowCounters(const Json& run) {
    std::vector<std::pair<std::string, double>> found;
    const Json* counters = findAt(run, {"counters"});
    if (!counters || !counters->is_object()) return found;
    constexpr std::string_view kSuffix = "_overflows";
    for (const auto& [name, value] : counters->items()) {
        if (name.size() >= kSuffix.size() && name.ends_with(kSuffix) && value.is_number() &&
            value.get<double>() > 0.0)
            found.emplace_back(name, value.get<double>());
    }
    return found;
}

std::vector<std::pair<std::string, std::string>> stringPairs(const Json& run,
                                                             std::string_view key) {
    std::vector<std::pair<std::string, std::string>> pairs;
    const Json* object = findAt(run, {key});
    if (!object || !object->is_object()) return pairs;
    for (const auto& [name, value] : object->items()) pairs.emplace_back(name, jsonText(value));
    return pairs;
}

std::optional<double> parseNumber(std::string_view text) {
    if (text.empty()) return std::nullopt;
    if (text.front() == '+') text.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

const Json* ReportIndex::view(const std::string& id) const {
    auto it = viewById.find(id);
    return it == viewById.end() ? nullptr : it->second;
}

const Json* ReportIndex::run(const std::string& id) const {
    auto it = runById.find(id);
    return it == runById.end() ? nullptr : it->second;
}

const std::vector<const Json*>& ReportIndex::runsOf(const std::string& viewId) const {
    static const std::vector<const Json*> kNone;
    auto it = runsByView.find(viewId);
    return it == runsByView.end() ? kNone : it->second;
}

ReportIndex indexResults(const Json& results) {
    ReportIndex index;
    index.results = &results;
    if (const Json* views = findAt(results, {"views"}); views && views->is_array()) {
        for (const Json& view : *views) {
            if (!view.is_object()) continue;
            index.views.push_back(&view);
            index.viewById.emplace(textAt(view, {"id"}), &view);
        }
    }
    if (const Json* runs = findAt(results, {"runs"}); runs && runs->is_array()) {
        for (const Json& run : *runs) {
            if (!run.is_object()) continue;
            index.runs.push_back(&run);
            index.runById.emplace(textAt(run, {"id"}), &run);
            index.runsByView[textAt(run, {"view"})].push_back(&run);
            for (const auto& [name, value] : stringPairs(run, "swept")) {
                if (std::find(index.sweptNames.begin(), index.sweptNames.end(), name) ==
                    index.sweptNames.end()) {
                    index.sweptNames.push_back(name);
                }
            }
        }
    }
    return index;
}

bool isDebugRun(const Json& run) {
    const Json* debug = findAt(run, {"debug"});
    return debug && debug->is_boolean() && debug->get<bool>();
}

std::vector<CostRun> costRuns(const std::vector<const Json*>& runs, const MetricColumn* metric) {
    std::vector<CostRun> out;
    const MetricColumn& column = metric ? *metric : errorTimeMetric();
    for (const Json* run : runs) {
        if (runFailed(*run)) continue;
        const auto time = numberAt(*run, {"timing", "technique_ms"});
        const auto error = metricNumber(*run, column);
        if (!time || !error || *time <= 0.0) continue;
        out.push_back({run, {*time, *error}, isDebugRun(*run)});
    }
    return out;
}

std::vector<size_t> costFront(const std::vector<CostRun>& runs) {
    std::vector<CostPoint> points;
    std::vector<size_t> index;  // into runs, of each point
    for (size_t i = 0; i < runs.size(); ++i) {
        if (runs[i].debug) continue;
        points.push_back(runs[i].cost);
        index.push_back(i);
    }
    std::vector<size_t> front = paretoFront(points);
    for (size_t& i : front) i = index[i];
    return front;
}

}  // namespace shadowlab::compare
