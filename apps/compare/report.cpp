#include "apps/compare/report.h"

#include <stdexcept>

#include "apps/compare/gnuplot.h"
#include "apps/compare/metrics_decl.h"
#include "apps/compare/paper_figures.h"
#include "apps/compare/report_csv.h"
#include "apps/compare/report_data.h"
#include "apps/compare/report_html.h"
#include "apps/compare/report_motion.h"
#include "apps/compare/report_plots.h"
#include "apps/compare/studies.h"
#include "framework/metrics/atomic_file.h"

namespace shadowlab::compare {

namespace fs = std::filesystem;

void writeReport(const nlohmann::json& results, const fs::path& directory,
                 const ReportOptions& options) {
    std::error_code ec;
    if (!fs::is_directory(directory, ec)) {
        throw std::runtime_error("cannot write the report: folder '" + directory.string() +
                                 "' does not exist.");
    }
    const ReportIndex index = indexResults(results);
    const std::vector<ReportPlot> plots = reportPlots(index);

    // Plots first and the page last: a page on disk only ever refers to plots already drawn.
    const fs::path plotFolder = directory / "plots";
    fs::create_directories(plotFolder, ec);
    if (ec) {
        throw std::runtime_error("cannot write the report: cannot create folder '" +
                                 plotFolder.string() + "' (" + ec.message() + ").");
    }
    if (!plots.empty()) {
        const Gnuplot gnuplot;
        for (const ReportPlot& plot : plots)
            gnuplot.draw(plotFolder, plot.script, options.pngPlots);
    }
    // Videos before the page too: it embeds only the ones on disk.
    writeGridVideos(index, directory);
    metrics::writeTextFileAtomic(directory / "results.csv", resultsCsv(index));
    // Every declared study, header only when no run compares: a report made again into the same
    // folder must not keep an older report's rows.
    for (const Study& study : studies(index))
        metrics::writeTextFileAtomic(directory / (study.decl.name + ".csv"), studyCsv(study));
    // Beside results.csv: what each of its metric columns is (unit, direction, meaning).
    metrics::writeTextFileAtomic(directory / "metrics.json",
                                 metricsJson(metricDecls(), index.runs).dump(1) + "\n");
    writePaperFigures(index, plots, directory,
                      options.figures.empty() ? directory / "figures" : options.figures);
    metrics::writeTextFileAtomic(directory / "index.html", reportHtml(index, plots, directory));
}

}  // namespace shadowlab::compare
