#include "apps/compare/report.h"

#include <stdlib.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "csv_parse.h"
#include "framework/metrics/image_io.h"
#include "report_document.h"

namespace shadowlab::compare {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

using testing::contains;
using testing::readFile;

// The file an <img src> names: HTML entities, then percent-encoding undone.
std::string srcToPath(std::string src) {
    for (const auto& [entity, c] : {std::pair{"&amp;", "&"},
                                    {"&quot;", "\""},
                                    {"&#39;", "'"},
                                    {"&lt;", "<"},
                                    {"&gt;", ">"}}) {
        for (size_t at = src.find(entity); at != std::string::npos; at = src.find(entity, at)) {
            src.replace(at, std::string(entity).size(), c);
            ++at;
        }
    }
    std::string path;
    for (size_t i = 0; i < src.size(); ++i) {
        if (src[i] == '%' && i + 2 < src.size()) {
            path += char(std::stoi(src.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            path += src[i];
        }
    }
    return path;
}

std::vector<std::string> imageSources(const std::string& html) {
    std::vector<std::string> sources;
    const std::regex img("<img src=\"([^\"]*)\"");
    for (auto it = std::sregex_iterator(html.begin(), html.end(), img);
         it != std::sregex_iterator(); ++it) {
        sources.push_back((*it)[1]);
    }
    return sources;
}

std::set<std::string> filesUnder(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.is_regular_file()) names.insert(fs::relative(e.path(), dir).string());
    }
    return names;
}

// Sets PATH for the object's lifetime (to hide or fake gnuplot), restoring it even when a
// check throws.
class ScopedPath {
  public:
    explicit ScopedPath(const std::string& path) {
        const char* old = std::getenv("PATH");
        m_saved = old ? old : "";
        ::setenv("PATH", path.c_str(), 1);
    }
    ~ScopedPath() { ::setenv("PATH", m_saved.c_str(), 1); }

