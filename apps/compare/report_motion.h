#pragma once
// The report's views in motion (a sweep "sequence", results.h's "error_sequence"): per view
// the technique time and the error of every frame, the temporal Pareto plot (excess flicker
// against p95 frame time), the side-by-side grid videos composed from the runs' own videos,
// and the section of the page that shows them (report_html_motion.cpp).

#include <filesystem>
#include <string>
#include <vector>

#include "apps/compare/report_data.h"
#include "apps/compare/report_plots.h"

namespace shadowlab::compare {

// Per view with sequence runs: frame_time_<view> (ms per frame, a line per run),
// frame_error_<view> (MAE against each frame's truth, a line per run) and
// temporal_pareto_<view> (excess flicker over p95 ms, with its Pareto front).
std::vector<ReportPlot> sequencePlots(const ReportIndex& index, PlotNames& names);

// The grid videos of a view, relative to the report directory: "lit" (the truth, then every
// successful run) and "error" (every successful run's signed error against the truth).
std::string gridVideoPath(const Json& view, const std::string& kind);

// Encodes every view's grid videos (video.h; four tiles per row, at most 1920 pixels wide) from
// the run and truth videos present in `directory`; a view without them gets none. Throws one
// sentence when ffmpeg is needed and missing or fails.
void writeGridVideos(const ReportIndex& index, const std::filesystem::path& directory);

// The view's "Motion" part: the sequence, its grid videos, a table of the per-sequence numbers
// per run and the three plots; "" for a view without sequence runs.
std::string motionSectionHtml(const ReportIndex& index, const Json& view,
                              const std::vector<ReportPlot>& plots,
                              const std::filesystem::path& directory);

// The successful runs of `runs` that played a sequence, in document order.
std::vector<const Json*> sequenceRuns(const std::vector<const Json*>& runs);

}  // namespace shadowlab::compare
