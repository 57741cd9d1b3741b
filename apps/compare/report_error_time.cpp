// The error-against-time plots: one per view and error-time metric (metrics_decl.h), each with
// its Pareto front over the runs that are not debug runs, numbered point labels placed apart
// (plot_style.h) and a numbered key beside the plot.
#include <algorithm>
#include <cmath>
#include <map>

#include "apps/compare/metrics_decl.h"
#include "apps/compare/plot_style.h"
#include "apps/compare/report_plots.h"

namespace shadowlab::compare {

namespace {

std::string num(double v) {
    return formatNumber(v, 10);
}

// The figure's fixed layout, in pixels: the plot area's margins (gnuplot's at-screen margins,
// so a data point's pixel position is known and labels can be placed), the key column and the
// line height of the key (8 pt text).
constexpr int kWidth = 860;
constexpr int kLeftPx = 78, kRightPx = 300, kTopPx = 36, kBottomPx = 62;
constexpr int kKeyLinePx = 13;
constexpr double kLabelCharPx = 6.5, kLabelHeightPx = 13.0, kMarkerPx = 10.0;

// An axis of the plot: log or linear over [lo, hi], with zeros drawn at `zeroAt` on a log axis.
struct Axis {
    bool log = false;
    double lo = 0.0, hi = 1.0, zeroAt = 0.0;
    double place(double v) const { return log && v <= 0.0 ? zeroAt : v; }
    double fraction(double v) const {
        v = place(v);
        return log ? (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo))
                   : (v - lo) / (hi - lo);
    }
};

Axis timeAxis(const std::vector<double>& xs) {
    const auto [lo, hi] = std::minmax_element(xs.begin(), xs.end());
    const double pad = *hi > *lo ? 1.25 : 2.0;
    return {true, *lo / pad, *hi * pad, 0.0};
}

// Log when the positive errors span a factor of 10 or more (zeros then sit at a floor below
// them, ticked "0"); else linear, fitted to the data with 8 % either side.
Axis errorAxis(const std::vector<double>& ys) {
    double minPositive = 0.0, hi = 0.0, lo = ys.front();
    bool zeros = false;
    for (double y : ys) {
        if (y > 0.0 && (minPositive == 0.0 || y < minPositive)) minPositive = y;
        if (y <= 0.0) zeros = true;
        hi = std::max(hi, y);
        lo = std::min(lo, y);
    }
    if (minPositive > 0.0 && hi / minPositive >= 10.0) {
        const double floor = zeros ? minPositive / 4.0 : minPositive / 1.3;
        return {true, floor / (zeros ? 1.5 : 1.0), hi * 1.3, zeros ? floor : 0.0};
    }
    double span = hi - lo;
    if (span <= 0.0) span = std::abs(hi) > 0.0 ? std::abs(hi) : 1.0;
    return {false, lo - 0.08 * span, hi + 0.08 * span, 0.0};
}

std::string axisText(char a, const Axis& axis) {
    const std::string name(1, a);
    std::string s = (axis.log ? "set logscale " + name + " 10\n" : "unset logscale " + name + "\n");
    s += "set " + name + "range [" + num(axis.lo) + ":" + num(axis.hi) + "]\n";
    if (axis.log) {
        const double from = axis.zeroAt > 0.0 ? axis.zeroAt * 2.0 : axis.lo;
        s += logTics(a, from, axis.hi, axis.zeroAt);
    }
    return s;
}

struct Series {
    std::string configuration, technique;
    bool debug = false;
    std::vector<size_t> points;  // into the cost runs
};

std::vector<Series> seriesOf(const std::vector<CostRun>& points) {
    std::vector<Series> series;
    for (size_t i = 0; i < points.size(); ++i) {
        const std::string c = textAt(*points[i].run, {"configuration"});
        auto it = std::find_if(series.begin(), series.end(),
                               [&](const Series& s) { return s.configuration == c; });
        if (it == series.end()) {
            series.push_back({c, textAt(*points[i].run, {"technique"}), points[i].debug, {}});
            it = series.end() - 1;
        }
        it->points.push_back(i);
    }
    return series;
}

// The point type of a configuration: filled shapes per family in order, open ones for debug.
int pointTypeOf(const std::vector<Series>& series, size_t s) {
    size_t k = 0;
    for (size_t i = 0; i < s; ++i) k += series[i].technique == series[s].technique ? 1 : 0;
    if (series[s].debug) return 6 + 2 * int(k % 3);  // open circle, square, triangle
    return plotPointType(k);
}

// The points' numbers, placed apart (leader lines to the far ones), and the numbered key: one
// line per point from (keyX, keyTop) down, in screen fractions, in the family's colour.
std::string labelSettings(const std::vector<CostRun>& points, const Axis& x, const Axis& y,
                          double areaW, double areaH, double keyX, double keyTop, int height) {
    std::string settings;
    std::vector<LabelRequest> requests;
    for (size_t i = 0; i < points.size(); ++i) {
        const double chars = double(std::to_string(i + 1).size());
        requests.push_back({x.fraction(points[i].cost.time) * areaW,
                            y.fraction(points[i].cost.error) * areaH, chars * kLabelCharPx + 2.0,
                            kLabelHeightPx});
    }
    const std::vector<LabelPlacement> placed = placeLabels(requests, areaW, areaH, kMarkerPx);
    int tag = 1;
    for (size_t i = 0; i < points.size(); ++i, ++tag) {
        const double gx = placed[i].x / areaW, gy = placed[i].y / areaH;
        settings += "set label " + std::to_string(tag) + " " +
                    gnuplotString(std::to_string(i + 1)) + " at graph " + num(gx) + ", graph " +
                    num(gy) + " center front font ',8'\n";
        if (placed[i].leader) {
            settings += "set arrow from first " + num(points[i].cost.time) + ", first " +
                        num(y.place(points[i].cost.error)) + " to graph " + num(gx) + ", graph " +
                        num(gy) + " nohead lw 0.6 lc rgb '#a0a0a0' back\n";
        }
    }
    // The numbered key: one line per point, in the family's colour.
    for (size_t i = 0; i < points.size(); ++i, ++tag) {
        const std::string colour =
            points[i].debug ? kDebugColour : familyColour(textAt(*points[i].run, {"technique"}));
        settings +=
            "set label " + std::to_string(tag) + " " +
            gnuplotString(std::to_string(i + 1) + "  " + textAt(*points[i].run, {"label"})) +
            " at screen " + num(keyX) + ", screen " +
            num(keyTop - double(kKeyLinePx) * double(i) / height) +
            " left front font ',8' textcolor rgb '" + colour + "'\n";
    }
    return settings;
}

}  // namespace

