#include "apps/compare/paper_figures.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "apps/compare/front_check.h"
#include "apps/compare/gnuplot.h"
#include "apps/compare/metrics_decl.h"
#include "apps/compare/plot_style.h"
#include "apps/compare/report_html_text.h"
#include "framework/metrics/atomic_file.h"
#include "framework/metrics/image_io.h"

namespace shadowlab::compare {

namespace {

namespace fs = std::filesystem;

// The metrics of the paper's error-time figures: shadow aliasing apart from geometric
// aliasing, and exactness (wrong interior pixels against the same samples).
constexpr std::array<std::string_view, 2> kPaperMetrics = {"shadow_all_mae",
                                                           "same_interior_wrong_fraction"};
constexpr uint32_t kInsetScale = 3;
constexpr int kPanelPx = 120;  // the image grid's row height
constexpr int kLabelPx = 170, kGapPx = 6, kHeaderPx = 24;
constexpr size_t kMaxGridRuns = 7;

std::string viewName(const Json& view) {
    return textAt(view, {"id"}) + " " + textAt(view, {"scene"}) + " / " + textAt(view, {"view"}) +
           " " + textAt(view, {"width"}) + "x" + textAt(view, {"height"});
}

bool isMainView(const Json& view) {
    return !findAt(view, {"sequence"});
}

// The crop of `image` at the window, each pixel repeated `scale` times (nearest).
metrics::ImageF crop(const metrics::ImageF& image, uint32_t x0, uint32_t y0, uint32_t size) {
    const uint32_t w = std::min(size, image.width - std::min(x0, image.width));
    const uint32_t h = std::min(size, image.height - std::min(y0, image.height));
    metrics::ImageF out(w * kInsetScale, h * kInsetScale, image.channels);
    for (uint32_t y = 0; y < out.height; ++y)
        for (uint32_t x = 0; x < out.width; ++x)
            for (uint32_t c = 0; c < image.channels; ++c)
                out.at(x, y, c) = image.at(x0 + x / kInsetScale, y0 + y / kInsetScale, c);
    return out;
}

// Per technique family, its non-debug run with the least shadow-only MAE at 1 and at 32 spp.
std::vector<const Json*> gridRuns(const std::vector<const Json*>& runs) {
    const MetricColumn& metric = errorTimeMetricNamed("shadow_all_mae");
    std::map<std::pair<std::string, int>, std::pair<double, const Json*>> best;
    std::vector<std::pair<std::string, int>> order;
    for (const CostRun& r : costRuns(runs, &metric)) {
        if (r.debug) continue;
        const std::pair key{textAt(*r.run, {"technique"}),
                            int(numberAt(*r.run, {"samples_per_pixel"}).value_or(1))};
        auto it = best.find(key);
        if (it == best.end()) order.push_back(key);
        if (it == best.end() || r.cost.error < it->second.first) best[key] = {r.cost.error, r.run};
    }
    std::vector<const Json*> out;
    for (const auto& key : order)
        if (out.size() < kMaxGridRuns) out.push_back(best[key].second);
    return out;
}

struct GridRow {
    std::string label;
    std::vector<std::string> images;  // file names in the figure folder, "" for a blank cell
};

std::string panel(const std::string& file, double x, double y, double w, double h, int imgW,
                  int imgH) {
    return "set origin " + formatNumber(x, 6) + "," + formatNumber(y, 6) + "\nset size " +
           formatNumber(w, 6) + "," + formatNumber(h, 6) +
           "\nset xrange [-0.5:" + formatNumber(imgW - 0.5, 8) +
           "]\nset yrange [-0.5:" + formatNumber(imgH - 0.5, 8) + "]\nplot " + gnuplotString(file) +
           " binary filetype=png with rgbimage notitle\n";
}

// The grid's multiplot: a label column, then per row the full lit image (its aspect) and three
// square insets, with column titles on top.
void layoutGrid(const std::vector<GridRow>& rows, int fullW, int fullH, int insetPx,
                PlotScript& s) {
    const int litW = kPanelPx * fullW / fullH;
    s.multiplot = true;
    s.width = kLabelPx + litW + 3 * kPanelPx + 5 * kGapPx;
    s.height = kHeaderPx + int(rows.size()) * (kPanelPx + kGapPx);
    const double W = s.width, H = s.height;
    s.settings =
        "unset border\nunset tics\nunset key\nunset grid\nset lmargin 0\nset rmargin 0\n"
        "set tmargin 0\nset bmargin 0\n";
    const std::vector<std::pair<int, std::string>> cells = {
        {kLabelPx, "lit"},
        {kLabelPx + litW + kGapPx, "inset: lit"},
        {kLabelPx + litW + kPanelPx + 2 * kGapPx, "inset: visibility"},
        {kLabelPx + litW + 2 * kPanelPx + 3 * kGapPx, "inset: error vs truth"}};
    int tag = 1;
    for (const auto& [x, title] : cells)
        s.settings += "set label " + std::to_string(tag++) + " " + gnuplotString(title) +
                      " at screen " + formatNumber((x + 2) / W, 6) + ", screen " +
                      formatNumber(1.0 - 16.0 / H, 6) + " left font ',9'\n";
    for (size_t r = 0; r < rows.size(); ++r) {
        const double yMid = 1.0 - (kHeaderPx + r * (kPanelPx + kGapPx) + kPanelPx / 2.0) / H;
        s.settings += "set label " + std::to_string(tag++) + " " + gnuplotString(rows[r].label) +
                      " at screen " + formatNumber(4.0 / W, 6) + ", screen " +
                      formatNumber(yMid, 6) + " left font ',8'\n";
    }
    s.plot = "set multiplot\n";
    bool first = true;
    for (size_t r = 0; r < rows.size(); ++r) {
        const double y = 1.0 - (kHeaderPx + (r + 1) * (kPanelPx + kGapPx) - kGapPx) / H;
        for (size_t c = 0; c < rows[r].images.size(); ++c) {
            if (rows[r].images[c].empty()) continue;
            const int w = c == 0 ? litW : kPanelPx;
            s.plot += panel(rows[r].images[c], cells[c].first / W, y, w / W, kPanelPx / H,
                            c == 0 ? fullW : insetPx, c == 0 ? fullH : insetPx);
            // Labels belong to the first panel only (multiplot redraws them with each plot).
            if (first) s.plot += "unset label\n";
            first = false;
        }
    }
    s.plot += "unset multiplot";
}

bool imageGrid(const Json& view, const std::vector<const Json*>& runs, const fs::path& reportDir,
               const fs::path& outDir, PlotNames& names, PaperFigure& out) {
    const std::vector<const Json*> chosen = gridRuns(runs);
    if (chosen.empty()) return false;
    // One window for every row: the inset of the chosen run with the largest edge error against
    // the shadow-only truth, where the rows differ most.
    const std::vector<MetricColumn> columns = metricColumns(metricDecls());
    const MetricColumn& edge = *findColumn(columns, "shadow_edge_mae");
    const Json* windowRun = *std::max_element(chosen.begin(), chosen.end(), [&](auto a, auto b) {
        return metricNumber(*a, edge).value_or(0.0) < metricNumber(*b, edge).value_or(0.0);
    });
    const auto wx = numberAt(*windowRun, {"inset", "x"}), wy = numberAt(*windowRun, {"inset", "y"});
    const auto ws = numberAt(*windowRun, {"inset", "size"});
    if (!wx || !wy || !ws) return false;
    const std::string id = textAt(view, {"id"});
    out.script.name = names.unique("image_grid_" + id);
    fs::create_directories(outDir / "images");
    const auto load = [&](const std::string& rel) -> std::optional<metrics::ImageF> {
        std::error_code ec;
        if (rel.empty() || !fs::is_regular_file(reportDir / rel, ec)) return std::nullopt;
        return metrics::readPng(reportDir / rel);
    };
    std::vector<GridRow> rows;
    int fullW = 0, fullH = 0, insetPx = int(*ws) * int(kInsetScale);
    const auto addRow = [&](const std::string& label, const std::string& stem,
                            std::vector<std::string> sources) {
        GridRow row{label, {}};
        for (size_t c = 0; c < sources.size(); ++c) {
            const auto image = load(sources[c]);
            if (!image) {
                row.images.push_back("");
                continue;
            }
            const metrics::ImageF picture =
                c == 0 ? *image : crop(*image, uint32_t(*wx), uint32_t(*wy), uint32_t(*ws));
            if (c == 0) fullW = int(picture.width), fullH = int(picture.height);
            const std::string file =
                "images/" + out.script.name + "_" + stem + "_" + std::to_string(c) + ".png";
            metrics::writePng8(outDir / file, picture);
            row.images.push_back(file);
        }
        rows.push_back(std::move(row));
    };
    addRow("truth (Embree)", "truth",
           {textAt(view, {"images", "lit"}), textAt(view, {"images", "lit"}),
            textAt(view, {"images", "truth"}), ""});
    for (size_t r = 0; r < chosen.size(); ++r) {
        addRow(textAt(*chosen[r], {"label"}), std::to_string(r),
               {textAt(*chosen[r], {"images", "lit"}), textAt(*chosen[r], {"images", "lit"}),
                textAt(*chosen[r], {"images", "visibility"}),
                textAt(*chosen[r], {"images", "error"})});
    }
    if (fullW == 0 || fullH == 0) return false;
    PlotScript& s = out.script;
    layoutGrid(rows, fullW, fullH, insetPx, s);
    s.data = "# " + s.name + ": the image grid draws PNGs from images/; rows: truth, then";
    for (const Json* run : chosen) s.data += " '" + dataComment(textAt(*run, {"label"})) + "'";
    s.data += "\n";
    out.caption = viewName(view) +
                  ": the truth and, per technique family, its run with the "
                  "least shadow-only MAE at 1 and at 32 samples per pixel. Columns: the lit "
                  "image, then 3x insets of the " +
                  formatNumber(*ws, 4) + " px window at (" + formatNumber(*wx, 5) + ", " +
                  formatNumber(*wy, 5) + ") where the error along shadow edges of " +
                  textAt(*windowRun, {"label"}) +
                  " is worst: lit, visibility, signed error against the truth (red: too "
                  "bright, blue: too dark).";
    return true;
}

}  // namespace

std::vector<PaperFigure> paperFigures(const ReportIndex& index,
                                      const std::vector<ReportPlot>& plots,
                                      const fs::path& reportDir, const fs::path& outDir) {
    std::vector<PaperFigure> figures;
    PlotNames names;
    for (const Json* view : index.views) {
        if (!isMainView(*view)) continue;
        const auto& runs = index.runsOf(textAt(*view, {"id"}));
        for (std::string_view name : kPaperMetrics) {
            const MetricColumn& metric = errorTimeMetricNamed(name);
            ReportPlot plot;
            if (errorTimePlot(*view, viewName(*view) + ": " + metricShortTitle(metric), runs,
                              metric, names, plot))
                figures.push_back({plot.script, plot.caption});
        }
    }
    for (const ReportPlot& p : plots) {
        // The duality on the still views (the frame a view in motion starts from repeats it).
        const Json* view = index.view(p.viewId);
        const bool duality = p.kind == PlotKind::Duality &&
                             !p.script.name.starts_with("duality_dist") && view &&
                             isMainView(*view);
        if (duality || p.kind == PlotKind::TemporalPareto) {
            PaperFigure f{p.script, p.caption};
            f.script.name = names.unique(p.script.name);
            // The data file is named after the plot: the script reads it by the new name.
            const std::string from = gnuplotString(p.script.name + ".dat");
            const std::string to = gnuplotString(f.script.name + ".dat");
            for (size_t at = f.script.plot.find(from); at != std::string::npos;
                 at = f.script.plot.find(from, at + to.size()))
                f.script.plot.replace(at, from.size(), to);
            figures.push_back(std::move(f));
        }
    }
    for (const Json* view : index.views) {
        PaperFigure grid;
        if (isMainView(*view) &&
            imageGrid(*view, index.runsOf(textAt(*view, {"id"})), reportDir, outDir, names, grid))
            figures.push_back(std::move(grid));
    }
    return figures;
}

void writePaperFigures(const ReportIndex& index, const std::vector<ReportPlot>& plots,
                       const fs::path& reportDir, const fs::path& outDir) {
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec) {
        throw std::runtime_error("cannot write the paper figures: cannot create folder '" +
                                 outDir.string() + "' (" + ec.message() + ").");
    }
    const std::vector<PaperFigure> figures = paperFigures(index, plots, reportDir, outDir);
    const Gnuplot gnuplot;
    nlohmann::json list = nlohmann::json::array();
    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Paper "
        "figures</title>\n<style>body { font-family: sans-serif; margin: 1.5em; } figure { "
        "margin: 1em 0 2em; } figure img { max-width: 100%; height: auto; border: 1px solid "
        "#e0e0e0; } figcaption { max-width: 60em; }</style>\n</head>\n<body>\n<h1>Paper "
        "figures</h1>\n<p>Each figure as SVG and PDF, with its gnuplot script (.gp), its data "
        "(.dat) and its caption (.txt).</p>\n";
    for (const PaperFigure& f : figures) {
        gnuplot.draw(outDir, f.script, false);
        const std::string& n = f.script.name;
        metrics::writeTextFileAtomic(outDir / (n + ".txt"), f.caption + "\n");
        list.push_back({{"name", n},
                        {"caption", f.caption},
                        {"files", {n + ".svg", n + ".pdf", n + ".gp", n + ".dat", n + ".txt"}}});
        const std::string url = htmlEscape(urlPath(n));
        html += "<figure id=\"" + url + "\"><img src=\"" + url + ".svg\" alt=\"" +
                htmlEscape(f.caption) + "\"><figcaption>" + htmlEscape(f.caption) + " <a href=\"" +
                url + ".pdf\">PDF</a> <a href=\"" + url + ".gp\">script</a> <a href=\"" + url +
                ".dat\">data</a></figcaption></figure>\n";
    }
    // The fronts' exactness checks (front_check.h), for the text beside the figures.
    nlohmann::json checks = nlohmann::json::array();
    html +=
        "<h2>Pareto fronts and exactness</h2>\n<table border=\"1\" cellpadding=\"3\">"
        "<tr><th>view</th><th>front by</th><th>on the front</th><th>weakly optimal</th>"
        "<th>front, by time</th></tr>\n";
    for (const FrontCheck& c : exactnessChecks(index)) {
        checks.push_back({{"view", c.viewId},
                          {"metric", c.metric},
                          {"wanted", c.wanted},
                          {"holds", c.holds},
                          {"weakly_optimal", c.weakly},
                          {"front", c.front}});
        std::string front;
        for (const std::string& label : c.front) front += (front.empty() ? "" : "; ") + label;
        html += "<tr><td>" + htmlEscape(c.viewId) + "</td><td>" + htmlEscape(c.metric) +
                "</td><td>" + (c.holds ? "yes" : "<b>no</b>") + ": " + htmlEscape(c.wanted) +
                "</td><td>" + (c.weakly ? "yes" : "<b>no</b>") + "</td><td>" + htmlEscape(front) +
                "</td></tr>\n";
    }
    html += "</table>\n</body>\n</html>\n";
    metrics::writeTextFileAtomic(
        outDir / "figures.json",
        nlohmann::json{{"figures", list}, {"checks", checks}}.dump(1) + "\n");
    metrics::writeTextFileAtomic(outDir / "index.html", html);
}

}  // namespace shadowlab::compare
