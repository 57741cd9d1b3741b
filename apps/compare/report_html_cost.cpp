// The report page's "Cost model" section: results.json's "cost_model" fits as tables (one per
// technique, one row per pass), the techniques' declared studies (studies.h: the IZB's layers
// and hot spot against one fitted grid), then the cost-duality plots.
#include <algorithm>

#include "apps/compare/report_html.h"
#include "apps/compare/report_html_text.h"
#include "apps/compare/studies.h"

namespace shadowlab::compare {

namespace {

constexpr double kNsPerMs = 1e6;

std::vector<std::string> featureNames(const Json& entry) {
    std::vector<std::string> names;
    if (const Json* features = findAt(entry, {"features"}); features && features->is_array()) {
        for (const Json& f : *features) names.push_back(jsonText(f));
    }
    return names;
}

// "time = a*triangles_drawn + b*traverse_fragments + ..."
std::string formula(const std::vector<std::string>& features) {
    std::string text = "time = ";
    for (size_t i = 0; i < features.size(); ++i) {
        const char letter = char('a' + int(i % 26));
        text += (i ? " + " : "") + std::string(1, letter) + "&middot;" + htmlEscape(features[i]);
    }
    return text;
}

std::string fitRow(const Json& fit, const std::vector<std::string>& features) {
    const auto r2 = numberAt(fit, {"r2"});
    std::string html = "<tr><td>" + htmlEscape(textAt(fit, {"pass"})) + "</td><td class=\"num\">" +
                       (r2 ? formatFixed(*r2, 4) : std::string("&ndash;")) +
                       "</td><td class=\"num\">" + htmlEscape(textAt(fit, {"runs"})) + "</td>";
    const std::string status = textAt(fit, {"status"});
    if (!status.empty()) {
        return html + "<td colspan=\"" + std::to_string(features.size()) + "\" class=\"error\">" +
               htmlEscape(status) + "</td></tr>\n";
    }
    for (const std::string& f : features) {
        const auto ms = numberAt(fit, {"coefficients", f});
        html += "<td class=\"num\">" +
                (ms ? formatNumber(*ms * kNsPerMs, 4) : std::string("&ndash;")) + "</td>";
    }
    return html + "</tr>\n";
}

std::string techniqueTable(const Json& entry) {
    const std::vector<std::string> features = featureNames(entry);
    std::string title = textAt(entry, {"technique"});
    const std::string device = textAt(entry, {"device"});
    if (!device.empty()) title += " on " + device;
    const auto width = numberAt(entry, {"subgroup_size"});
    if (width) title += ", subgroup size " + formatNumber(*width, 6);
    std::string html = "<h3>" + htmlEscape(title) + "</h3>\n<p>" + formula(features) +
                       " (no constant term), fitted by non-negative least squares over this "
                       "report's runs on this device; the coefficients below are in "
                       "nanoseconds per unit.</p>\n";
    html +=
        "<div class=\"scroll\"><table class=\"cost-model\">\n<thead><tr><th>pass</th>"
        "<th>R&sup2;</th><th>runs</th>";
    for (const std::string& f : features) html += "<th>" + htmlEscape(f) + "<br>ns per unit</th>";
    html += "</tr></thead>\n<tbody>\n";
    if (const Json* fits = findAt(entry, {"fits"}); fits && fits->is_array()) {
        for (const Json& fit : *fits) {
            if (fit.is_object()) html += fitRow(fit, features);
        }
    }
    return html + "</tbody></table></div>\n";
}

std::string ratioCell(const std::optional<double>& ratio) {
    return "<td class=\"num\">" + (ratio ? formatFixed(*ratio, 2) + "x" : std::string("&ndash;")) +
           "</td>";
}

// "warp_steps" -> "warp steps"; with '-', "layer_reduction" -> "layer-reduction" (an HTML id).
std::string words(std::string label, char space = ' ') {
    std::replace(label.begin(), label.end(), '_', space);
    return label;
}

std::string studyTable(const Study& study, const StudyGroup& group) {
    const shadow::StudyDecl& s = study.decl;
    const Json& view = *group.view;
    const double spp = group.samplesPerPixel;
    std::string held;
    for (const std::string& p : s.held) {
        const std::string value = textAt(*group.baseline, {"params", p});
        if (!value.empty()) held += (held.empty() ? "" : ", ") + p + "=" + value;
    }
    const std::string title = textAt(view, {"id"}) + " " + textAt(view, {"scene"}) + " " +
                              textAt(view, {"width"}) + "x" + textAt(view, {"height"}) + ", " +
                              formatNumber(spp, 6) + (spp == 1.0 ? " sample" : " samples") +
                              " per pixel: against " + textAt(*group.baseline, {"label"}) +
                              (held.empty() ? "" : " (" + held + ")");
    std::string html = "<h4>" + htmlEscape(title) + "</h4>\n";
    html += "<div class=\"scroll\"><table class=\"" + htmlEscape(words(s.name, '-')) +
            "\">\n<thead><tr><th>run</th><th>" + htmlEscape(words(s.cut.label)) +
            " cut<br>baseline / run</th>";
    for (const shadow::StudyCounter& c : s.ratios)
        html += "<th>" + htmlEscape(words(c.label)) + "<br>run / baseline</th>";
    html += "<th>technique time<br>run / baseline</th></tr></thead>\n<tbody>\n";
    for (const StudyRow& row : group.rows) {
        html += "<tr><td class=\"label\">" + htmlEscape(textAt(*row.run, {"label"})) + "</td>" +
                ratioCell(row.cut);
        for (const std::optional<double>& r : row.ratios) html += ratioCell(r);
        html += ratioCell(row.time) + "</tr>\n";
    }
    return html + "</tbody></table></div>\n";
}

// Does each declared claim hold on this report's runs? One table per view and samples per
// pixel, each with its own baseline.
std::string studyTables(const ReportIndex& index) {
    std::string html;
    for (const Study& study : studies(index)) {
        std::string tables;
        for (const StudyGroup& group : study.groups) tables += studyTable(study, group);
        if (tables.empty()) continue;
        html += "<h3 id=\"" + htmlEscape(words(study.decl.name, '-')) + "\">" +
                htmlEscape(study.decl.title) + "</h3>\n<p>" + htmlEscape(study.decl.claim) +
                "</p>\n" + tables;
    }
    return html;
}

}  // namespace

std::string costModelSectionHtml(const ReportIndex& index, const std::vector<ReportPlot>& plots) {
    std::string tables;
    if (const Json* model = findAt(*index.results, {"cost_model"}); model && model->is_array()) {
        for (const Json& entry : *model) {
            if (entry.is_object()) tables += techniqueTable(entry);
        }
    }
    const std::string layers = studyTables(index);
    std::string figures;
    for (const ReportPlot& p : plots) {
        if (p.kind == PlotKind::CostDuality) figures += plotFigure(p);
    }
    if (tables.empty() && layers.empty() && figures.empty()) return "";
    std::string html = "<section id=\"cost-model\">\n<h2>Cost model</h2>\n";
    if (!tables.empty()) {
        html +=
            "<p>Per technique, its median GPU time and each pass's as a linear function of "
            "its exact work counters; R&sup2; is the share of the time's variation across "
            "the runs that the model explains, and a fit that could not be made says why.</p>\n" +
            tables;
    }
    html += layers;
    if (!figures.empty()) {
        html +=
            "<h3>Cost duality</h3>\n<p>Per view, each IZB run's warp-model work "
            "(simt_steps_w32) beside its measured time, both relative to the same run.</p>\n" +
            figures;
    }
    return html + "</section>\n";
}

}  // namespace shadowlab::compare
