#pragma once
// The report of a comparison run, made from results.json alone (results.h): index.html (opens
// offline: no network, no scripts from elsewhere; images and plots beside it), results.csv (one
// row per run), one <study>.csv per study the techniques declared (studies.h: the IZB's
// layer_reduction.csv) and plots/*.svg drawn by gnuplot (Debian's gnuplot-nox), with the gnuplot
// scripts and data files beside them so a plot can be redrawn or restyled, and metrics.json (the
// metric columns' units, direction and meaning: metricsJson, metrics_decl.h).

#include <filesystem>

#include <nlohmann/json.hpp>

namespace shadowlab::compare {

struct ReportOptions {
    bool pngPlots = false;  // also draw every plot as a small PNG (for docs/)
    // Where the paper figures go (paper_figures.h); empty: <directory>/figures.
    std::filesystem::path figures;
};

// Writes index.html, results.csv, the studies' CSVs, metrics.json and plots/ into `directory`
// (which holds results.json's images). Every file is written atomically. Partial documents
// (complete = false, failed runs, views without runs) give a partial report that says so. Throws
// std::runtime_error with one sentence when gnuplot cannot be run or a file cannot be written.
void writeReport(const nlohmann::json& results, const std::filesystem::path& directory,
                 const ReportOptions& options = {});

}  // namespace shadowlab::compare
