#include "apps/compare/report_motion.h"

#include <algorithm>
#include <optional>

#include "apps/compare/gnuplot.h"
#include "apps/compare/video.h"

namespace shadowlab::compare {

namespace {

namespace fs = std::filesystem;

constexpr uint32_t kGridColumns = 4;
constexpr uint32_t kGridMaxWidth = 1920;  // a full-HD screen shows the whole grid

// One line per run: (frame, value of `field` per frame) from error_sequence.
std::vector<PlotSeries> perFrameSeries(const std::vector<const Json*>& runs,
                                       std::initializer_list<std::string_view> field) {
    std::vector<PlotSeries> series;
    for (const Json* run : runs) {
        const Json* values = findAt(*run, {"error_sequence"});
        for (std::string_view key : field) values = values ? findAt(*values, {key}) : nullptr;
        if (!values || !values->is_array()) continue;
        PlotSeries s{textAt(*run, {"label"}), {}};
        for (size_t i = 0; i < values->size(); ++i)
            if ((*values)[i].is_number())
                s.points.push_back({double(i), (*values)[i].get<double>()});
        if (!s.points.empty()) series.push_back(std::move(s));
    }
    return series;
}

std::string viewName(const Json& view) {
    return textAt(view, {"id"}) + ": " + textAt(view, {"scene"}) + " " + textAt(view, {"width"}) +
           "x" + textAt(view, {"height"});
}

ReportPlot framePlot(const Json& view, PlotScript script, PlotKind kind, std::string caption) {
    ReportPlot p;
    p.script = std::move(script);
    p.kind = kind;
    p.viewId = textAt(view, {"id"});
    p.caption = std::move(caption);
    return p;
}

// Excess flicker over p95 frame time, a point per run, numbered, with the Pareto front of the
// runs that are not debug runs (costPlot, as the error-time plots).
bool temporalPareto(const Json& view, const std::vector<const Json*>& runs, PlotNames& names,
                    ReportPlot& out) {
    std::vector<CostRun> points;
    for (const Json* run : runs) {
        const auto p95 = numberAt(*run, {"error_sequence", "time_ms", "p95"});
        const auto excess = numberAt(*run, {"error_sequence", "flicker", "excess"});
        if (!p95 || !excess || *p95 <= 0.0) continue;
        points.push_back({run, {*p95, *excess}, isDebugRun(*run)});
    }
    if (points.empty()) return false;
    out.script.name = names.unique("temporal_pareto_" + textAt(view, {"id"}));
    costPlot(points,
             {viewName(view) + ": flicker against p95 time",
              "technique GPU time, 95th percentile over the frames (ms)",
              "excess flicker (visibility per pixel and frame pair)", "p95_ms", "flicker_excess"},
             out.script);
    out.kind = PlotKind::TemporalPareto;
    out.viewId = textAt(view, {"id"});
    out.caption = viewName(view) +
                  ": per-pixel excess flicker over the sequence against the 95th-percentile "
                  "frame time; an exact technique sits on the x axis.";
    return true;
}

}  // namespace

std::vector<const Json*> sequenceRuns(const std::vector<const Json*>& runs) {
    std::vector<const Json*> out;
    for (const Json* run : runs)
        if (!runFailed(*run) && findAt(*run, {"error_sequence"})) out.push_back(run);
    return out;
}

std::vector<ReportPlot> sequencePlots(const ReportIndex& index, PlotNames& names) {
    std::vector<ReportPlot> plots;
    for (const Json* view : index.views) {
        const std::vector<const Json*> runs = sequenceRuns(index.runsOf(textAt(*view, {"id"})));
        if (runs.empty()) continue;
        const std::string id = textAt(*view, {"id"});
        const auto time = perFrameSeries(runs, {"time_ms", "per_frame"});
        if (!time.empty()) {
            plots.push_back(framePlot(
                *view,
                linePlot(names.unique("frame_time_" + id), viewName(*view) + ": time per frame",
                         "frame", "technique GPU time (ms)", time),
                PlotKind::FrameTime,
                viewName(*view) + ": technique time of every frame of the sequence, each timed "
                                  "once after frame 0's warm-up."));
        }
        const auto error = perFrameSeries(runs, {"error_truth", "per_frame"});
        if (!error.empty()) {
            plots.push_back(framePlot(
                *view,
                linePlot(names.unique("frame_error_" + id), viewName(*view) + ": error per frame",
                         "frame", "visibility MAE against the frame's truth", error),
                PlotKind::FrameError,
                viewName(*view) + ": visibility error of every frame against that frame's "
                                  "supersampled truth."));
        }
        ReportPlot pareto;
        if (temporalPareto(*view, runs, names, pareto)) plots.push_back(std::move(pareto));
    }
    return plots;
}

std::string gridVideoPath(const Json& view, const std::string& kind) {
    return "videos/" + safeFileName(textAt(view, {"id"})) + "_" + kind + ".webm";
}

void writeGridVideos(const ReportIndex& index, const fs::path& directory) {
    std::optional<Ffmpeg> ffmpeg;
    std::error_code ec;
    const auto present = [&](const std::string& path) {
        return !path.empty() && fs::is_regular_file(directory / path, ec);
    };
    for (const Json* view : index.views) {
        std::vector<GridTile> lit, error;
        const std::string truth = textAt(*view, {"videos", "truth"});
        if (present(truth)) lit.push_back({directory / truth, "truth (Embree, supersampled)"});
        for (const Json* run : sequenceRuns(index.runsOf(textAt(*view, {"id"})))) {
            const std::string label = textAt(*run, {"label"});
            if (const std::string p = textAt(*run, {"videos", "lit"}); present(p))
                lit.push_back({directory / p, label});
            if (const std::string p = textAt(*run, {"videos", "error"}); present(p))
                error.push_back({directory / p, label + " (error)"});
        }
        if (lit.empty() && error.empty()) continue;
        if (!ffmpeg) {
            fs::create_directories(directory / "videos", ec);
            ffmpeg.emplace();
        }
        if (!lit.empty())
            ffmpeg->grid(lit, kGridColumns, kGridMaxWidth, directory / gridVideoPath(*view, "lit"));
        if (!error.empty())
            ffmpeg->grid(error, kGridColumns, kGridMaxWidth,
                         directory / gridVideoPath(*view, "error"));
    }
}

}  // namespace shadowlab::compare
