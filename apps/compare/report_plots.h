#pragma once
// The report's plots, as gnuplot scripts and data (gnuplot.h draws them): per view the error
// against time with its Pareto front and the per-pass GPU times; across views and sweeps the
// scaling of technique time; per IZB duality entry the list length against texel density; per
// view with IZB work counters the warp-model work beside the time (the cost duality); per view
// in motion the time and error of every frame and the temporal Pareto plot (report_motion.h).

#include <string>
#include <utility>
#include <vector>

#include "apps/compare/gnuplot.h"
#include "apps/compare/report_data.h"

namespace shadowlab::compare {

enum class PlotKind {
    ErrorTime,
    Passes,
    Scaling,
    Duality,
    CostDuality,
    FrameTime,       // per frame of a sequence (report_motion.h)
    FrameError,      // per frame of a sequence
    TemporalPareto,  // excess flicker against p95 frame time
};

struct ReportPlot {
    PlotScript script;
    PlotKind kind = PlotKind::ErrorTime;
    std::string viewId;   // the view it belongs to (all but scaling), else empty
    std::string metric;   // ErrorTime: the metric column on its y axis (metrics_decl.h)
    std::string caption;  // one line for the page (also the image's alt text)
};

// Every plot the document supports, views in document order, then scaling, then duality, then
// cost duality, then the sequences' plots.
// A plot without data (a view without successful runs, a sweep of one value) is left out.
std::vector<ReportPlot> reportPlots(const ReportIndex& index);

// The plot of `kind` for view `viewId` (the first, for the error-time plots), or null when it
// was left out.
const ReportPlot* findPlot(const std::vector<ReportPlot>& plots, PlotKind kind,
                           const std::string& viewId);

// Per view, one error-against-time plot per error-time metric with values
// (error_time_<view>_<metric>, report_error_time.cpp), in errorTimeMetrics() order.
struct MetricColumn;
std::vector<ReportPlot> errorTimePlots(const Json& view, const std::string& viewTitle,
                                       const std::vector<const Json*>& runs, PlotNames& names);
// A cost plot (report_error_time.cpp): runs as numbered points (family colours, a marker per
// configuration, debug runs grey), the Pareto front of the others, a numbered key; x is
// logarithmic, y fitted (errorAxis). out.name must be set.
struct CostAxes {
    std::string title, xLabel, yLabel;
    std::string xColumn, yColumn;  // the data file's names for x and y
};
void costPlot(const std::vector<CostRun>& points, const CostAxes& axes, PlotScript& out);
bool errorTimePlot(const Json& view, const std::string& title, const std::vector<const Json*>& runs,
                   const MetricColumn& metric, PlotNames& names, ReportPlot& out);

// -- shared by the plot builders --

// One line of a line plot.
struct PlotSeries {
    std::string title;
    std::vector<std::pair<double, double>> points;  // drawn in this order
    // "#rrggbb" (a technique family's), used when the plot's lines do not all share it;
    // otherwise, or empty, the report's cycle.
    std::string colour;
};

// A line plot of `series` (one data block each, in order), axes logarithmic when their values
// are all positive and span a factor of 10 (x: 4) or more. With `categories`, x is the index of
// a category (a non-numeric parameter's values, such as izb.fit), labelled with its name.
PlotScript linePlot(const std::string& name, const std::string& title, const std::string& xLabel,
                    const std::string& yLabel, const std::vector<PlotSeries>& series,
                    const std::vector<std::string>& categories = {});

// Text for a data-file comment: line breaks (which would end the comment and corrupt the data)
// become spaces.
std::string dataComment(std::string text);

// The i-th style of the report's cycle: colour as a gnuplot "rgb '#rrggbb'" spec and a point
// type, so the same configuration looks the same in every plot of a view.
std::string plotColour(size_t i);
int plotPointType(size_t i);

// The scaling plots: scale_triangles, scale_pixels and scale_<param> (report_scaling.cpp).
std::vector<ReportPlot> scalingPlots(const ReportIndex& index, PlotNames& names);

// The cost-duality plots: cost_duality_<view> (report_cost_plots.cpp). Per view with at least
// two successful IZB runs that have the counter simt_steps_w32, their simt_steps_w32 and
// technique_ms side by side as bars, each relative to the first run with work.
std::vector<ReportPlot> costDualityPlots(const ReportIndex& index, PlotNames& names);

}  // namespace shadowlab::compare