  private:
    std::string m_saved;
};

void writeWithImages(const nlohmann::json& results, const fs::path& dir,
                     const ReportOptions& options = {}) {
    testing::writeReferencedImages(results, dir);
    writeReport(results, dir, options);
}

const std::vector<std::string> kExpectedPlots = {"error_time_v0_truth_all_mae",
                                                 "error_time_v0_same_interior_wrong_fraction",
                                                 "error_time_v0_same_edge_wrong_fraction",
                                                 "passes_v0",
                                                 "error_time_v1_truth_all_mae",
                                                 "passes_v1",
                                                 "error_time_v2_truth_all_mae",
                                                 "passes_v2",
                                                 "scale_triangles",
                                                 "scale_pixels",
                                                 "scale_izb_grid",
                                                 "duality_v0_0"};

TEST(Report, WritesPageCsvAndEveryPlot) {
    TempDir dir;
    const nlohmann::json results = testing::syntheticResults(false);
    writeWithImages(results, dir.path());

    const std::string html = readFile(dir.path() / "index.html");
    ASSERT_FALSE(html.empty());
    EXPECT_TRUE(html.starts_with("<!DOCTYPE html>"));
    EXPECT_TRUE(contains(html, "</html>"));
    for (const auto& run : results["runs"]) {
        const std::string label = run["label"];
        if (label == testing::kMarkupLabel) continue;  // checked escaped below
        // Every label of this document escapes to itself except for quotes.
        std::string escaped = label;
        for (size_t at = escaped.find('"'); at != std::string::npos; at = escaped.find('"', at))
            escaped.replace(at, 1, "&quot;");
        for (size_t at = escaped.find('\''); at != std::string::npos; at = escaped.find('\'', at))
            escaped.replace(at, 1, "&#39;");
        EXPECT_TRUE(contains(html, escaped)) << label;
    }
    EXPECT_TRUE(contains(html,
                         "izb.grid=8192 exceeds the device&#39;s limit &lt;4096&gt; &amp; "
                         "cannot run."));
    EXPECT_TRUE(contains(html, "<h2>Failed runs</h2>"));

    // Every plot: data, script and a plausible, complete SVG.
    for (const std::string& name : kExpectedPlots) {
        const fs::path base = dir.path() / "plots" / name;
        EXPECT_TRUE(fs::is_regular_file(fs::path(base) += ".dat")) << name;
        EXPECT_TRUE(fs::is_regular_file(fs::path(base) += ".gp")) << name;
        // Vector output for a paper beside the page's SVG.
        EXPECT_TRUE(readFile(fs::path(base) += ".pdf").starts_with("%PDF")) << name;
        const std::string svg = readFile(fs::path(base) += ".svg");
        ASSERT_FALSE(svg.empty()) << name;
        EXPECT_TRUE(svg.starts_with("<?xml")) << name;
        EXPECT_TRUE(contains(svg, "<svg")) << name;
        EXPECT_TRUE(contains(svg, "</svg>")) << name;
        EXPECT_TRUE(contains(html, "src=\"plots/" + name + ".svg\"")) << name;
        EXPECT_FALSE(fs::exists(fs::path(base) += ".png")) << "PNGs only when asked: " << name;
    }
    // The front and the labels reach the drawing; the label's quotes, backslash and
    // underscore come through gnuplot unchanged (single-quoted literal, noenhanced).
    const std::string errorTime =
        readFile(dir.path() / "plots" / "error_time_v0_truth_all_mae.svg");
    EXPECT_TRUE(contains(errorTime, "Pareto front"));
    EXPECT_TRUE(contains(errorTime, testing::kCommaQuoteLabel));
    // gnuplot escapes '<' and '&' only ('>' is valid in XML text).
    EXPECT_TRUE(contains(errorTime, "cascades &lt;4> &amp; blend"));

    // Every image the page shows is there, and every referenced image is shown.
    const std::vector<std::string> sources = imageSources(html);
    EXPECT_GE(sources.size(), kExpectedPlots.size() + 2 * 4 + 5 * 6 + 3);
    for (const std::string& src : sources) {
        EXPECT_TRUE(fs::is_regular_file(dir.path() / srcToPath(src))) << src;
    }
    EXPECT_FALSE(contains(html, "image missing"));
    // Nothing outside the report directory: no URL scheme anywhere on the page.
    EXPECT_FALSE(contains(html, "http:"));
    EXPECT_FALSE(contains(html, "https:"));
    EXPECT_FALSE(contains(html, "//"));

    for (const std::string& file : filesUnder(dir.path())) {
        EXPECT_FALSE(file.ends_with(".tmp")) << file;
    }
}

TEST(Report, CsvHasOneQuotedRowPerRun) {
    TempDir dir;
    const nlohmann::json results = testing::syntheticResults(true);
    writeWithImages(results, dir.path());
    const std::string text = readFile(dir.path() / "results.csv");
    EXPECT_TRUE(contains(text, "\"sm \"\"pcf\"\", 3x3 it's \\ok_1\""));

    const auto rows = testing::parseCsv(text);
    ASSERT_EQ(rows.size(), results["runs"].size() + 1);
    const std::vector<std::string>& header = rows[0];
    const std::vector<std::string> fixed = {"id",
                                            "view_id",
                                            "scene",
                                            "view",
                                            "width",
                                            "height",
                                            "triangles",
                                            "configuration",
                                            "technique",
                                            "label",
                                            "failed",
                                            "error",
                                            "samples_per_pixel",
                                            "technique_ms",
                                            "technique_min_ms",
                                            "technique_max_ms",
                                            "frame_ms",
                                            "same_all_mae",
                                            "same_interior_wrong_fraction",
                                            "same_edge_wrong_fraction",
                                            "truth_all_mae",
                                            "truth_all_rmse",
                                            "truth_edge_mae",
                                            "truth_interior_mae",
                                            "same_interior_false_lit",
                                            "memory_bytes"};
    ASSERT_EQ(header.size(), fixed.size() + 2);  // + izb.grid, shadowmap.filter
    EXPECT_EQ(std::vector<std::string>(header.begin(), header.begin() + fixed.size()), fixed);
    EXPECT_EQ(header[fixed.size()], "izb.grid");
    EXPECT_EQ(header[fixed.size() + 1], "shadowmap.filter");

    const auto column = [&](const std::string& name) {
        return size_t(std::find(header.begin(), header.end(), name) - header.begin());
    };
    for (size_t r = 1; r < rows.size(); ++r) {
        const auto& run = results["runs"][r - 1];
        const auto& row = rows[r];
        ASSERT_EQ(row.size(), header.size()) << r;
        EXPECT_EQ(row[column("id")], run["id"]);
        EXPECT_EQ(row[column("label")], run["label"]);
        EXPECT_EQ(row[column("view_id")], run["view"]);
        const bool failed = run["failed"];
        EXPECT_EQ(row[column("failed")], failed ? "true" : "false");
        if (failed) {
            EXPECT_EQ(row[column("error")], testing::kFailedError);
            EXPECT_EQ(row[column("technique_ms")], "");
            EXPECT_EQ(row[column("truth_all_mae")], "");
        } else {
            EXPECT_EQ(std::stod(row[column("technique_ms")]),
                      run["timing"]["technique_ms"].get<double>());
            EXPECT_EQ(std::stod(row[column("truth_edge_mae")]),
                      run["error_truth"]["edge"]["mae"].get<double>());
            EXPECT_EQ(row[column("memory_bytes")], "3158073");
        }
        const auto swept = run["swept"];
        EXPECT_EQ(row[column("izb.grid")], swept.value("izb.grid", ""));
    }
    EXPECT_EQ(rows[1][column("scene")], "boxes");
    EXPECT_EQ(rows[1][column("width")], "64");
    EXPECT_EQ(rows[1][column("triangles")], "1200");
}

TEST(Report, IncompleteBannerExactlyWhenIncomplete) {
    for (const bool complete : {false, true}) {
        TempDir dir;
        writeWithImages(testing::syntheticResults(complete), dir.path());
        const std::string html = readFile(dir.path() / "index.html");
        EXPECT_EQ(contains(html, "INCOMPLETE"), !complete) << complete;
    }
}

// A counter named *_overflows above 0 marks its run incomplete in the results table; zero ones
// and other counters do not.
TEST(Report, OverflowCountersMarkTheRunIncomplete) {
    nlohmann::json results = testing::syntheticResults(true);
    nlohmann::json& runs = results["runs"];
    runs[1]["counters"]["insertion_overflows"] = 37;
    runs[2]["counters"]["insertion_overflows"] = 0;
    TempDir dir;
    writeWithImages(results, dir.path());
    const std::string html = readFile(dir.path() / "index.html");
    EXPECT_TRUE(contains(html, "incomplete: insertion_overflows = 37"));
    EXPECT_FALSE(contains(html, "incomplete: insertion_overflows = 0"));
    size_t marks = 0;
    for (size_t at = html.find("class=\"incomplete\""); at != std::string::npos;
         at = html.find("class=\"incomplete\"", at + 1))
        ++marks;
    EXPECT_EQ(marks, 1u);
}

TEST(Report, EscapesMarkupInLabelsAndHeader) {
    TempDir dir;
    writeWithImages(testing::syntheticResults(true), dir.path());
    const std::string html = readFile(dir.path() / "index.html");
    EXPECT_FALSE(contains(html, testing::kMarkupLabel));
    EXPECT_TRUE(contains(html, "cascades &lt;4&gt; &amp; blend"));
    EXPECT_FALSE(contains(html, "Test GPU <synthetic>"));
    EXPECT_TRUE(contains(html, "Test GPU &lt;synthetic&gt;"));
}

TEST(Report, PngPlotsOptionAddsAPngPerPlot) {
    TempDir dir;
    writeWithImages(testing::syntheticResults(true), dir.path(), {.pngPlots = true});
    for (const std::string& name : kExpectedPlots) {
        const fs::path png = dir.path() / "plots" / (name + ".png");
        ASSERT_TRUE(fs::is_regular_file(png)) << name;
        const metrics::ImageF image = metrics::readPng(png);
        EXPECT_EQ(image.width, 800u) << name;
        EXPECT_GE(image.height, 300u) << name;
    }
}

TEST(Report, ViewWithoutRunsSaysSo) {
    TempDir dir;
    writeWithImages(testing::syntheticResults(false), dir.path());
    const std::string html = readFile(dir.path() / "index.html");
    const size_t section = html.find("id=\"view-v3\"");
    ASSERT_NE(section, std::string::npos);
    EXPECT_TRUE(contains(html.substr(section), "no measured runs"));
    EXPECT_FALSE(fs::exists(dir.path() / "plots" / "error_time_v3_truth_all_mae.svg"));
}

TEST(Report, ScriptsRedrawTheirPlots) {
    TempDir dir;
    writeWithImages(testing::syntheticResults(true), dir.path());
    const fs::path plots = dir.path() / "plots";
    fs::remove(plots / "error_time_v0_truth_all_mae.svg");
    const std::string command =
        "cd '" + plots.string() + "' && gnuplot error_time_v0_truth_all_mae.gp 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_TRUE(contains(readFile(plots / "error_time_v0_truth_all_mae.svg"), "</svg>"));
}

TEST(Report, PartialAndDegenerateDocuments) {
    // Nothing at all, no runs, only failures, one run with missing and null numbers: each
    // gives a page and a CSV, and never a plot without data.
    nlohmann::json base = testing::syntheticResults(false);
    nlohmann::json onlyFailed = base;
    onlyFailed["runs"] = nlohmann::json::array({base["runs"][5]});
    nlohmann::json single = base;
    single["runs"] = nlohmann::json::array({base["runs"][1]});
    single["runs"][0]["error_truth"]["all"]["mae"] = nullptr;  // NaN written by a JSON library
    single["runs"][0]["timing"].erase("technique_min_ms");
    single["runs"][0]["timing"]["passes"][1]["median_ms"] = "n/a";
    nlohmann::json noRuns = base;
    noRuns.erase("runs");
    nlohmann::json zero = base;
    zero["runs"] = nlohmann::json::array({base["runs"][0]});  // one run, MAE 0

    for (const nlohmann::json& doc : {nlohmann::json::object(), noRuns, onlyFailed, single, zero}) {
        TempDir dir;
        writeWithImages(doc, dir.path());
        const std::string html = readFile(dir.path() / "index.html");
        EXPECT_TRUE(contains(html, "</html>"));
        EXPECT_TRUE(fs::is_regular_file(dir.path() / "results.csv"));
        for (const std::string& src : imageSources(html)) {
            EXPECT_TRUE(fs::is_regular_file(dir.path() / srcToPath(src))) << src;
        }
    }
    {
        TempDir dir;
        writeWithImages(single, dir.path());
        // The run has no MAE: no point to draw, but its passes are still plotted.
        EXPECT_FALSE(fs::exists(dir.path() / "plots" / "error_time_v0_truth_all_mae.svg"));
        EXPECT_TRUE(fs::exists(dir.path() / "plots" / "passes_v0.svg"));
        EXPECT_FALSE(fs::exists(dir.path() / "plots" / "scale_izb_grid.svg"));
    }
    {
        TempDir dir;
        writeWithImages(zero, dir.path());
        EXPECT_TRUE(fs::exists(dir.path() / "plots" / "error_time_v0_truth_all_mae.svg"));
    }
}

TEST(Report, MissingImagesAreNamedNotBroken) {
    TempDir dir;
    writeReport(testing::syntheticResults(true), dir.path());  // no images written
    const std::string html = readFile(dir.path() / "index.html");
    EXPECT_TRUE(contains(html, "image missing: images/v0_lit.png"));
    for (const std::string& src : imageSources(html)) {
        EXPECT_TRUE(src.starts_with("plots/")) << src;
    }
}

TEST(Report, UnsafeNamesGiveSafeDistinctPlotFiles) {
    nlohmann::json results = testing::syntheticResults(true);
    results["views"][0]["id"] = "../v 0";
    results["views"][1]["id"] = "../v_0";  // sanitises to the same name
    for (auto& run : results["runs"]) {
        if (run["view"] == "v0") run["view"] = "../v 0";
        if (run["view"] == "v1") run["view"] = "../v_0";
    }
    // Line breaks in names must not end gnuplot literals or data-file comments.
    results["runs"][1]["configuration"] = "izb\nsecond line";
    results["runs"][1]["label"] = "izb\r\nlabel";
    results["runs"][1]["timing"]["passes"][0]["name"] = "izb.cull\nx";
    TempDir dir;
    writeWithImages(results, dir.path());
    const auto files = filesUnder(dir.path() / "plots");
    EXPECT_TRUE(files.count("error_time____v_0_truth_all_mae.svg"));
    EXPECT_TRUE(files.count("error_time____v_0_truth_all_mae_2.svg"));
    for (const std::string& f : files) {
        EXPECT_TRUE(std::regex_match(f, std::regex("[A-Za-z0-9_-]+\\.(svg|pdf|gp|dat)"))) << f;
    }
}

TEST(Report, MissingGnuplotIsOneClearSentence) {
    TempDir dir;
    try {
        const ScopedPath noGnuplot(dir.path().string());
        writeWithImages(testing::syntheticResults(true), dir.path());
        ADD_FAILURE() << "expected an exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(),
                     "cannot draw the report's plots: gnuplot was not found (install "
                     "gnuplot-nox).");
    }
    EXPECT_FALSE(fs::exists(dir.path() / "index.html"));
}

