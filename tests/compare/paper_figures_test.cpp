// The paper figures every report writes (paper_figures.h): each figure as SVG and PDF with its
// script, data and caption, an index page, figures.json and the fronts' exactness checks.
#include "apps/compare/paper_figures.h"

#include <gtest/gtest.h>

#include "apps/compare/report.h"
#include "report_document.h"

namespace shadowlab::compare {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::readFile;

// The synthetic document with a shadow-only MAE (its truth MAE again) and an IZB at 32 spp on
// v0 (exact, and faster than the exact reference run at 9 ms), so the figures by that metric
// and the image grid have rows.
nlohmann::json withShadowTruth() {
    nlohmann::json results = testing::syntheticResults(true);
    nlohmann::json izb32 = testing::detail::run("r0099-izb32", "v0", "izb32", "izb", "izb32",
                                                nlohmann::json::object(), 8.0, 0.0, 1.0);
    izb32["samples_per_pixel"] = 32;
    results["runs"].push_back(izb32);
    for (nlohmann::json& run : results["runs"])
        if (run.contains("error_truth")) run["error_shadow"] = run["error_truth"];
    return results;
}

TEST(PaperFigures, EveryFigureWithItsFilesAndCaption) {
    testing::TempDir dir;
    const nlohmann::json results = withShadowTruth();
    testing::writeReferencedImages(results, dir.path());
    const fs::path figures = dir.path() / "paper";
    writeReport(results, dir.path(), {.figures = figures});
    EXPECT_FALSE(fs::exists(dir.path() / "figures"));  // --figures DIR replaces the default
    EXPECT_FALSE(contains(readFile(dir.path() / "index.html"), "figures/index.html"));
    const nlohmann::json list = nlohmann::json::parse(readFile(figures / "figures.json"));
    std::vector<std::string> names;
    for (const auto& f : list["figures"]) {
        const std::string name = f["name"];
        names.push_back(name);
        EXPECT_TRUE(readFile(figures / (name + ".pdf")).starts_with("%PDF")) << name;
        EXPECT_TRUE(contains(readFile(figures / (name + ".svg")), "</svg>")) << name;
        EXPECT_TRUE(fs::is_regular_file(figures / (name + ".gp"))) << name;
        EXPECT_TRUE(fs::is_regular_file(figures / (name + ".dat"))) << name;
        EXPECT_EQ(readFile(figures / (name + ".txt")), f["caption"].get<std::string>() + "\n");
    }
    // Still views v0..v2 by the two paper metrics, v0's duality plot, v0's image grid (the
    // only view with more than one technique family), in that order.
    const std::vector<std::string> expected = {"error_time_v0_shadow_all_mae",
                                               "error_time_v0_same_interior_wrong_fraction",
                                               "error_time_v1_shadow_all_mae",
                                               "error_time_v1_same_interior_wrong_fraction",
                                               "error_time_v2_shadow_all_mae",
                                               "error_time_v2_same_interior_wrong_fraction",
                                               "duality_v0_0",
                                               "image_grid_v0",
                                               "image_grid_v1",
                                               "image_grid_v2"};
    EXPECT_EQ(names, expected);
    // The grid: truth, then per family and spp its best run (izb 1 spp, izb 32, shadowmap,
    // cascades; the reference is a family of its own), insets cropped from the run images.
    const std::string grid = readFile(figures / "image_grid_v0.gp");
    EXPECT_TRUE(contains(grid, "'truth (Embree)'"));
    EXPECT_TRUE(contains(grid, "'izb32'"));
    EXPECT_TRUE(contains(grid, "set multiplot"));
    EXPECT_TRUE(fs::is_regular_file(figures / "images" / "image_grid_v0_truth_1.png"));
    const std::string html = readFile(figures / "index.html");
    EXPECT_TRUE(contains(html, "src=\"image_grid_v0.svg\""));
    EXPECT_TRUE(contains(html, "Pareto fronts and exactness"));
    // The checks: v0's fronts by the same samples and by the shadow-only truth.
    // In the default folder, the page links them.
    testing::TempDir plain;
    testing::writeReferencedImages(results, plain.path());
    writeReport(results, plain.path());
    EXPECT_TRUE(contains(readFile(plain.path() / "index.html"), "href=\"figures/index.html\""));
    bool sawShadow = false;
    for (const auto& c : list["checks"]) {
        if (c["view"] == "v0" && c["metric"] == "shadow_all_mae") {
            sawShadow = true;
            EXPECT_TRUE(c["holds"].get<bool>()) << c.dump();
        }
    }
    EXPECT_TRUE(sawShadow);
}

}  // namespace
}  // namespace shadowlab::compare
