#pragma once
// Read access to a results.json document (results.h) for the report writer. The document may
// be partial or hand-edited, so every accessor tolerates missing keys and wrong types: a number
// that is absent, not a number or not finite reads as "no value", never as 0.

#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/compare/pareto.h"

namespace shadowlab::compare {

using Json = nlohmann::json;

// The value at `path` below `j` (object keys), or null when any step is missing.
const Json* findAt(const Json& j, std::initializer_list<std::string_view> path);
// A finite number at `path`, else nothing.
std::optional<double> numberAt(const Json& j, std::initializer_list<std::string_view> path);
// A string as it is, a number or bool as JSON writes it, anything else as "".
std::string textAt(const Json& j, std::initializer_list<std::string_view> path);
std::string jsonText(const Json& value);

// printf's %.*g: compact numbers for tables and gnuplot data.
std::string formatNumber(double value, int significantDigits = 6);
// Fixed decimals ("12.35").
std::string formatFixed(double value, int decimals);

bool runFailed(const Json& run);

// The run's counters named `*_overflows` that are non-zero: by convention a technique counts
// there the work it had to leave out of the measured frame (a full buffer), so its shadows are
// incomplete. Name and value, in the counters' order.
std::vector<std::pair<std::string, double>> overflowCounters(const Json& run);

// {name: value} objects (params, swept) as ordered pairs of strings.
std::vector<std::pair<std::string, std::string>> stringPairs(const Json& run, std::string_view key);

// The whole value parses as a finite number ("1024", "0.5", "1e-3"; not "1024px", not "").
std::optional<double> parseNumber(std::string_view text);

struct ReportIndex {
    const Json* results = nullptr;
    std::vector<const Json*> views;  // in document order
    std::vector<const Json*> runs;   // in document order, failed ones included
    std::map<std::string, const Json*> viewById;
    std::map<std::string, const Json*> runById;
    std::map<std::string, std::vector<const Json*>> runsByView;
    std::vector<std::string> sweptNames;  // every swept parameter name, first-seen order

    const Json* view(const std::string& id) const;
    const Json* run(const std::string& id) const;
    const std::vector<const Json*>& runsOf(const std::string& viewId) const;
};

// Indexes the document; `results` must outlive the index.
ReportIndex indexResults(const Json& results);

// One measured run of a view placed on the error-against-time plane: technique_ms (> 0, the
// plot's x axis is logarithmic) and one error-time metric (metrics_decl.h: errorTimeMetrics()).
struct CostRun {
    const Json* run = nullptr;
    CostPoint cost;
    bool debug = false;  // isDebugRun: drawn apart, never on the Pareto front
};

// An instrumentation run (results.h "debug": true, from the sweep's SweepEntry::debug): its
// time includes the debug output it measures.
bool isDebugRun(const Json& run);

// The view's successful runs that have both numbers, in document order; the metric is
// errorTimeMetric() unless `metric` names another column (metrics_decl.h's MetricColumn).
struct MetricColumn;
std::vector<CostRun> costRuns(const std::vector<const Json*>& runs,
                              const MetricColumn* metric = nullptr);

// Indices into `runs` of the Pareto front of the runs that are not debug runs, sorted by time.
std::vector<size_t> costFront(const std::vector<CostRun>& runs);

}  // namespace shadowlab::compare
