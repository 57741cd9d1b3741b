#include "apps/compare/report_csv.h"

#include <algorithm>
#include <array>

#include "apps/compare/studies.h"

namespace shadowlab::compare {

namespace {

// Where each fixed column's value comes from: the view (scene facts) or the run, by JSON path.
struct Column {
    const char* header;
    bool fromView;
    std::string_view path;  // object keys joined by '.' (no key of the schema has a dot)
};

// The columns before the metrics, then the metrics (metricDecls()), then kTrailingColumns.
const std::array<Column, 17> kLeadingColumns = {{
    {"id", false, "id"},
    {"view_id", false, "view"},
    {"scene", true, "scene"},
    {"view", true, "view"},
    {"width", true, "width"},
    {"height", true, "height"},
    {"triangles", true, "triangles"},
    {"configuration", false, "configuration"},
    {"technique", false, "technique"},
    {"label", false, "label"},
    {"failed", false, "failed"},
    {"error", false, "error"},
    {"samples_per_pixel", false, "samples_per_pixel"},
    {"technique_ms", false, "timing.technique_ms"},
    {"technique_min_ms", false, "timing.technique_min_ms"},
    {"technique_max_ms", false, "timing.technique_max_ms"},
    {"frame_ms", false, "timing.frame_ms"},
}};
constexpr size_t kFailedColumn = 10;  // kLeadingColumns' "failed"

const std::array<Column, 1> kTrailingColumns = {{
    {"memory_bytes", false, "memory_bytes"},
}};

// The metric columns results.csv had before the declarations, in their order then, which
// differs from the results table's: they keep their positions, since scripts read the file by
// position too. Every other declared column follows them in declaration order. Frozen: a new
// metric is declared in metricDecls() only.
constexpr std::array<std::string_view, 7> kFormat1MetricColumns = {"same_all_mae",
                                                                   "same_interior_wrong_fraction",
                                                                   "same_edge_wrong_fraction",
                                                                   "truth_all_mae",
                                                                   "truth_all_rmse",
                                                                   "truth_edge_mae",
                                                                   "truth_interior_mae"};

// The metric columns of a CSV of `runs`: kFormat1MetricColumns first (those `decls` has),
// then the rest of presentColumns in declaration order.
std::vector<MetricColumn> csvMetricColumns(const std::vector<MetricDecl>& decls,
                                           const std::vector<const Json*>& runs) {
    const std::vector<MetricColumn> present = presentColumns(decls, runs);
    std::vector<MetricColumn> ordered;
    for (std::string_view name : kFormat1MetricColumns) {
        if (const MetricColumn* column = findColumn(present, name)) ordered.push_back(*column);
    }
    for (const MetricColumn& column : present) {
        const bool format1 = std::find(kFormat1MetricColumns.begin(), kFormat1MetricColumns.end(),
                                       column.name) != kFormat1MetricColumns.end();
        if (!format1) ordered.push_back(column);
    }
    return ordered;
}

std::string textAtPath(const Json& j, std::string_view path) {
    const Json* node = &j;
    while (node) {
        const size_t dot = path.find('.');
        node = findAt(*node, {path.substr(0, dot)});
        if (dot == std::string_view::npos) break;
        path.remove_prefix(dot + 1);
    }
    return node ? jsonText(*node) : std::string();
}

void appendRow(std::string& out, const std::vector<std::string>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) {
        if (i > 0) out += ',';
        out += csvField(fields[i]);
    }
    out += "\r\n";
}

// The run's value of a parameter: its swept value, else the value it ran with (a default), so a
// column reads the same for runs of one technique whether or not their entry sweeps it.
std::string parameterValue(const Json& run, const std::string& name) {
    for (const char* key : {"swept", "params"}) {
        const Json* object = findAt(run, {key});
        if (object && object->is_object() && object->contains(name)) {
            return jsonText((*object)[name]);
        }
    }
    return "";
}

}  // namespace

