// `shadowlab compare` on views in motion (sweep "sequence", apps/compare/sequence_runner.h):
// every run of a sequence view carries error_sequence, still views do not, the IZB adds no
// flicker where the still test measures none, a hard shadow map on the grass under a turning
// sun does, and results.csv and the page have the per-sequence columns.

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/compare/compare_runner.h"
#include "browser_check.h"

namespace shadowlab::test {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

TEST(CompareSequence, RunsOfASequenceViewCarryTheirTemporalMetrics) {
    const fs::path dir = fs::temp_directory_path() / "shadowlab_compare_sequence";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path scenes = fs::path(SHADOWLAB_SOURCE_DIR) / "assets/scenes";
    nlohmann::json sweep = {
        {"sizes", {"96x54"}},
        {"frames", 1},
        {"warmup", 0},
        {"truth_rays", 4},
        {"scenes",
         {(scenes / "animated.json").string(),
          {{"path", (scenes / "grass.json").string()},
           {"sequence", {{"frames", 4}, {"fps", 30}, {"sun_degrees_per_second", 6}}}}}},
        {"configurations",
         {{{"name", "izb"}, {"technique", "izb"}},
          {{"name", "map"},
           {"technique", "shadowmap"},
           {"set", {{"filter", "hard"}, {"resolution", 512}}}}}}};
    std::ofstream(dir / "sweep.json") << sweep.dump(1);
    compare::CompareOptions o;
    o.sweepFile = dir / "sweep.json";
    o.out = dir / "report";
    const compare::CompareSummary summary = compare::runCompare(o);
    EXPECT_EQ(summary.failed, 0u);

    const nlohmann::json doc = nlohmann::json::parse(readText(o.out / "results.json"));
    ASSERT_EQ(doc["runs"].size(), 4u);
    EXPECT_FALSE(doc["views"][0].contains("sequence"));
    EXPECT_EQ(doc["views"][1]["sequence"]["frames"], 4);
    for (const nlohmann::json& run : doc["runs"]) {
        SCOPED_TRACE(run["label"].get<std::string>());
        const bool moving = run["view"] == "v1";
        ASSERT_EQ(run.contains("error_sequence"), moving);
        if (!moving) continue;
        const nlohmann::json& e = run["error_sequence"];
        EXPECT_EQ(e["time_ms"]["per_frame"].size(), 4u);
        EXPECT_GE(e["time_ms"]["p95"].get<double>(), e["time_ms"]["median"].get<double>());
        EXPECT_EQ(e["error_same"]["per_frame"].size(), 4u);
        const double excess = e["flicker"]["excess"].get<double>();
        // The IZB: 0 on the grass (tests/temporal/sequence_test.cpp); the map: 0.26 measured.
        if (run["configuration"] == "izb") {
            EXPECT_EQ(excess, 0.0);
        } else {
            EXPECT_GT(excess, 0.05);
        }
    }
    const std::string csv = readText(o.out / "results.csv");
    const std::string header = csv.substr(0, csv.find('\r'));
    for (const char* column : {"flicker_excess", "flicker_pixels", "frame_p95_ms", "frame_cv"})
        EXPECT_NE(header.find(column), std::string::npos) << column;
    EXPECT_NE(readText(o.out / "index.html").find("flicker excess"), std::string::npos);

    // The motion on disk: the truth's and every run's videos, the view's two grids and plots.
    EXPECT_TRUE(fs::is_regular_file(o.out / doc["views"][1]["videos"]["truth"].get<std::string>()));
    for (const nlohmann::json& run : doc["runs"]) {
        if (run["view"] != "v1") continue;
        EXPECT_EQ(run["error_sequence"]["error_truth"]["per_frame"].size(), 4u);
        for (const char* kind : {"lit", "error"})
            EXPECT_TRUE(fs::is_regular_file(o.out / run["videos"][kind].get<std::string>()));
        EXPECT_TRUE(fs::is_regular_file(o.out / run["images"]["flicker"].get<std::string>()));
    }
    for (const char* file :
         {"videos/v1_lit.webm", "videos/v1_error.webm", "plots/frame_time_v1.svg",
          "plots/frame_error_v1.svg", "plots/temporal_pareto_v1.svg"})
        EXPECT_TRUE(fs::is_regular_file(o.out / file)) << file;
    EXPECT_FALSE(fs::exists(o.out / "videos/v0_lit.webm"));  // a still view has none

    // And in a browser, offline: both grid videos load and play.
    if (!compare::browser::browserAvailable()) GTEST_FAIL() << "chromium is not installed.";
    const compare::browser::BrowserCheck check =
        compare::browser::checkReportInBrowser(o.out / "index.html", dir / "report_screenshot.png");
    EXPECT_TRUE(check.ok) << check.errors;
    EXPECT_EQ(check.videosTotal, 2);
    EXPECT_EQ(check.videosPlayed, 2);
}

}  // namespace
}  // namespace shadowlab::test
