#include "apps/compare/gnuplot.h"

#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "apps/compare/process.h"
#include "framework/metrics/atomic_file.h"

namespace shadowlab::compare {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMissingGnuplot =
    "cannot draw the report's plots: gnuplot was not found (install gnuplot-nox).";

// Every figure's common style: an open frame (left and bottom axes only), ticks outside, a
// light grid behind the data, no sub- and superscripts in labels.
constexpr const char* kPaperStyle =
    "set border 3 lw 0.8 lc rgb '#303030'\n"
    "set tics out nomirror scale 0.6\n"
    "set grid back lw 0.5 lc rgb '#e2e2e2' dt solid\n"
    "unset grid\n";

std::string formatInches(int pixels) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", double(pixels) / 96.0);
    return text;
}
}  // namespace

std::string gnuplotString(std::string_view text) {
    std::string out = "'";
    for (char c : text) {
        if (c == '\'') {
            out += "''";
        } else if (c == '\n' || c == '\r') {
            out += ' ';
        } else {
            out += c;
        }
    }
    out += '\'';
    return out;
}

std::string safeFileName(std::string_view text) {
    std::string out;
    for (unsigned char c : text) {
        const bool safe = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                          (c >= '0' && c <= '9') || c == '_' || c == '-';
        out += safe ? char(c) : '_';
    }
    return out.empty() ? "_" : out;
}

std::string PlotNames::unique(std::string_view base) {
    const std::string safe = safeFileName(base);
    std::string name = safe;
    for (int k = 2; !m_used.insert(name).second; ++k) name = safe + "_" + std::to_string(k);
    return name;
}

std::string gnuplotScriptText(const PlotScript& plot) {
    const int pngHeight =
        int(std::lround(double(kPngWidth) * plot.height / std::max(plot.width, 1)));
    std::string s;
    s +=
        "# " + plot.name + ": drawn by shadowlab's comparison report from " + plot.name + ".dat.\n";
    s += "# Redraw: cd plots && gnuplot " + plot.name + ".gp (add -e \"png_output='" + plot.name +
         ".png'\" for a PNG too).\n";
    s += "if (!exists(\"svg_output\")) svg_output = " + gnuplotString(plot.name + ".svg") + "\n";
    s += "if (!exists(\"png_output\")) png_output = ''\n";
    s += "if (!exists(\"pdf_output\")) pdf_output = " + gnuplotString(plot.name + ".pdf") + "\n";
    s += "set encoding utf8\n";
    s += "set terminal svg size " + std::to_string(plot.width) + "," + std::to_string(plot.height) +
         " fixed font 'sans,10' noenhanced background rgb 'white'\n";
    s += "set output svg_output\n";
    s += kPaperStyle;
    s += plot.settings;
    s += plot.plot + "\n";
    const std::string again = plot.multiplot ? plot.settings + plot.plot + "\n" : "replot\n";
    // The same figure as PDF for a paper: the SVG's size at 96 pixels per inch.
    s += "if (pdf_output ne '') {\n";
    s += "    set terminal pdfcairo size " + formatInches(plot.width) + "in," +
         formatInches(plot.height) + "in font 'sans,7.5' noenhanced\n";
    s += "    set output pdf_output\n";
    s += again;
    s += "}\n";
    s += "if (png_output ne '') {\n";
    s += "    set terminal pngcairo size " + std::to_string(kPngWidth) + "," +
         std::to_string(pngHeight) + " font 'sans,10' noenhanced background rgb 'white'\n";
    s += "    set output png_output\n";
    s += again;
    s += "}\n";
    s += "unset output\n";
    return s;
}

Gnuplot::Gnuplot() : m_executable(findOnPath("gnuplot")) {
    if (m_executable.empty()) throw std::runtime_error(kMissingGnuplot);
}

void Gnuplot::draw(const fs::path& folder, const PlotScript& plot, bool png) const {
    metrics::writeTextFileAtomic(folder / (plot.name + ".dat"), plot.data);
    metrics::writeTextFileAtomic(folder / (plot.name + ".gp"), gnuplotScriptText(plot));

    const fs::path svg = folder / (plot.name + ".svg");
    const fs::path pngPath = folder / (plot.name + ".png");
    const fs::path pdfPath = folder / (plot.name + ".pdf");
    const fs::path svgTemp = metrics::atomicTempPath(svg);
    const fs::path pngTemp = metrics::atomicTempPath(pngPath);
    const fs::path pdfTemp = metrics::atomicTempPath(pdfPath);
    std::error_code ec;
    fs::remove(svgTemp, ec);
    fs::remove(pngTemp, ec);
    fs::remove(pdfTemp, ec);

    const std::string outputs =
        "svg_output=" + gnuplotString(svgTemp.filename().string()) +
        "; png_output=" + gnuplotString(png ? pngTemp.filename().string() : std::string()) +
        "; pdf_output=" + gnuplotString(pdfTemp.filename().string());
    const ProcessResult run =
        runIn(folder, m_executable, {"gnuplot", "-e", outputs, plot.name + ".gp"}, "gnuplot");
    if (run.execErrno == ENOENT) throw std::runtime_error(kMissingGnuplot);
    const auto fail = [&](const std::string& why) {
        fs::remove(svgTemp, ec);
        fs::remove(pngTemp, ec);
        fs::remove(pdfTemp, ec);
        throw std::runtime_error("cannot draw plot '" + svg.string() + "': " + why + ".");
    };
    if (run.execErrno < 0) {
        fail("gnuplot could not enter folder '" + folder.string() + "' (" +
             std::strerror(-run.execErrno) + ")");
    }
    if (run.execErrno > 0) {
        fail("gnuplot could not be started (" + std::string(std::strerror(run.execErrno)) + ")");
    }
    if (!WIFEXITED(run.status) || WEXITSTATUS(run.status) != 0) {
        fail("gnuplot failed (" + describeStatus(run.status) + "): " + messageClause(run.output));
    }
    if (!nonEmptyFile(svgTemp) || !nonEmptyFile(pdfTemp) || (png && !nonEmptyFile(pngTemp))) {
        fail("gnuplot wrote no image: " + messageClause(run.output));
    }
    // gnuplot already wrote the temporary names, so publishing is writeFileAtomic's flush and
    // rename with nothing left to write.
    const auto alreadyWritten = [](const fs::path&) {};
    metrics::writeFileAtomic(svg, "plot", alreadyWritten);
    metrics::writeFileAtomic(pdfPath, "plot", alreadyWritten);
    if (png) metrics::writeFileAtomic(pngPath, "plot", alreadyWritten);
}

}  // namespace shadowlab::compare
