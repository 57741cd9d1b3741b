#pragma once
// Drawing plots with gnuplot (Debian's gnuplot-nox): the script and data files are kept beside
// the SVG, so `cd plots && gnuplot NAME.gp` redraws a plot exactly as the report did.

#include <filesystem>
#include <set>
#include <string>
#include <string_view>

namespace shadowlab::compare {

inline constexpr int kPngWidth = 800;
inline constexpr int kPngHeight = 500;

// A gnuplot single-quoted string literal: gnuplot processes no backslash escapes in those and
// only needs the quote doubled, so any text (backslashes, double quotes, UTF-8) survives exactly.
// Line breaks become spaces (a literal cannot span lines). Scripts also set `noenhanced` so that
// '_' and '^' are not read as sub- and superscripts.
std::string gnuplotString(std::string_view text);

// [A-Za-z0-9_-] only: every other byte becomes '_'; an empty name becomes "_".
std::string safeFileName(std::string_view text);

// Hands out distinct safe names: a second "a.b" or "a_b" becomes "a_b_2" and so on.
class PlotNames {
  public:
    std::string unique(std::string_view base);

  private:
    std::set<std::string> m_used;
};

// One plot: the body of its gnuplot script (settings and one `plot` command reading NAME.dat)
// and its data.
struct PlotScript {
    std::string name;  // safe file name, no extension
    int width = 800;   // SVG size in pixels
    int height = 500;
    std::string settings;  // `set ...` lines
    std::string plot;      // the `plot ...` command
    std::string data;      // NAME.dat
    // `plot` is a whole multiplot block (set multiplot ... unset multiplot), which gnuplot
    // cannot replot: the script then repeats settings and plot for each terminal.
    bool multiplot = false;
};

// The complete script for `plot`: output names overridable from the command line
// (svg_output, png_output), the SVG terminal, the settings and plot, then the PNG when asked.
std::string gnuplotScriptText(const PlotScript& plot);

class Gnuplot {
  public:
    // Finds gnuplot on PATH; throws std::runtime_error "cannot draw the report's plots: gnuplot
    // was not found (install gnuplot-nox)." when there is none.
    Gnuplot();

    // Writes NAME.dat and NAME.gp into `folder` and draws NAME.svg (and NAME.png) there. Each
    // file appears atomically: gnuplot writes the temporary names that writeFileAtomic renames.
    // Throws std::runtime_error naming the plot and quoting gnuplot's messages when it fails.
    void draw(const std::filesystem::path& folder, const PlotScript& plot, bool png) const;

  private:
    std::filesystem::path m_executable;
};

}  // namespace shadowlab::compare
