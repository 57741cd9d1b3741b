#include "apps/compare/report_plots.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "apps/compare/metrics_decl.h"
#include "apps/compare/plot_style.h"
#include "apps/compare/report_motion.h"

namespace shadowlab::compare {

namespace {

// Distinct on white and for the common colour-vision deficiencies as far as 10 colours can be.
constexpr std::array<const char*, 10> kColours = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                  "#9467bd", "#8c564b", "#e377c2", "#17becf",
                                                  "#7f7f7f", "#bcbd22"};
// Filled shapes first (they read best at small sizes), then open ones.
constexpr std::array<int, 12> kPointTypes = {7, 5, 9, 11, 13, 15, 1, 2, 3, 4, 6, 8};
constexpr double kBarHalfHeight = 0.38;

std::string num(double v) {
    return formatNumber(v, 10);
}

std::string quotedData(const std::string& name) {
    return gnuplotString(name + ".dat");
}

// Axis settings fitted to `values`: a padded range (gnuplot's own autoscale sticks points to the
// border and warns on a single value), logarithmic when allowed and the values span a factor of
// `logSpan` or more, else linear from zero when `fromZero`.
std::string axisSettings(char axis, const std::vector<double>& values, bool allowLog, bool fromZero,
                         double logSpan = 10.0, int logBase = 10) {
    const std::string a(1, axis);
    if (values.empty()) return "";
    const auto [minIt, maxIt] = std::minmax_element(values.begin(), values.end());
    const double lo = *minIt;
    const double hi = *maxIt;
    if (allowLog && lo > 0.0 && (hi / lo >= logSpan || !fromZero)) {
        const double pad = hi > lo ? 1.3 : 2.0;
        // Labelled ticks at 1, 2, 5 per decade (plot_style.h): gnuplot's own give one label on
        // an axis that spans less than two decades.
        return "set logscale " + a + " " + std::to_string(logBase) + "\nset " + a + "range [" +
               num(lo / pad) + ":" + num(hi * pad) + "]\n" +
               logTics(axis, lo / pad, hi * pad, 0.0, logBase);
    }
    double low = fromZero ? std::min(lo, 0.0) : lo;
    double span = hi - low;
    if (span <= 0.0) span = std::abs(hi) > 0.0 ? std::abs(hi) : 1.0;
    double high = hi + 0.08 * span;
    if (!fromZero) low -= 0.08 * span;
    return "unset logscale " + a + "\nset " + a + "range [" + num(low) + ":" + num(high) + "]\n";
}

std::string viewTitle(const Json& view) {
    std::string title = textAt(view, {"id"}) + ": " + textAt(view, {"scene"});
    const std::string stem = textAt(view, {"view"});
    if (!stem.empty() && stem != textAt(view, {"scene"})) title += " / " + stem;
    return title + " " + textAt(view, {"width"}) + "x" + textAt(view, {"height"});
}

std::string styleSpec(size_t i, double pointSize) {
    return "pt " + std::to_string(plotPointType(i)) + " ps " + formatNumber(pointSize, 3) + " lc " +
           plotColour(i);
}

bool passesPlot(const Json& view, const std::vector<const Json*>& runs, PlotNames& names,
                ReportPlot& out) {
    std::vector<const Json*> rows;
    std::vector<std::string> passNames;  // union, in the order the runs execute them
    for (const Json* run : runs) {
        const Json* passes = findAt(*run, {"timing", "passes"});
        if (runFailed(*run) || !passes || !passes->is_array()) continue;
        rows.push_back(run);
        for (const Json& pass : *passes) {
            const std::string name = textAt(pass, {"name"});
            if (std::find(passNames.begin(), passNames.end(), name) == passNames.end()) {
                passNames.push_back(name);
            }
        }
    }
    if (rows.empty() || passNames.empty()) return false;
    // medians[row][pass], 0 where the run has no such pass (or no usable time for it).
    std::vector<std::vector<double>> medians(rows.size(), std::vector<double>(passNames.size()));
    for (size_t r = 0; r < rows.size(); ++r) {
        for (const Json& pass : *findAt(*rows[r], {"timing", "passes"})) {
            const auto at = std::find(passNames.begin(), passNames.end(), textAt(pass, {"name"}));
            const double ms = numberAt(pass, {"median_ms"}).value_or(0.0);
            medians[r][size_t(at - passNames.begin())] += std::max(ms, 0.0);
        }
    }

    const std::string id = textAt(view, {"id"});
    PlotScript& s = out.script;
    s.name = names.unique("passes_" + id);
    // Room for a bar per run and for the key below, which gnuplot lays out three to a row.
    const int keyRows = int(passNames.size() + 2) / 3;
    s.height = std::max(320, 150 + 24 * int(rows.size()) + 18 * keyRows);
    s.data = "# " + s.name + ": x_mid row x_low x_high median_ms; one block per pass (" +
             std::to_string(passNames.size()) + "), rows are runs in the view's order\n";
    std::vector<double> start(rows.size(), 0.0);
    double widest = 0.0;
    // A colour per stage (plot_style.h), a shade of it per pass of that stage.
    std::map<PassStage, size_t> perStage, seenOfStage;
    for (const std::string& name : passNames) ++perStage[passStage(name)];
    s.plot = "plot ";
    for (size_t p = 0; p < passNames.size(); ++p) {
        s.data += "# block " + std::to_string(p) + ": " + dataComment(passNames[p]) + "\n";
        for (size_t r = 0; r < rows.size(); ++r) {
            const double lo = start[r];
            const double hi = lo + medians[r][p];
            s.data += num((lo + hi) / 2) + " " + std::to_string(r) + " " + num(lo) + " " + num(hi) +
                      " " + num(medians[r][p]) + "\n";
            start[r] = hi;
            widest = std::max(widest, hi);
        }
        s.data += "\n\n";
        s.plot +=
            std::string(p ? ", \\\n     " : "") + quotedData(s.name) + " index " +
            std::to_string(p) + " using 1:2:3:4:($2-" + num(kBarHalfHeight) + "):($2+" +
            num(kBarHalfHeight) + ") with boxxyerror fc rgb '" +
            stageColour(passStage(passNames[p]), seenOfStage[passStage(passNames[p])]++,
                        perStage[passStage(passNames[p])]) +
            "' title " +
            gnuplotString(std::string(stageName(passStage(passNames[p]))) + ": " + passNames[p]);
    }
    s.settings = "set title " + gnuplotString(viewTitle(view) + ": GPU time per pass") + "\n";
    s.settings += "set xlabel 'GPU time, median per pass (ms)'\n";
    s.settings += "set style fill solid 0.85 noborder\nset grid xtics\nset key below\n";
    s.settings += "set xrange [0:" + num(widest > 0.0 ? widest * 1.05 : 1.0) + "]\n";
    s.settings += "set yrange [" + num(double(rows.size()) - 0.5) + ":-0.5]\n";
    s.settings += "set ytics font ',8' (";
    for (size_t r = 0; r < rows.size(); ++r) {
        s.settings += std::string(r ? ", " : "") + gnuplotString(textAt(*rows[r], {"label"})) +
                      " " + std::to_string(r);
    }
    s.settings += ")\n";

    out.kind = PlotKind::Passes;
    out.viewId = id;
    out.caption = viewTitle(view) + ": median GPU time of each of the technique's passes.";
    return true;
}

// The two distributions of one duality entry: the fraction of pixels per power-of-two bin of
// the IZB list length and of the texel density (the same pixels for both).
void distributionPlot(const Json& entry, const std::string& viewId, size_t k,
                      const std::string& listLabel, const std::string& densityLabel,
                      PlotNames& names, std::vector<ReportPlot>& plots) {
    const double pixels = numberAt(entry, {"pixels"}).value_or(0.0);
    if (!(pixels > 0.0)) return;
    std::vector<PlotSeries> series;
    for (auto [key, label] : {std::pair{"list_histogram", "list length, " + listLabel},
                              std::pair{"density_histogram", "texel density, " + densityLabel}}) {
        const Json* bins = findAt(entry, {key});
        if (!bins || !bins->is_array()) continue;
        PlotSeries line{label, {}};
        for (const Json& bin : *bins) {
            const auto from = numberAt(bin, {"from"});
            const auto n = numberAt(bin, {"pixels"});
            if (from && n) line.points.emplace_back(*from, *n / pixels);
        }
        if (!line.points.empty()) series.push_back(std::move(line));
    }
    if (series.size() != 2) return;
    ReportPlot out;
    out.script =
        linePlot(names.unique("duality_dist_" + viewId + "_" + std::to_string(k)),
                 viewId + ": distributions of list length and texel density",
                 "samples per texel (power-of-two bins, lower end)", "fraction of pixels", series);
    out.kind = PlotKind::Duality;
    out.viewId = viewId;
    out.caption = viewId +
                  ": the fraction of pixels per power-of-two bin of their IZB list "
                  "length and of their texel density.";
    plots.push_back(std::move(out));
}

void dualityPlots(const ReportIndex& index, const Json& view, PlotNames& names,
                  std::vector<ReportPlot>& plots) {
    const Json* entries = findAt(view, {"duality"});
    if (!entries || !entries->is_array()) return;
    const std::string id = textAt(view, {"id"});
    for (size_t k = 0; k < entries->size(); ++k) {
        const Json& entry = (*entries)[k];
        const Json* bins = findAt(entry, {"bins"});
        if (!bins || !bins->is_array()) continue;
        ReportPlot out;
        PlotScript& s = out.script;
        s.name = names.unique("duality_" + id + "_" + std::to_string(k));
        s.data = "# " + s.name + ": density mean_list_length pixels, one line per bin\n";
        std::vector<double> values;
        for (const Json& bin : *bins) {
            const auto density = numberAt(bin, {"density"});
            const auto mean = numberAt(bin, {"mean_list_length"});
            if (!density || !mean) continue;
            s.data += num(*density) + " " + num(*mean) + " " +
                      num(numberAt(bin, {"pixels"}).value_or(0.0)) + "\n";
            values.push_back(*density);
            values.push_back(*mean);
        }
        if (values.empty()) continue;

        const auto runLabel = [&](const char* key) {
            const Json* run = index.run(textAt(entry, {key}));
            return run ? textAt(*run, {"label"}) : textAt(entry, {key});
        };
        const auto r = numberAt(entry, {"correlation"});
        std::string title = viewTitle(view) + ": IZB list length against texel density, r = " +
                            (r ? formatFixed(*r, 3) : std::string("n/a"));
        if (const auto pixels = numberAt(entry, {"pixels"})) {
            title += " over " + formatNumber(*pixels, 10) + " pixels";
        }
        // Long (view, both runs, r, pixels): a label from the left edge instead of a centred
        // title, which the canvas would cut off.
        s.settings = "set tmargin 3\nset label 9999 " + gnuplotString(title) +
                     " at screen 0.01, screen 0.965 left font ',9'\n";
        s.settings +=
            "set xlabel " + gnuplotString("texel density (" + runLabel("density_run") + ")") + "\n";
        s.settings +=
            "set ylabel " + gnuplotString("mean list length (" + runLabel("list_run") + ")") + "\n";
        s.settings += "set grid\nset key top left\nset samples 200\n";
        s.settings += axisSettings('x', values, false, true);
        s.settings += axisSettings('y', values, false, true);
        s.plot = "plot " + quotedData(s.name) + " using 1:2 with linespoints " + styleSpec(0, 1.0) +
                 " title 'mean list length per density bin', \\\n     x with lines dt 2 lc rgb "
                 "'#404040' title 'y = x'";
        out.kind = PlotKind::Duality;
        out.viewId = id;
        out.caption = title + ".";
        plots.push_back(std::move(out));
        distributionPlot(entry, id, k, runLabel("list_run"), runLabel("density_run"), names, plots);
    }
}

}  // namespace

