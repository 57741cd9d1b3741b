#pragma once
// The "paper figures" of a report: the few figures a paper on hard shadows needs, each drawn as
// SVG and PDF with its gnuplot script, its data and its caption text (NAME.txt), listed in an
// index.html and a figures.json beside them. Every report writes them into <report>/figures/
// (`shadowlab compare --figures DIR` puts them in DIR instead):
//   - error against time on the main views (the still views), by the shadow-only MAE and by
//     the same-samples wrong fraction of interior pixels;
//   - the duality plots (IZB list length against texel density) of the main views;
//   - the temporal Pareto plots, when the report has views in motion;
//   - per main view an image grid: the truth and, per technique family, its run with the least
//     shadow-only MAE at 1 and at 32 spp; lit image and 3x insets (lit, visibility, signed
//     error) of one window for every row.

#include <filesystem>
#include <string>
#include <vector>

#include "apps/compare/report_data.h"
#include "apps/compare/report_plots.h"

namespace shadowlab::compare {

struct PaperFigure {
    PlotScript script;
    std::string caption;
};

// The figures of `index` (plots: reportPlots(index), for the duality and temporal plots);
// image grids read the run images from `reportDir` and write their crops under
// `outDir`/images. No figure for what the report lacks (no duality entries, no sequences).
std::vector<PaperFigure> paperFigures(const ReportIndex& index,
                                      const std::vector<ReportPlot>& plots,
                                      const std::filesystem::path& reportDir,
                                      const std::filesystem::path& outDir);

// Draws them into `outDir` (created) with NAME.txt captions, index.html and figures.json
// ({"figures": [{"name", "caption", "files": [...]}]}). Throws std::runtime_error with one
// sentence when the folder cannot be made or gnuplot fails.
void writePaperFigures(const ReportIndex& index, const std::vector<ReportPlot>& plots,
                       const std::filesystem::path& reportDir, const std::filesystem::path& outDir);

}  // namespace shadowlab::compare
