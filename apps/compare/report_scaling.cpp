// The scaling plots of reportPlots: how technique time grows with the scene's triangles, the
// image's pixels and each swept parameter (numeric on a numeric axis, else one tick per value,
// e.g. the IZB's time against izb.fit). A line joins runs that differ only in the
// plotted quantity, so each line is one configuration's cost curve.
#include <algorithm>
#include <map>

#include "apps/compare/plot_style.h"
#include "apps/compare/report_plots.h"

namespace shadowlab::compare {

namespace {

// Collects points into lines by key, lines in first-seen order.
class SeriesSet {
  public:
    // `run` gives the line its technique family's colour (plot_style.h).
    void add(const std::string& key, const std::string& title, const Json& run, double x,
             double y) {
        auto [it, added] = m_index.emplace(key, m_series.size());
        if (added) m_series.push_back({title, {}, familyColour(textAt(run, {"technique"}))});
        m_series[it->second].points.emplace_back(x, y);
    }

    // The lines with at least two distinct x values (a single point is no scaling), sorted
    // by x; equal x keep document order.
    std::vector<PlotSeries> lines() const {
        std::vector<PlotSeries> out;
        for (PlotSeries s : m_series) {
            std::stable_sort(s.points.begin(), s.points.end(),
                             [](const auto& a, const auto& b) { return a.first < b.first; });
            if (s.points.front().first != s.points.back().first) out.push_back(std::move(s));
        }
        return out;
    }

  private:
    std::map<std::string, size_t> m_index;
    std::vector<PlotSeries> m_series;
};

std::optional<double> techniqueMs(const Json& run) {
    if (runFailed(run)) return std::nullopt;
    const auto ms = numberAt(run, {"timing", "technique_ms"});
    if (!ms || *ms <= 0.0) return std::nullopt;
    return ms;
}

std::string paramsKey(const Json& run) {
    const Json* params = findAt(run, {"params"});
    return params ? params->dump() : "{}";
}

std::string sizeText(const Json& view) {
    return textAt(view, {"width"}) + "x" + textAt(view, {"height"});
}

void addPlot(std::vector<ReportPlot>& plots, PlotNames& names, const std::string& base,
             const std::string& title, const std::string& xLabel, const SeriesSet& set,
             const std::string& caption, const std::vector<std::string>& categories = {}) {
    const std::vector<PlotSeries> lines = set.lines();
    if (lines.empty()) return;
    ReportPlot plot;
    plot.script = linePlot(names.unique(base), title, xLabel, "technique GPU time, median (ms)",
                           lines, categories);
    plot.kind = PlotKind::Scaling;
    plot.caption = caption;
    plots.push_back(std::move(plot));
}

void trianglesPlot(const ReportIndex& index, PlotNames& names, std::vector<ReportPlot>& plots) {
    SeriesSet set;
    for (const Json* run : index.runs) {
        const Json* view = index.view(textAt(*run, {"view"}));
        const auto ms = techniqueMs(*run);
        const auto triangles = view ? numberAt(*view, {"triangles"}) : std::nullopt;
        if (!ms || !triangles) continue;
        const std::string size = sizeText(*view);
        set.add(size + "|" + textAt(*run, {"configuration"}) + "|" + paramsKey(*run),
                textAt(*run, {"label"}) + " @ " + size, *run, *triangles, *ms);
    }
    addPlot(plots, names, "scale_triangles", "Technique time against scene triangles", "triangles",
            set,
            "Technique time against the scene's triangle count: one line per configuration "
            "and image size.");
}

void pixelsPlot(const ReportIndex& index, PlotNames& names, std::vector<ReportPlot>& plots) {
    SeriesSet set;
    for (const Json* run : index.runs) {
        const Json* view = index.view(textAt(*run, {"view"}));
        const auto ms = techniqueMs(*run);
        if (!ms || !view) continue;
        const auto width = numberAt(*view, {"width"});
        const auto height = numberAt(*view, {"height"});
        if (!width || !height) continue;
        std::string scene = textAt(*view, {"scene_path"});
        if (scene.empty()) scene = textAt(*view, {"scene"});
        set.add(scene + "|" + textAt(*run, {"configuration"}) + "|" + paramsKey(*run),
                textAt(*run, {"label"}) + " (" + textAt(*view, {"scene"}) + ")", *run,
                *width * *height, *ms);
    }
    addPlot(plots, names, "scale_pixels", "Technique time against image pixels",
            "pixels (width x height)", set,
            "Technique time against the image's pixel count: one line per configuration and "
            "scene.");
}

// True when every run that sweeps `name` gives it a numeric value.
bool numericParameter(const ReportIndex& index, const std::string& name) {
    for (const Json* run : index.runs) {
        const Json* swept = findAt(*run, {"swept"});
        if (!swept || !swept->is_object() || !swept->contains(name)) continue;
        if (!parseNumber(jsonText((*swept)[name]))) return false;
    }
    return true;
}

// A non-numeric parameter's values (izb.fit: scene, samples, cascades) in first-seen order.
std::vector<std::string> categoriesOf(const ReportIndex& index, const std::string& name) {
    std::vector<std::string> out;
    for (const Json* run : index.runs)
        for (const auto& [key, value] : stringPairs(*run, "swept"))
            if (key == name && std::find(out.begin(), out.end(), value) == out.end())
                out.push_back(value);
    return out;
}

void parameterPlot(const ReportIndex& index, const std::string& name, PlotNames& names,
                   std::vector<ReportPlot>& plots) {
    const std::vector<std::string> categories =
        numericParameter(index, name) ? std::vector<std::string>{} : categoriesOf(index, name);
    SeriesSet set;
    for (const Json* run : index.runs) {
        const auto ms = techniqueMs(*run);
        if (!ms) continue;
        std::optional<double> x;
        std::string others;
        for (const auto& [key, value] : stringPairs(*run, "swept")) {
            if (key == name) {
                const auto at = std::find(categories.begin(), categories.end(), value);
                x = categories.empty() ? parseNumber(value)
                                       : std::optional<double>(double(at - categories.begin()));
            } else {
                others += " " + key + "=" + value;
            }
        }
        if (!x) continue;
        const std::string viewId = textAt(*run, {"view"});
        const Json* view = index.view(viewId);
        const std::string where = view ? textAt(*view, {"scene"}) + " " + sizeText(*view) : viewId;
        const std::string configuration = textAt(*run, {"configuration"});
        set.add(viewId + "|" + configuration + "|" + others,
                configuration + others + " (" + viewId + " " + where + ")", *run, *x, *ms);
    }
    addPlot(plots, names, "scale_" + name, "Technique time against " + name, name, set,
            "Technique time against the swept parameter " + name +
                ": one line per view, configuration and other swept values.",
            categories);
}

}  // namespace

std::vector<ReportPlot> scalingPlots(const ReportIndex& index, PlotNames& names) {
    std::vector<ReportPlot> plots;
    trianglesPlot(index, names, plots);
    pixelsPlot(index, names, plots);
    for (const std::string& name : index.sweptNames) parameterPlot(index, name, names, plots);
    return plots;
}

}  // namespace shadowlab::compare