std::string csvField(std::string_view text) {
    if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

std::string resultsCsv(const ReportIndex& index, const std::vector<MetricDecl>& decls) {
    const std::vector<MetricColumn> metrics = csvMetricColumns(decls, index.runs);
    std::string out;
    std::vector<std::string> fields;
    for (const Column& column : kLeadingColumns) fields.emplace_back(column.header);
    for (const MetricColumn& column : metrics) fields.push_back(column.name);
    for (const Column& column : kTrailingColumns) fields.emplace_back(column.header);
    for (const std::string& name : index.sweptNames) fields.push_back(name);
    appendRow(out, fields);

    static const Json kNoView = Json::object();
    const auto fixed = [&](const Column& column, const Json& run, const Json* view) {
        return textAtPath(column.fromView ? (view ? *view : kNoView) : run, column.path);
    };
    for (const Json* run : index.runs) {
        const Json* view = index.view(textAt(*run, {"view"}));
        fields.clear();
        for (const Column& column : kLeadingColumns) fields.push_back(fixed(column, *run, view));
        // "failed" is only written when true
        if (fields[kFailedColumn].empty()) fields[kFailedColumn] = "false";
        for (const MetricColumn& column : metrics) {
            const Json* value = metricValue(*run, column);
            fields.push_back(value ? jsonText(*value) : std::string());
        }
        for (const Column& column : kTrailingColumns) fields.push_back(fixed(column, *run, view));
        for (const std::string& name : index.sweptNames) {
            fields.push_back(parameterValue(*run, name));
        }
        appendRow(out, fields);
    }
    return out;
}

namespace {

// "izb.grid" -> "izb_grid": a CSV column name.
std::string columnName(const std::string& param) {
    std::string out = param;
    std::replace(out.begin(), out.end(), '.', '_');
    return out;
}

}  // namespace

std::string studyCsv(const Study& study) {
    const shadow::StudyDecl& s = study.decl;
    std::vector<std::string> header = {
        "view_id", "samples_per_pixel", "baseline_id", "baseline_label", "id", "label"};
    for (const auto* names : {&s.held, &s.varied}) {
        for (const std::string& p : *names) header.push_back(columnName(p));
    }
    header.push_back("baseline_" + s.cut.counter);
    header.push_back(s.cut.counter);
    header.push_back(s.cut.label + "_cut");
    for (const shadow::StudyCounter& c : s.ratios) header.push_back(c.label + "_ratio");
    header.push_back("technique_ms_ratio");
    std::string out;
    appendRow(out, header);
    // Ratios to 10 digits (the page rounds to 2, scripts should not have to); counters, which
    // runs write as doubles ("1000000.0"), to every digit a double holds, so they read as counts.
    const auto number = [](const std::optional<double>& v, int digits = 10) {
        return v ? formatNumber(*v, digits) : std::string();
    };
    const auto cutCounter = [&](const Json& run) {
        return number(numberAt(run, {"counters", s.cut.counter}), 17);
    };
    for (const StudyGroup& group : study.groups) {
        const Json& base = *group.baseline;
        for (const StudyRow& row : group.rows) {
            const Json& run = *row.run;
            std::vector<std::string> fields = {
                textAt(*group.view, {"id"}), formatNumber(group.samplesPerPixel, 6),
                textAt(base, {"id"}),        textAt(base, {"label"}),
                textAt(run, {"id"}),         textAt(run, {"label"})};
            for (const auto* names : {&s.held, &s.varied}) {
                for (const std::string& p : *names) fields.push_back(textAt(run, {"params", p}));
            }
            fields.push_back(cutCounter(base));
            fields.push_back(cutCounter(run));
            fields.push_back(number(row.cut));
            for (const std::optional<double>& r : row.ratios) fields.push_back(number(r));
            fields.push_back(number(row.time));
            appendRow(out, fields);
        }
    }
    return out;
}

}  // namespace shadowlab::compare