std::string dataComment(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), '\r', ' ');
    return text;
}

std::string plotColour(size_t i) {
    return std::string("rgb '") + kColours[i % kColours.size()] + "'";
}

int plotPointType(size_t i) {
    return kPointTypes[i % kPointTypes.size()];
}

PlotScript linePlot(const std::string& name, const std::string& title, const std::string& xLabel,
                    const std::string& yLabel, const std::vector<PlotSeries>& series,
                    const std::vector<std::string>& categories) {
    PlotScript s;
    s.name = name;
    // The key goes below the plot, one line per series: long labels must not squeeze the axes.
    s.height = 440 + 13 * int(series.size());
    s.data = "# " + name + ": x y; one block per line (" + std::to_string(series.size()) + ")\n";
    // Family colours where lines of several families meet; lines of one family (a parameter's
    // scaling, one line per view) keep the cycle, which tells them apart.
    bool familyColours = false;
    for (const PlotSeries& line : series)
        familyColours = familyColours || line.colour != series.front().colour;
    std::vector<double> xs, ys;
    s.plot = "plot ";
    for (size_t i = 0; i < series.size(); ++i) {
        s.data += "# block " + std::to_string(i) + ": " + dataComment(series[i].title) + "\n";
        for (const auto& [x, y] : series[i].points) {
            s.data += num(x) + " " + num(y) + "\n";
            xs.push_back(x);
            ys.push_back(y);
        }
        s.data += "\n\n";
        s.plot += std::string(i ? ", \\\n     " : "") + quotedData(name) + " index " +
                  std::to_string(i) + " using 1:2 with linespoints " +
                  (!familyColours || series[i].colour.empty()
                       ? styleSpec(i, 1.0)
                       : "pt " + std::to_string(plotPointType(i)) + " ps 1 lc rgb '" +
                             series[i].colour + "'") +
                  " title " + gnuplotString(series[i].title);
    }
    s.settings = "set title " + gnuplotString(title) + "\n";
    s.settings += "set xlabel " + gnuplotString(xLabel) + "\n";
    s.settings += "set ylabel " + gnuplotString(yLabel) + "\n";
    s.settings += "set grid\nset key outside below left Left reverse maxcols 1 font ',8'\n";
    if (categories.empty()) {
        // Resolutions and sizes grow by powers of two: a log axis from a factor of 4 on.
        s.settings += axisSettings('x', xs, true, true, 4.0, 2);
    } else {
        s.settings += "unset logscale x\nset xrange [-0.5:" + num(double(categories.size()) - 0.5) +
                      "]\nset xtics (";
        for (size_t i = 0; i < categories.size(); ++i)
            s.settings += (i ? ", " : "") + gnuplotString(categories[i]) + " " + std::to_string(i);
        s.settings += ")\n";
    }
    s.settings += axisSettings('y', ys, true, true);
    return s;
}

std::vector<ReportPlot> reportPlots(const ReportIndex& index) {
    std::vector<ReportPlot> plots;
    PlotNames names;
    for (const Json* view : index.views) {
        const auto& runs = index.runsOf(textAt(*view, {"id"}));
        for (ReportPlot& plot : errorTimePlots(*view, viewTitle(*view), runs, names))
            plots.push_back(std::move(plot));
        ReportPlot plot;
        if (passesPlot(*view, runs, names, plot)) plots.push_back(std::move(plot));
    }
    for (ReportPlot& plot : scalingPlots(index, names)) plots.push_back(std::move(plot));
    for (const Json* view : index.views) dualityPlots(index, *view, names, plots);
    for (ReportPlot& plot : costDualityPlots(index, names)) plots.push_back(std::move(plot));
    for (ReportPlot& plot : sequencePlots(index, names)) plots.push_back(std::move(plot));
    return plots;
}

const ReportPlot* findPlot(const std::vector<ReportPlot>& plots, PlotKind kind,
                           const std::string& viewId) {
    for (const ReportPlot& p : plots)
        if (p.kind == kind && p.viewId == viewId) return &p;
    return nullptr;
}

}  // namespace shadowlab::compare