void costPlot(const std::vector<CostRun>& points, const CostAxes& axes, PlotScript& s) {
    const std::vector<size_t> front = costFront(points);
    const std::vector<Series> series = seriesOf(points);
    s.width = kWidth;
    const int keyLines = int(points.size() + series.size()) + 3;
    s.height = std::max(500, kTopPx + 24 + kKeyLinePx * keyLines);
    const double areaW = kWidth - kLeftPx - kRightPx, areaH = s.height - kTopPx - kBottomPx;

    std::vector<double> xs, ys;
    for (const CostRun& p : points) {
        xs.push_back(p.cost.time);
        ys.push_back(p.cost.error);
    }
    const Axis x = timeAxis(xs), y = errorAxis(ys);

    s.data = "# " + s.name + ": " + axes.xColumn + " " + axes.yColumn +
             " plotted_y point_number; one block per configuration (" +
             std::to_string(series.size()) + "), then the Pareto front (debug runs left out)\n";
    std::vector<std::string> plots;
    for (size_t b = 0; b < series.size(); ++b) {
        s.data += "# block " + std::to_string(b) + ": " + dataComment(series[b].configuration) +
                  (series[b].debug ? " (debug)" : "") + "\n";
        for (size_t i : series[b].points) {
            s.data += num(points[i].cost.time) + " " + num(points[i].cost.error) + " " +
                      num(y.place(points[i].cost.error)) + " " + std::to_string(i + 1) + "\n";
        }
        s.data += "\n\n";
        const std::string colour =
            series[b].debug ? kDebugColour : familyColour(series[b].technique);
        plots.push_back(gnuplotString(s.name + ".dat") + " index " + std::to_string(b) +
                        " using 1:3 with points pt " + std::to_string(pointTypeOf(series, b)) +
                        " ps 1.1 lc rgb '" + colour + "' title " +
                        gnuplotString(series[b].configuration +
                                      (series[b].debug ? " (debug, off the front)" : "")));
    }
    s.data += "# block " + std::to_string(series.size()) + ": Pareto front, by time\n";
    for (size_t i : front)
        s.data += num(points[i].cost.time) + " " + num(points[i].cost.error) + " " +
                  num(y.place(points[i].cost.error)) + " " + std::to_string(i + 1) + "\n";
    const std::string frontData =
        gnuplotString(s.name + ".dat") + " index " + std::to_string(series.size()) + " using 1:3";
    plots.insert(plots.begin(), frontData +
                                    " with steps dt 2 lw 1.2 lc rgb '#505050' title "
                                    "'Pareto front'");
    plots.push_back(frontData + " with points pt 6 ps 2.0 lw 1 lc rgb '#505050' notitle");

    const double top = 1.0 - double(kTopPx) / s.height;
    // The title as a label from the left edge: centred over the plot area it would be cut off
    // at the canvas's left for a long view name.
    s.settings = "set label 9999 " + gnuplotString(axes.title) + " at screen 0.01, screen " +
                 num(1.0 - 16.0 / s.height) + " left font ',10'\n";
    s.settings += "set lmargin at screen " + num(double(kLeftPx) / kWidth) +
                  "\nset rmargin at screen " + num(1.0 - double(kRightPx) / kWidth) +
                  "\nset tmargin at screen " + num(top) + "\nset bmargin at screen " +
                  num(double(kBottomPx) / s.height) + "\n";
    s.settings += "set xlabel " + gnuplotString(axes.xLabel) + "\n";
    s.settings += "set ylabel " + gnuplotString(axes.yLabel) + " font ',9'\n";
    s.settings += "set grid\n" + axisText('x', x) + axisText('y', y);
    const double keyX = 1.0 - double(kRightPx - 14) / kWidth;
    const double keyTop = top;
    s.settings += "set key at screen " + num(keyX) + ", screen " +
                  num(keyTop - double(kKeyLinePx) * double(points.size() + 1) / s.height) +
                  " left top Left reverse samplen 1 spacing 0.95 font ',8' box lc rgb '#d0d0d0'\n";

    s.settings += labelSettings(points, x, y, areaW, areaH, keyX, keyTop, s.height);
    s.plot = "plot ";
    for (size_t i = 0; i < plots.size(); ++i) s.plot += (i ? ", \\\n     " : "") + plots[i];
}

