#pragma once
// index.html: the report page. Self-contained (inline style and script, no URL outside the
// report directory), every text escaped, images and plots by relative path. An inline script
// records on <body> how many images the browser loaded (data-images-total,
// data-images-loaded) and how many videos have a frame and play (data-videos-total,
// data-videos-loaded, data-videos-played), which the browser tests check.

#include <filesystem>
#include <string>
#include <vector>

#include "apps/compare/metrics_decl.h"
#include "apps/compare/report_data.h"
#include "apps/compare/report_plots.h"

namespace shadowlab::compare {

// The page for `index` whose plots (already drawn into plots/) are `plots`; `directory` is the
// report directory, used to leave out images that are not there.
std::string reportHtml(const ReportIndex& index, const std::vector<ReportPlot>& plots,
                       const std::filesystem::path& directory);

// One view's section: facts, error-time plot, results table, per-pass plot, image grid
// (report_html_view.cpp).
std::string viewSectionHtml(const ReportIndex& index, const Json& view,
                            const std::vector<ReportPlot>& plots,
                            const std::filesystem::path& directory);

// One view's results table (report_html_view.cpp): a row per run of `runs` (the view's, in
// document order) with its label (marked when on the Pareto front of errorTimeMetric() against
// time, debug runs left out), samples per pixel, times, a column per metric column of `decls` that
// has a tableTitle and is present (presentColumns), memory and counters; a failed run's error spans
// every column after its label.
std::string resultsTableHtml(const std::vector<const Json*>& runs,
                             const std::vector<MetricDecl>& decls = metricDecls());

// The view's error-time plots (report_plots.h), the first shown, the others hidden, with a
// <select class="metric-select"> that the page's script uses to show one at a time.
std::string errorTimeFiguresHtml(const std::vector<ReportPlot>& plots, const std::string& viewId);

// The "Cost model" section (id "cost-model", report_html_cost.cpp): a table per technique of
// results.json's "cost_model", a table per group of layerReductions (layer_reduction.h) and the
// cost-duality plots; "" when there is none of them.
std::string costModelSectionHtml(const ReportIndex& index, const std::vector<ReportPlot>& plots);

// The section's anchor: "view-" + the view's id made safe for an id attribute.
std::string viewAnchor(const Json& view);

}  // namespace shadowlab::compare
