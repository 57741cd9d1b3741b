// The cost-duality plots of reportPlots: per view, the IZB runs' warp-model work
// (simt_steps_w32) beside their measured time, both relative to one run, so whether the time
// follows the work shows bar against bar. A run paired with a shadow-map run ("duality_with")
// also gets that run's mean texel density in the data file, when the pair recorded one.
#include <algorithm>

#include "apps/compare/report_plots.h"

namespace shadowlab::compare {

namespace {

constexpr double kBarOffset = 0.18;  // each bar's centre from its run's tick
constexpr double kBarWidth = 0.34;

struct CostEntry {
    const Json* run = nullptr;
    double steps = 0.0;             // simt_steps_w32
    double ms = 0.0;                // technique_ms, > 0
    std::optional<double> density;  // the paired run's mean_texel_density
};

std::string num(double v) {
    return formatNumber(v, 10);
}

std::vector<CostEntry> costEntries(const ReportIndex& index, const std::vector<const Json*>& runs) {
    std::vector<CostEntry> entries;
    for (const Json* run : runs) {
        if (runFailed(*run)) continue;  // runs that count warp-model steps take part
        const auto steps = numberAt(*run, {"counters", "simt_steps_w32"});
        const auto ms = numberAt(*run, {"timing", "technique_ms"});
        if (!steps || !ms || *ms <= 0.0 || *steps < 0.0) continue;
        CostEntry e{run, *steps, *ms, std::nullopt};
        if (const Json* partner = index.run(textAt(*run, {"duality_with"}))) {
            e.density = numberAt(*partner, {"counters", "mean_texel_density"});
        }
        entries.push_back(e);
    }
    return entries;
}

bool costDualityPlot(const ReportIndex& index, const Json& view, PlotNames& names,
                     ReportPlot& out) {
    const std::vector<CostEntry> entries = costEntries(index, index.runsOf(textAt(view, {"id"})));
    // One run compares with nothing; the base is the first run with work to divide by.
    const auto base = std::find_if(entries.begin(), entries.end(),
                                   [](const CostEntry& e) { return e.steps > 0.0; });
    if (entries.size() < 2 || base == entries.end()) return false;

    const std::string id = textAt(view, {"id"});
    const std::string baseLabel = textAt(*base->run, {"label"});
    PlotScript& s = out.script;
    s.name = names.unique("cost_duality_" + id);
    s.height = 520;
    s.data = "# " + s.name +
             ": entry simt_steps_w32 technique_ms steps_relative ms_relative "
             "mean_texel_density; relative to entry " +
             std::to_string(base - entries.begin()) + " (" + dataComment(baseLabel) +
             "); mean_texel_density is the duality_with run's, '-' when it has none\n";
    double top = 1.0;
    for (size_t i = 0; i < entries.size(); ++i) {
        const CostEntry& e = entries[i];
        const double steps = e.steps / base->steps;
        const double ms = e.ms / base->ms;
        top = std::max({top, steps, ms});
        std::string partner = textAt(*e.run, {"duality_with"});
        s.data += "# entry " + std::to_string(i) + ": " + dataComment(textAt(*e.run, {"label"})) +
                  " (" + dataComment(textAt(*e.run, {"id"})) + ")" +
                  (partner.empty() ? "" : ", duality_with " + dataComment(partner)) + "\n";
        s.data += std::to_string(i) + " " + num(e.steps) + " " + num(e.ms) + " " + num(steps) +
                  " " + num(ms) + " " + (e.density ? num(*e.density) : "-") + "\n";
    }
    const std::string data = gnuplotString(s.name + ".dat");
    s.settings = "set title " +
                 gnuplotString(id + ": IZB warp-model work and time, relative to " + baseLabel) +
                 "\n";
    s.settings += "set ylabel " + gnuplotString("relative to " + baseLabel) + "\n";
    s.settings += "set datafile missing '-'\nset style fill solid 0.85 noborder\n";
    s.settings += "set grid ytics\nset key below\nset bmargin 9\n";
    s.settings += "set xrange [-0.6:" + num(double(entries.size()) - 0.4) + "]\n";
    s.settings += "set yrange [0:" + num(top * 1.1) + "]\n";
    s.settings += "set xtics rotate by -30 font ',8' (";
    for (size_t i = 0; i < entries.size(); ++i) {
        s.settings += std::string(i ? ", " : "") +
                      gnuplotString(textAt(*entries[i].run, {"label"})) + " " + std::to_string(i);
    }
    s.settings += ")\n";
    s.plot = "plot " + data + " using ($1-" + num(kBarOffset) + "):4:(" + num(kBarWidth) +
             ") with boxes fc " + plotColour(0) + " title " +
             gnuplotString("simt_steps_w32 (warp-model work)");
    s.plot += ", \\\n     " + data + " using ($1+" + num(kBarOffset) + "):5:(" + num(kBarWidth) +
              ") with boxes fc " + plotColour(1) + " title " +
              gnuplotString("technique_ms (measured time)");
    s.plot += ", \\\n     1 with lines dt 2 lc rgb '#404040' notitle";

    out.kind = PlotKind::CostDuality;
    out.viewId = id;
    out.caption = id + ": per IZB run, the warp-model steps at width 32 and the technique's " +
                  "median GPU time, each relative to " + baseLabel +
                  "; where the time follows the work, the bars of a run are equal.";
    return true;
}

}  // namespace

std::vector<ReportPlot> costDualityPlots(const ReportIndex& index, PlotNames& names) {
    std::vector<ReportPlot> plots;
    for (const Json* view : index.views) {
        ReportPlot plot;
        if (costDualityPlot(index, *view, names, plot)) plots.push_back(std::move(plot));
    }
    return plots;
}

}  // namespace shadowlab::compare
