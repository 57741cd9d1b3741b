#include "apps/compare/report_csv.h"

#include <array>

#include "apps/compare/layer_reduction.h"

namespace shadowlab::compare {

namespace {

// Where each fixed column's value comes from: the view (scene facts) or the run, by JSON path.
struct Column {
    const char* header;
    bool fromView;
    std::string_view path;  // object keys joined by '.' (no key of the schema has a dot)
};

const std::array<Column, 25> kCsvColumns = {{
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
    {"same_all_mae", false, "error_same.all.mae"},
    {"same_interior_wrong_fraction", false, "error_same.interior.wrong_fraction"},
    {"same_edge_wrong_fraction", false, "error_same.edge.wrong_fraction"},
    {"truth_all_mae", false, "error_truth.all.mae"},
    {"truth_all_rmse", false, "error_truth.all.rmse"},
    {"truth_edge_mae", false, "error_truth.edge.mae"},
    {"truth_interior_mae", false, "error_truth.interior.mae"},
    {"memory_bytes", false, "memory_bytes"},
}};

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

std::string resultsCsv(const ReportIndex& index) {
    std::string out;
    std::vector<std::string> fields;
    for (const Column& column : kCsvColumns) fields.emplace_back(column.header);
    for (const std::string& name : index.sweptNames) fields.push_back(name);
    appendRow(out, fields);

    static const Json kNoView = Json::object();
    for (const Json* run : index.runs) {
        const Json* view = index.view(textAt(*run, {"view"}));
        fields.clear();
        for (const Column& column : kCsvColumns) {
            const Json& source = column.fromView ? (view ? *view : kNoView) : *run;
            fields.push_back(textAtPath(source, column.path));
        }
        if (fields[10].empty()) fields[10] = "false";  // "failed" is only written when true
        for (const std::string& name : index.sweptNames) {
            fields.push_back(parameterValue(*run, name));
        }
        appendRow(out, fields);
    }
    return out;
}

std::string layerReductionCsv(const ReportIndex& index) {
    std::string out;
    appendRow(out, {"view_id", "samples_per_pixel", "baseline_id", "baseline_label", "id", "label",
                    "izb_grid", "izb_fit", "izb_cascades", "izb_hotspot", "baseline_simt_steps_w32",
                    "simt_steps_w32", "warp_steps_cut", "triangles_ratio", "fragments_ratio",
                    "technique_ms_ratio"});
    // Ratios to 10 digits (the page rounds to 2, scripts should not have to); counters, which
    // runs write as doubles ("1000000.0"), to every digit a double holds, so they read as counts.
    const auto number = [](const std::optional<double>& v, int digits = 10) {
        return v ? formatNumber(*v, digits) : std::string();
    };
    const auto steps = [&](const Json& run) {
        return number(numberAt(run, {"counters", "simt_steps_w32"}), 17);
    };
    for (const LayerReduction& group : layerReductions(index)) {
        const Json& base = *group.baseline;
        for (const LayerReductionRow& row : group.rows) {
            const Json& run = *row.run;
            appendRow(out,
                      {textAt(*group.view, {"id"}), formatNumber(group.samplesPerPixel, 6),
                       textAt(base, {"id"}), textAt(base, {"label"}), textAt(run, {"id"}),
                       textAt(run, {"label"}), textAt(run, {"params", "izb.grid"}),
                       textAt(run, {"params", "izb.fit"}), textAt(run, {"params", "izb.cascades"}),
                       textAt(run, {"params", "izb.hotspot"}), steps(base), steps(run),
                       number(row.stepsCut), number(row.triangles), number(row.fragments),
                       number(row.time)});
        }
    }
    return out;
}

}  // namespace shadowlab::compare