bool errorTimePlot(const Json& view, const std::string& title, const std::vector<const Json*>& runs,
                   const MetricColumn& metric, PlotNames& names, ReportPlot& out) {
    const std::vector<CostRun> points = costRuns(runs, &metric);
    if (points.empty()) return false;
    const std::string id = textAt(view, {"id"});
    out.script.name = names.unique("error_time_" + id + "_" + metric.name);
    const std::string pixels = metric.split.empty() ? "" : " (" + metric.split + " pixels)";
    costPlot(points,
             {title, "technique GPU time, median (ms)", metric.decl->help + pixels, "technique_ms",
              metric.name},
             out.script);
    out.kind = PlotKind::ErrorTime;
    out.viewId = id;
    out.metric = metric.name;
    out.caption = title + ": " + metric.decl->help + pixels +
                  " over technique time; the dashed staircase is the Pareto front of the runs "
                  "that are not debug runs (grey, open markers).";
    return true;
}

std::vector<ReportPlot> errorTimePlots(const Json& view, const std::string& viewTitle,
                                       const std::vector<const Json*>& runs, PlotNames& names) {
    std::vector<ReportPlot> plots;
    for (const MetricColumn& metric : errorTimeMetrics()) {
        ReportPlot plot;
        if (errorTimePlot(view, viewTitle + ": " + metricShortTitle(metric) + " against time", runs,
                          metric, names, plot))
            plots.push_back(std::move(plot));
    }
    return plots;
}

}  // namespace shadowlab::compare