TEST(Report, GnuplotFailureQuotesItsMessagesAndLeavesNoTemporaries) {
    TempDir dir;
    const fs::path bin = dir.path() / "bin";
    fs::create_directories(bin);
    {
        std::ofstream fake(bin / "gnuplot");
        fake << "#!/bin/sh\necho 'line 12: undefined variable: boom' >&2\nexit 1\n";
    }
    fs::permissions(bin / "gnuplot", fs::perms::owner_all);
    const fs::path report = dir.path() / "report";
    fs::create_directories(report);
    try {
        const ScopedPath fakeGnuplot(bin.string());
        writeWithImages(testing::syntheticResults(true), report);
        ADD_FAILURE() << "expected an exception";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_TRUE(contains(message, "error_time_v0_same_interior_wrong_fraction.svg")) << message;
        EXPECT_TRUE(contains(message, "gnuplot failed (exit status 1)")) << message;
        EXPECT_TRUE(contains(message, "undefined variable: boom")) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        EXPECT_EQ(message.back(), '.') << message;
    }
    EXPECT_FALSE(fs::exists(report / "index.html"));
    for (const std::string& file : filesUnder(report)) {
        EXPECT_FALSE(file.ends_with(".tmp")) << file;
        EXPECT_FALSE(file.ends_with(".svg")) << file;
    }
}

