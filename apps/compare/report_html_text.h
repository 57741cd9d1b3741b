#pragma once
// Small pieces of the report page: escaping, relative URLs, figures for images and plots.

#include <filesystem>
#include <string>
#include <string_view>

#include "apps/compare/report_plots.h"

namespace shadowlab::compare {

// Text for HTML content and attribute values: & < > " ' as entities.
std::string htmlEscape(std::string_view text);

// A relative path (as results.json stores it) as a URL path: '/' kept, unreserved characters
// kept, every other byte percent-encoded, so "a b#1.png" cannot turn into a fragment.
std::string urlPath(std::string_view relativePath);

// A figure for an image of the report directory: a thumbnail linking to the full image, or a
// "missing" note when the file is not there (a partial or moved report shows what is lacking
// instead of a broken image).
std::string imageFigure(const std::filesystem::path& directory, const std::string& relativePath,
                        const std::string& caption, const std::string& cssClass = "thumb");

// A figure for a drawn plot: plots/NAME.svg with its caption as alt text.
std::string plotFigure(const ReportPlot& plot);

}  // namespace shadowlab::compare
