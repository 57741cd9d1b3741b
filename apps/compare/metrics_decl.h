#pragma once
// The report's metrics, each declared once (metricDecls()). results.csv's metric columns, the
// results table of every view in index.html, the metrics of the error-against-time plots and
// their Pareto fronts (kErrorTimeMetrics), and metrics.json (what each column means) are all made from these
// declarations, so a metric is added by appending one declaration (and writing its value into
// the run record: compare_runner.cpp's measureRun). docs/ARCHITECTURE.md walks through it.
//
// A declaration names a number of a run record (results.h) and the splits it has. Each split
// is one column: truth_mae with splits {all, edge, interior} gives truth_all_mae,
// truth_edge_mae and truth_interior_mae, read from run.error_truth.{all,edge,interior}.mae.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/compare/report_data.h"

namespace shadowlab::compare {

enum class MetricScope {
    // One frame (the last timed one) against a reference, split by pixel kind (edge / interior,
    // metrics::edgeMask): the value is run[source][split][field].
    PerFrame,
    // A whole camera path (metrics/temporal.h), over every valid pixel of every frame and not
    // split: the value is run[source][field], one column named after the metric.
    PerSequence,
};

// How the results table of index.html writes a value.
enum class MetricFormat {
    Number,   // `digits` significant digits
    Percent,  // a fraction times 100, `digits` significant digits, then "&nbsp;%"
};

struct MetricDecl {
    // "<reference>_<quantity>": "truth_mae", "same_wrong_fraction". A PerFrame column inserts
    // its split after the first word (truth_edge_mae); a PerSequence column is the name itself.
    std::string name;
    std::string unit;  // "visibility", "fraction of pixels"; "" for a pure number
    bool lowerIsBetter = true;
    std::string help;    // one line, a noun phrase: also the error-time plot's axis label
    std::string source;  // the run's key: "error_same" | "error_truth" | "error_sequence"
    // The key below the split (PerFrame) or below `source` (PerSequence), as in
    // metrics::toJson(VisibilityError): "mae", "wrong_fraction"; '.' joins nested keys
    // ("flicker.excess"; no key of results.h has a dot).
    std::string field;
    // PerFrame: which of "all", "edge", "interior" are columns, in column order. PerSequence:
    // empty.
    std::vector<std::string> splits;
    MetricScope scope = MetricScope::PerFrame;

    // The results table's header before the split ("truth MAE" -> "truth MAE<br>edge"), plain
    // text; "" keeps the metric out of the table (results.csv and metrics.json only).
    std::string tableTitle;
    MetricFormat format = MetricFormat::Number;
    int digits = 3;
    // Columns only when some run has a value: a metric that older documents, or some runners,
    // do not write. The report then shows nothing of it at all. Otherwise the columns are
    // always there, empty ("&ndash;" in the table) where a run lacks the value.
    bool onlyWhenPresent = false;
};

// One column of a declaration: one split of it.
struct MetricColumn {
    const MetricDecl* decl = nullptr;  // points into the declaration list, which outlives it
    std::string split;                 // "all" | "edge" | "interior"; "" for PerSequence
    std::string name;                  // results.csv's header: "truth_edge_mae"
    std::vector<std::string> path;     // keys below the run: {"error_truth", "edge", "mae"}
};

// Every metric the report shows, in the order of the results table (the CSV keeps its own
// historic order for the columns it had before, report_csv.cpp).
const std::vector<MetricDecl>& metricDecls();

// The columns that get an error-against-time plot and a Pareto front, in the order of the
// page's metric selector: the first is the one shown first and the one the results table marks
// the front of. Shadow-only first: it measures what shadow techniques differ in, apart from the
// geometric aliasing the antialiased truth adds to every 1 spp technique alike.
inline constexpr std::array<std::string_view, 5> kErrorTimeMetrics = {
    "shadow_all_mae", "same_interior_wrong_fraction", "same_edge_wrong_fraction", "flip_all_mean",
    "truth_all_mae"};
const std::vector<MetricColumn>& errorTimeMetrics();
const MetricColumn& errorTimeMetric();  // errorTimeMetrics().front()
// The error-time column named `name`; std::invalid_argument with one sentence listing the known
// names otherwise.
const MetricColumn& errorTimeMetricNamed(std::string_view name);
// "shadow-only MAE", "same-samples wrong, interior": the selector's and the key's text.
std::string metricShortTitle(const MetricColumn& column);

// Every column of `decls`: declarations in order, each one's splits in order.
std::vector<MetricColumn> metricColumns(const std::vector<MetricDecl>& decls);

// The columns a report of `runs` has: every column, except those of an onlyWhenPresent
// declaration that no run has a value for.
std::vector<MetricColumn> presentColumns(const std::vector<MetricDecl>& decls,
                                         const std::vector<const Json*>& runs);

// The column named `name` in `columns`, or null.
const MetricColumn* findColumn(const std::vector<MetricColumn>& columns, std::string_view name);

// The run's value of a column: the JSON node (null when absent or JSON null), and as a finite
// number (nothing when absent, not a number or not finite, like numberAt).
const Json* metricValue(const Json& run, const MetricColumn& column);
std::optional<double> metricNumber(const Json& run, const MetricColumn& column);

// std::logic_error with one sentence naming the declaration when the list breaks a rule above:
// a name, source and field; PerFrame with known, distinct splits and a name of two words or
// more; PerSequence without splits; digits in 1..17; no two columns of one name.
void checkMetricDecls(const std::vector<MetricDecl>& decls);

// metrics.json: {"format": "shadowlab-metrics-1", "metrics": [{"name", "unit",
// "lower_is_better", "help", "source", "field", "splits", "scope" ("per_frame" |
// "per_sequence"), "columns": [results.csv headers]}]}, in declaration order, for the
// declarations with a column in presentColumns(decls, runs).
nlohmann::json metricsJson(const std::vector<MetricDecl>& decls,
                           const std::vector<const Json*>& runs);

}  // namespace shadowlab::compare