TEST(Report, MissingFolderThrows) {
    TempDir dir;
    EXPECT_THROW(writeReport(testing::syntheticResults(true), dir.path() / "nope"),
                 std::runtime_error);
}

// A sweep over a non-numeric parameter (the IZB's fitting mode) gets a time plot with one tick
// per value, in the order the runs give them.
TEST(Report, CategoricalSweepGetsATickPerValue) {
    TempDir dir;
    nlohmann::json results = testing::syntheticResults(true);
    results["runs"] = nlohmann::json::array();
    const char* fits[] = {"scene", "samples", "cascades"};
    for (int i = 0; i < 3; ++i) {
        nlohmann::json r = testing::detail::run(
            "r000" + std::to_string(i) + "-fit", "v0", "izb-fit", "izb",
            std::string("izb-fit fit=") + fits[i], {{"izb.fit", fits[i]}}, 10.0 + i, 0.01, 1.0);
        r["index"] = i;
        results["runs"].push_back(r);
    }
    writeWithImages(results, dir.path());
    const std::string script = readFile(dir.path() / "plots" / "scale_izb_fit.gp");
    ASSERT_FALSE(script.empty());
    EXPECT_TRUE(contains(script, "set xtics ('scene' 0, 'samples' 1, 'cascades' 2)")) << script;
    EXPECT_TRUE(contains(readFile(dir.path() / "plots" / "scale_izb_fit.svg"), "</svg>"));
    EXPECT_TRUE(contains(readFile(dir.path() / "index.html"), "plots/scale_izb_fit.svg"));
}

}  // namespace
}  // namespace shadowlab::compare
