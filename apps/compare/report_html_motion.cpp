// A view's "Motion" part of index.html (report_motion.h): the grid videos, the per-sequence
// numbers of every run and the per-frame plots.
#include <array>
#include <cmath>

#include "apps/compare/report_html_text.h"
#include "apps/compare/report_motion.h"

namespace shadowlab::compare {

namespace {

namespace fs = std::filesystem;

std::string cell(const std::string& html, const char* cssClass = "num") {
    return "<td class=\"" + std::string(cssClass) + "\">" + html + "</td>";
}

std::string number(const Json& run, std::initializer_list<std::string_view> path, int digits = 4,
                   double scale = 1.0, const char* unit = "") {
    const auto v = numberAt(run, path);
    return cell(v ? formatNumber(*v * scale, digits) + unit : std::string("&ndash;"));
}

// A number with the frame it belongs to: "0.012 (frame 5)".
std::string atFrame(const Json& run, std::string_view group, std::string_view key) {
    const auto v = numberAt(run, {"error_sequence", group, key});
    const auto f = numberAt(run, {"error_sequence", group, "worst_frame"});
    if (!v) return cell("&ndash;");
    return cell(formatNumber(*v, 4) +
                (f ? " <span class=\"range\">(frame " + formatFixed(*f, 0) + ")</span>" : ""));
}

// The counter whose change between frames follows the frame time most closely.
std::string strongestDriver(const Json& run) {
    const Json* drivers = findAt(run, {"error_sequence", "time_drivers"});
    if (!drivers || !drivers->is_object()) return cell("&ndash;", "counters");
    std::string best;
    double bestR = 0.0;
    for (const auto& [name, r] : drivers->items()) {
        if (r.is_number() && std::abs(r.get<double>()) > std::abs(bestR)) {
            best = name;
            bestR = r.get<double>();
        }
    }
    if (best.empty()) return cell("&ndash;", "counters");
    return cell(htmlEscape(best) + " (r&nbsp;=&nbsp;" + formatFixed(bestR, 2) + ")", "counters");
}

std::string videoLinks(const Json& run, const fs::path& directory) {
    std::string html;
    for (const char* kind : {"lit", "error"}) {
        const std::string path = textAt(run, {"videos", kind});
        std::error_code ec;
        if (path.empty() || !fs::is_regular_file(directory / path, ec)) continue;
        html += (html.empty() ? "" : " ") + std::string("<a href=\"") + urlPath(path) + "\">" +
                kind + "</a>";
    }
    return cell(html.empty() ? "&ndash;" : html, "label");
}

constexpr std::array<const char*, 14> kHeaders = {"run",
                                                  "median ms",
                                                  "p95 ms",
                                                  "p99 ms",
                                                  "max ms",
                                                  "cv",
                                                  "wrong, mean<br>(same samples)",
                                                  "wrong, worst",
                                                  "truth MAE, mean",
                                                  "truth MAE, worst",
                                                  "flicker excess<br>all / edge / interior",
                                                  "flickering pixels",
                                                  "time follows<br>(counter, r)",
                                                  "videos"};

std::string sequenceTable(const std::vector<const Json*>& runs, const fs::path& directory) {
    std::string html = "<div class=\"scroll\"><table class=\"sequence\">\n<thead><tr>";
    for (const char* h : kHeaders) html += "<th>" + std::string(h) + "</th>";
    html += "</tr></thead>\n<tbody>\n";
    for (const Json* run : runs) {
        const Json& r = *run;
        const auto flicker = [&](std::string_view k) {
            const auto v = numberAt(r, {"error_sequence", "flicker", k});
            return v ? formatNumber(*v, 3) : std::string("&ndash;");
        };
        html += "<tr>" + cell(htmlEscape(textAt(r, {"label"})), "label") +
                number(r, {"error_sequence", "time_ms", "median"}) +
                number(r, {"error_sequence", "time_ms", "p95"}) +
                number(r, {"error_sequence", "time_ms", "p99"}) +
                number(r, {"error_sequence", "time_ms", "max"}) +
                number(r, {"error_sequence", "time_ms", "cv"}, 3) +
                number(r, {"error_sequence", "error_same", "mean_wrong_fraction"}, 3, 100.0,
                       "&nbsp;%") +
                atFrame(r, "error_same", "worst_wrong_fraction") +
                number(r, {"error_sequence", "error_truth", "mean_mae"}) +
                atFrame(r, "error_truth", "worst_mae") +
                cell(flicker("excess") + " / " + flicker("edge") + " / " + flicker("interior")) +
                number(r, {"error_sequence", "flicker", "flickering"}, 3, 100.0, "&nbsp;%") +
                strongestDriver(r) + videoLinks(r, directory) + "</tr>\n";
    }
    return html + "</tbody></table></div>\n";
}

std::string videoFigure(const fs::path& directory, const std::string& path,
                        const std::string& caption) {
    std::error_code ec;
    if (!fs::is_regular_file(directory / path, ec)) return "";
    // Muted: browsers play muted videos without a click, so the page moves when opened.
    return "<figure class=\"video\"><video src=\"" + urlPath(path) +
           "\" controls muted loop autoplay playsinline preload=\"auto\"></video><figcaption>" +
           htmlEscape(caption) + "</figcaption></figure>\n";
}

std::string sequenceFacts(const Json& view) {
    const auto frames = numberAt(view, {"sequence", "frames"});
    const auto fps = numberAt(view, {"sequence", "fps"});
    const auto sun = numberAt(view, {"sequence", "sun_degrees_per_second"});
    std::string html = "<p class=\"facts\">" + (frames ? formatFixed(*frames, 0) : "?") +
                       " frames at " + (fps ? formatNumber(*fps, 4) : "?") +
                       " frames per second, with the scene's own animation";
    if (sun && *sun != 0.0) html += " and the sun turning " + formatNumber(*sun, 4) + "&deg;/s";
    return html +
           ". Every run plays every frame with one instance, each frame timed once and judged "
           "against that frame's reference; excess flicker is the per-pixel frame-to-frame change "
           "beyond the reference's own (0 for an exact technique).</p>\n";
}

}  // namespace

std::string motionSectionHtml(const ReportIndex& index, const Json& view,
                              const std::vector<ReportPlot>& plots, const fs::path& directory) {
    const std::string id = textAt(view, {"id"});
    const std::vector<const Json*> runs = sequenceRuns(index.runsOf(id));
    if (runs.empty()) return "";
    std::string html = "<h3>Motion</h3>\n" + sequenceFacts(view);
    html += videoFigure(directory, gridVideoPath(view, "lit"),
                        "Every frame, lit: the truth, then every run (labels in the tiles).");
    html += videoFigure(directory, gridVideoPath(view, "error"),
                        "Every frame, signed error against that frame's truth: red too bright, "
                        "blue too dark.");
    html += sequenceTable(runs, directory);
    for (PlotKind kind : {PlotKind::FrameTime, PlotKind::FrameError, PlotKind::TemporalPareto})
        if (const ReportPlot* p = findPlot(plots, kind, id)) html += plotFigure(*p);
    return html;
}

}  // namespace shadowlab::compare
