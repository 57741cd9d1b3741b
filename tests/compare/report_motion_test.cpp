// The report's views in motion (apps/compare/report_motion.h) on a synthetic document: the
// per-frame plots' data, the temporal Pareto front, the grid videos and the page's Motion part.
#include "apps/compare/report_motion.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "apps/compare/report.h"
#include "apps/compare/video.h"
#include "report_document.h"

namespace shadowlab::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readText(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

// error_sequence of 3 frames: times `ms`, truth MAE `mae`, excess flicker `excess`.
json sequence(std::vector<double> ms, std::vector<double> mae, double excess, double p95) {
    return {{"frames", 3},
            {"fps", 15},
            {"time_ms",
             {{"median", ms[1]},
              {"p95", p95},
              {"p99", p95},
              {"max", p95},
              {"cv", 0.1},
              {"per_frame", ms}}},
            {"error_same",
             {{"mean_wrong_fraction", 0.0},
              {"worst_wrong_fraction", 0.0},
              {"worst_frame", 0},
              {"per_frame", {0, 0, 0}}}},
            {"error_truth",
             {{"mean_mae", mae[0]}, {"worst_mae", mae[2]}, {"worst_frame", 2}, {"per_frame", mae}}},
            {"flicker", {{"excess", excess}, {"edge", excess}, {"interior", 0}, {"flickering", 0}}},
            {"counters", {{"samples_inserted", {10, 20, 30}}}},
            {"time_drivers", {{"samples_inserted", 0.97}}}};
}

// The synthetic document with v2 in motion: three runs of it played 3 frames, one failed.
json motionDocument() {
    json doc = testing::syntheticResults(true);
    doc["views"][2]["sequence"] = {{"frames", 3}, {"fps", 15}, {"sun_degrees_per_second", 6}};
    doc["views"][2]["videos"] = {{"truth", "images/v2_truth.webm"}};
    json& runs = doc["runs"];
    const auto add = [&](size_t k, json s) {
        runs[k]["error_sequence"] = std::move(s);
        const std::string stem = "images/" + runs[k]["id"].get<std::string>();
        runs[k]["videos"] = {{"lit", stem + "_lit.webm"}, {"error", stem + "_error.webm"}};
    };
    add(8, sequence({2.0, 2.1, 2.5}, {0.01, 0.01, 0.02}, 0.0, 2.4));  // exact, slow
    add(9, sequence({1.0, 1.2, 1.1}, {0.02, 0.03, 0.04}, 0.3, 1.2));  // fast, flickers
    json failed = runs[9];
    failed["id"] = "r1-v2-failed";
    failed["failed"] = true;
    failed["error"] = "it failed.";
    runs.push_back(failed);
    return doc;
}

// A real video for every video the document names: 3 frames of the view's size.
void writeVideos(const json& doc, const fs::path& dir) {
    const Ffmpeg ffmpeg;
    const auto write = [&](const json& owner) {
        if (!owner.contains("videos")) return;
        for (const auto& [kind, path] : owner["videos"].items()) {
            VideoFrames frames(128, 96, 15.0);
            for (int f = 0; f < 3; ++f) frames.add(metrics::ImageF(128, 96, 3, 0.3f * f));
            ffmpeg.encode(frames, dir / path.get<std::string>());
        }
    };
    for (const json& v : doc["views"]) write(v);
    for (const json& r : doc["runs"])
        if (!r.value("failed", false)) write(r);
}

TEST(ReportMotion, PlotsEveryFrameOfEverySequenceRun) {
    const json doc = motionDocument();
    const ReportIndex index = indexResults(doc);
    EXPECT_EQ(sequenceRuns(index.runsOf("v2")).size(), 2u);  // the failed one left out
    PlotNames names;
    const std::vector<ReportPlot> plots = sequencePlots(index, names);
    ASSERT_EQ(plots.size(), 3u);
    EXPECT_EQ(plots[0].script.name, "frame_time_v2");
    EXPECT_EQ(plots[0].kind, PlotKind::FrameTime);
    EXPECT_NE(plots[0].script.data.find("0 2\n1 2.1\n2 2.5\n"), std::string::npos);
    EXPECT_EQ(plots[1].script.name, "frame_error_v2");
    EXPECT_NE(plots[1].script.data.find("0 0.02\n1 0.03\n2 0.04\n"), std::string::npos);
    EXPECT_EQ(plots[2].script.name, "temporal_pareto_v2");
    // Both on the front: one is faster, the other has no flicker. The front's block, by time:
    // p95, flicker, the plotted flicker (a linear axis: the same), the point's number.
    const std::string& data = plots[2].script.data;
    EXPECT_NE(data.find("Pareto front, by time\n1.2 0.3 0.3 "), std::string::npos) << data;
    EXPECT_NE(data.find("\n2.4 0 0 "), std::string::npos) << data;
    // A still view has none.
    EXPECT_TRUE(sequencePlots(indexResults(testing::syntheticResults(true)), names).empty());
}

TEST(ReportMotion, ThePageShowsGridVideosAndTheSequenceTable) {
    if (!Ffmpeg::available()) GTEST_FAIL() << "ffmpeg or a font is missing (scripts/setup.sh).";
    testing::TempDir dir;
    const json doc = motionDocument();
    testing::writeReferencedImages(doc, dir.path());
    writeVideos(doc, dir.path());
    writeReport(doc, dir.path());
    // The truth and two runs, 256x192 each (doubled 128x96): one row of three.
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "videos/v2_lit.webm"));
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "videos/v2_error.webm"));
    EXPECT_FALSE(fs::exists(dir.path() / "videos/v0_lit.webm"));
    for (const char* plot : {"frame_time_v2", "frame_error_v2", "temporal_pareto_v2"})
        EXPECT_TRUE(fs::is_regular_file(dir.path() / "plots" / (std::string(plot) + ".svg")));
    const std::string html = readText(dir.path() / "index.html");
    EXPECT_EQ(html.find("<h3>Motion</h3>"), html.rfind("<h3>Motion</h3>"));  // v2 only
    EXPECT_NE(html.find("<video src=\"videos/v2_lit.webm\""), std::string::npos);
    EXPECT_NE(html.find("<video src=\"videos/v2_error.webm\""), std::string::npos);
    EXPECT_NE(html.find("samples_inserted (r&nbsp;=&nbsp;0.97)"), std::string::npos);
    EXPECT_NE(html.find("0.04 <span class=\"range\">(frame 2)</span>"), std::string::npos);

    // Without the runs' videos there is no grid and no <video>, and the page says nothing false.
    fs::remove_all(dir.path() / "videos");
    for (const json& r : doc["runs"])
        if (r.contains("videos"))
            for (const auto& [kind, path] : r["videos"].items())
                fs::remove(dir.path() / path.get<std::string>());
    fs::remove(dir.path() / "images/v2_truth.webm");
    writeReport(doc, dir.path());
    EXPECT_FALSE(fs::exists(dir.path() / "videos/v2_lit.webm"));
    EXPECT_EQ(readText(dir.path() / "index.html").find("<video"), std::string::npos);
}

}  // namespace
}  // namespace shadowlab::compare
