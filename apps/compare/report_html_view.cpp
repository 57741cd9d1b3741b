// One view's section of index.html: what was measured, how the runs compare, and their images.
#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string_view>

#include "apps/compare/gnuplot.h"
#include "apps/compare/report_html.h"
#include "apps/compare/report_html_text.h"
#include "apps/compare/report_motion.h"

namespace shadowlab::compare {

namespace {

constexpr double kMiB = 1024.0 * 1024.0;

// The run images in grid order; anything else in run.images (debug_*) follows in one cell.
constexpr std::array<std::pair<const char*, const char*>, 7> kRunImages = {{
    {"lit", "lit"},
    {"visibility", "visibility"},
    {"error", "error vs truth"},
    {"flip", "FLIP vs truth"},
    {"inset_lit", "inset lit"},
    {"inset_visibility", "inset visibility"},
    {"inset_error", "inset error"},
}};

// Visibility and debug images are mostly white or black: they get a framed thumbnail
// (figure.vis) so they stand apart from the page.
std::string thumbClass(std::string_view key) {
    std::string css = key.starts_with("inset") ? "thumb inset" : "thumb";
    if (key.find("visibility") != std::string_view::npos || key.starts_with("debug_"))
        css += " vis";
    return css;
}

std::string cell(const std::string& html, const char* cssClass = nullptr) {
    return cssClass ? "<td class=\"" + std::string(cssClass) + "\">" + html + "</td>"
                    : "<td>" + html + "</td>";
}

std::string numberCell(std::optional<double> value, int digits = 4) {
    return value ? cell(formatNumber(*value, digits), "num") : cell("&ndash;", "num");
}

std::string timeCell(const Json& run) {
    const auto median = numberAt(run, {"timing", "technique_ms"});
    if (!median) return cell("&ndash;", "num");
    std::string text = formatNumber(*median, 4);
    const auto lo = numberAt(run, {"timing", "technique_min_ms"});
    const auto hi = numberAt(run, {"timing", "technique_max_ms"});
    if (lo && hi) {
        text += " <span class=\"range\">[" + formatNumber(*lo, 4) + "&ndash;" +
                formatNumber(*hi, 4) + "]</span>";
    }
    return cell(text, "num");
}

std::string countersList(const Json& counters) {
    std::string text;
    for (const auto& [name, value] : counters.items()) {
        // Whole counts exactly (a list total of 123456789 is not 1.23457e+08), even when the
        // runner stored them as doubles.
        std::string shown = jsonText(value);
        if (value.is_number_float()) {
            const double v = value.get<double>();
            shown =
                std::abs(v) < 1e15 && v == std::floor(v) ? formatFixed(v, 0) : formatNumber(v, 6);
        }
        text += (text.empty() ? "" : ", ") + htmlEscape(name) + "=" + htmlEscape(shown);
    }
    return text;
}

// The counters, folded: a <details> whose summary says how many there are.
std::string countersText(const Json& run) {
    const Json* counters = findAt(run, {"counters"});
    if (!counters || !counters->is_object() || counters->empty()) return "";
    return "<details><summary>" + std::to_string(counters->size()) + " counters</summary>" +
           countersList(*counters) + "</details>";
}

std::string factsHtml(const Json& view) {
    std::string html = "<p class=\"facts\">Scene <b>" + htmlEscape(textAt(view, {"scene"})) +
                       "</b>, view <b>" + htmlEscape(textAt(view, {"view"})) + "</b> (" +
                       htmlEscape(textAt(view, {"scene_path"})) + "), " +
                       htmlEscape(textAt(view, {"width"})) + "&times;" +
                       htmlEscape(textAt(view, {"height"})) + " pixels, " +
                       htmlEscape(textAt(view, {"triangles"})) + " triangles.";
    const Json* reference = findAt(view, {"reference_ms"});
    if (reference && reference->is_object() && !reference->empty()) {
        html += " Embree reference time:";
        bool first = true;
        for (const auto& [name, value] : reference->items()) {
            const double ms = value.is_number() ? value.get<double>() : 0.0;
            html += std::string(first ? " " : ", ") + htmlEscape(name) + " " +
                    (ms > 0.0 ? formatNumber(ms, 4) + "&nbsp;ms" : std::string("cached"));
            first = false;
        }
        html += ".";
    }
    return html + "</p>\n";
}

// The results table's columns after the run's label: kLeadingHeaders, a column per metric
// column of the declarations that have a tableTitle, kTrailingHeaders.
constexpr std::array<const char*, 3> kLeadingHeaders = {
    "spp", "technique ms<br>median [min&ndash;max]", "frame ms"};
constexpr std::array<const char*, 2> kTrailingHeaders = {"memory MiB", "counters"};

std::string metricHeader(const MetricColumn& column) {
    std::string text = htmlEscape(column.decl->tableTitle);
    if (!column.split.empty()) text += "<br>" + htmlEscape(column.split);
    return "<th>" + text + "</th>";
}

std::string metricCell(const Json& run, const MetricColumn& column) {
    const std::optional<double> value = metricNumber(run, column);
    if (!value) return cell("&ndash;", "num");
    const int digits = column.decl->digits;
    switch (column.decl->format) {
        case MetricFormat::Number:
            return cell(formatNumber(*value, digits), "num");
        case MetricFormat::Percent:
            return cell(formatNumber(*value * 100.0, digits) + "&nbsp;%", "num");
    }
    return cell("&ndash;", "num");  // not reached: the switch handles every format
}

std::string imagePath(const Json& owner, const std::string& key) {
    return textAt(owner, {"images", key});
}

std::string imageGrid(const Json& view, const std::vector<const Json*>& runs,
                      const std::filesystem::path& directory) {
    std::string html = "<div class=\"scroll\"><table class=\"images\">\n<thead><tr><th>run</th>";
    for (const auto& [key, title] : kRunImages) html += "<th>" + std::string(title) + "</th>";
    html += "<th>debug</th></tr></thead>\n<tbody>\n";

    html +=
        "<tr><td class=\"label\">truth (Embree, supersampled)</td>" +
        cell(imageFigure(directory, imagePath(view, "lit"), "lit with the truth")) +
        cell(imageFigure(directory, imagePath(view, "truth"), "truth visibility", "thumb vis")) +
        "<td colspan=\"" + std::to_string(kRunImages.size() - 2) + "\"></td></tr>\n";

    for (const Json* run : runs) {
        if (runFailed(*run)) continue;
        const std::string label = textAt(*run, {"label"});
        std::string labelHtml = htmlEscape(label);
        if (const Json* inset = findAt(*run, {"inset"}); inset && inset->is_object()) {
            labelHtml += "<br><span class=\"note\">inset " + htmlEscape(textAt(*inset, {"size"})) +
                         " px at (" + htmlEscape(textAt(*inset, {"x"})) + ", " +
                         htmlEscape(textAt(*inset, {"y"})) + ")</span>";
        }
        html += "<tr>" + cell(labelHtml, "label");
        for (const auto& [key, title] : kRunImages) {
            const std::string path = imagePath(*run, key);
            html += path.empty()
                        ? cell("")
                        : cell(imageFigure(directory, path, label + ": " + title, thumbClass(key)));
        }
        std::string debug;
        if (const Json* images = findAt(*run, {"images"}); images && images->is_object()) {
            for (const auto& [key, value] : images->items()) {
                const bool known = std::any_of(kRunImages.begin(), kRunImages.end(),
                                               [&](const auto& k) { return key == k.first; });
                if (!known)
                    debug += imageFigure(directory, jsonText(value), label + ": " + key,
                                         thumbClass(key));
            }
        }
        html += cell(debug, "debug") + "</tr>\n";
    }
    return html + "</tbody></table></div>\n";
}

}  // namespace

std::string errorTimeFiguresHtml(const std::vector<ReportPlot>& plots, const std::string& viewId) {
    std::string options, figures;
    bool first = true;
    for (const ReportPlot& p : plots) {
        if (p.kind != PlotKind::ErrorTime || p.viewId != viewId) continue;
        const MetricColumn& metric = errorTimeMetricNamed(p.metric);
        options += "<option value=\"" + htmlEscape(p.metric) + "\">" +
                   htmlEscape(metricShortTitle(metric)) + "</option>";
        std::string figure = plotFigure(p);
        // The figure carries its metric, and all but the first start hidden: the selector
        // (kScript in report_html.cpp) shows one at a time.
        figure.replace(0, std::string("<figure class=\"plot\"").size(),
                       "<figure class=\"plot error-time\" data-metric=\"" + htmlEscape(p.metric) +
                           "\"" + (first ? "" : " hidden"));
        figures += figure;
        first = false;
    }
    return "<div class=\"metric-plots\"><label>error metric: <select class=\"metric-select\">" +
           options + "</select></label> <span class=\"note\">one plot per metric, all in " +
           "plots/ as SVG and PDF with their data</span>\n" + figures + "</div>\n";
}

std::string resultsTableHtml(const std::vector<const Json*>& runs,
                             const std::vector<MetricDecl>& decls) {
    std::vector<MetricColumn> metrics = presentColumns(decls, runs);
    std::erase_if(metrics, [](const MetricColumn& c) { return c.decl->tableTitle.empty(); });
    // The front of the first error-time metric the runs have (older documents lack the
    // shadow-only truth).
    const MetricColumn* frontMetric = &errorTimeMetric();
    std::vector<CostRun> costs;
    for (const MetricColumn& m : errorTimeMetrics()) {
        costs = costRuns(runs, &m);
        frontMetric = &m;
        if (!costs.empty()) break;
    }
    std::set<const Json*> front;
    for (size_t i : costFront(costs)) front.insert(costs[i].run);

    std::string html = "<div class=\"scroll\"><table class=\"results\">\n<thead><tr><th>run</th>";
    for (const char* header : kLeadingHeaders) html += "<th>" + std::string(header) + "</th>";
    for (const MetricColumn& column : metrics) html += metricHeader(column);
    for (const char* header : kTrailingHeaders) html += "<th>" + std::string(header) + "</th>";
    html += "</tr></thead>\n<tbody>\n";
    const size_t cellsAfterLabel =
        kLeadingHeaders.size() + metrics.size() + kTrailingHeaders.size();
    for (const Json* run : runs) {
        std::string label = htmlEscape(textAt(*run, {"label"}));
        if (front.count(run)) {
            label += " <span class=\"front\" title=\"on the Pareto front of " +
                     htmlEscape(metricShortTitle(*frontMetric)) +
                     " and time (debug runs left out)\">Pareto</span>";
        }
        for (const auto& [name, value] : overflowCounters(*run)) {
            label +=
                "<br><span class=\"incomplete\" title=\"the measured frame left work out: "
                "its shadows are incomplete\">incomplete: " +
                htmlEscape(name) + " = " + formatFixed(value, 0) + "</span>";
        }
        html += "<tr>" + cell(label, "label");
        if (runFailed(*run)) {
            html += "<td colspan=\"" + std::to_string(cellsAfterLabel) +
                    "\" class=\"error\">failed: " + htmlEscape(textAt(*run, {"error"})) +
                    "</td></tr>\n";
            continue;
        }
        html += numberCell(numberAt(*run, {"samples_per_pixel"})) + timeCell(*run) +
                numberCell(numberAt(*run, {"timing", "frame_ms"}));
        for (const MetricColumn& column : metrics) html += metricCell(*run, column);
        const auto memory = numberAt(*run, {"memory_bytes"});
        html += (memory ? cell(formatFixed(*memory / kMiB, 2), "num") : cell("&ndash;", "num")) +
                cell(countersText(*run), "counters") + "</tr>\n";
    }
    return html + "</tbody></table></div>\n";
}

std::string viewAnchor(const Json& view) {
    return "view-" + safeFileName(textAt(view, {"id"}));
}

std::string viewSectionHtml(const ReportIndex& index, const Json& view,
                            const std::vector<ReportPlot>& plots,
                            const std::filesystem::path& directory) {
    const std::string id = textAt(view, {"id"});
    const auto& runs = index.runsOf(id);
    std::string html = "<section class=\"view\" id=\"" + htmlEscape(viewAnchor(view)) + "\">\n";
    html += "<h2>" + htmlEscape(id) + ": " + htmlEscape(textAt(view, {"scene"})) + " / " +
            htmlEscape(textAt(view, {"view"})) + " " + htmlEscape(textAt(view, {"width"})) +
            "&times;" + htmlEscape(textAt(view, {"height"})) + "</h2>\n";
    html += factsHtml(view);
    if (runs.empty()) {
        html += "<p class=\"empty\">This view has no measured runs yet.</p>\n";
    } else {
        if (findPlot(plots, PlotKind::ErrorTime, id)) {
            html += errorTimeFiguresHtml(plots, id);
        } else {
            html += "<p class=\"empty\">No successful run with a time and an error to plot.</p>\n";
        }
        html += "<h3>Results</h3>\n" + resultsTableHtml(runs);
        if (const ReportPlot* p = findPlot(plots, PlotKind::Passes, id)) {
            html += "<h3>GPU time per pass</h3>\n" + plotFigure(*p);
        }
        html += motionSectionHtml(index, view, plots, directory);
    }
    html += "<h3>Images</h3>\n" + imageGrid(view, runs, directory);
    return html + "</section>\n";
}

}  // namespace shadowlab::compare
