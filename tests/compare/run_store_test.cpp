// The run store (resume, refusal of another sweep's directory, shards and merge), the duality
// measurement and the run pictures, all without a GPU.

#include "apps/compare/run_store.h"

#include <unistd.h>

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "apps/compare/duality.h"
#include "apps/compare/results.h"
#include "apps/compare/run_images.h"
#include "framework/metrics/image_io.h"
#include "framework/shadow/registry.h"

namespace shadowlab::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class RunStoreTest : public ::testing::Test {
  protected:
    void SetUp() override {
        m_root = fs::temp_directory_path() /
                 ("shadowlab_runstore_" + std::to_string(getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_root);
        m_plan = expandSweep(parseSweep(nlohmann::ordered_json::parse(R"({
            "scenes": ["default"], "sizes": ["32x16", "16x8"], "configurations": [
              {"name": "sm", "technique": "shadowmap",
               "sweep": {"shadowmap.resolution": [256, 512, 1024]}}]})"),
                                        "t.json", "."));
    }
    void TearDown() override { fs::remove_all(m_root); }

    // What the runner writes for a run (numbers made up, deterministic per run).
    static json record(const RunSpec& r, const Plan& plan, double timing) {
        return {{"id", r.id},
                {"index", r.index},
                {"view", plan.views[r.view].id},
                {"label", r.label},
                {"failed", r.index == 4},
                {"error_truth", r.index * 0.5},
                {"timing", {{"technique_ms", timing}}}};
    }
    static json header(const Plan& plan) {
        return {{"sweep_hash", plan.hash}, {"date", "now"}, {"command", "x"}};
    }
    fs::path m_root;
    Plan m_plan;
};

TEST_F(RunStoreTest, ResumeKeepsWhatWasMeasured) {
    {
        RunStore store(m_root / "r", m_plan, header(m_plan));
        EXPECT_EQ(store.shardTotal(), 6u);
        store.putRun(record(m_plan.runs[2], m_plan, 1.0));
        store.putRun(record(m_plan.runs[0], m_plan, 2.0));
    }
    RunStore again(m_root / "r", m_plan, header(m_plan));
    EXPECT_TRUE(again.hasRun(m_plan.runs[0].id));
    EXPECT_TRUE(again.hasRun(m_plan.runs[2].id));
    EXPECT_FALSE(again.hasRun(m_plan.runs[1].id));
    EXPECT_EQ(again.run(m_plan.runs[0].id)["timing"]["technique_ms"], 2.0);
    const json doc = readJsonFile(m_root / "r" / "results.json");
    EXPECT_EQ(doc["format"], kResultsFormat);
    EXPECT_EQ(doc["done"], 2);
    EXPECT_EQ(doc["total"], 6);
    EXPECT_FALSE(doc["complete"]);
    ASSERT_EQ(doc["runs"].size(), 2u);
    EXPECT_EQ(doc["runs"][0]["index"], 0);  // sweep order, not the order measured
    EXPECT_EQ(doc["runs"][1]["index"], 2);
}

TEST_F(RunStoreTest, RefusesAnotherSweepsDirectoryAndLeavesItAlone) {
    {
        RunStore store(m_root / "r", m_plan, header(m_plan));
        store.putRun(record(m_plan.runs[0], m_plan, 1.0));
    }
    const std::string before = readJsonFile(m_root / "r" / "results.json").dump();
    Plan other = m_plan;
    other.hash = "0123456789abcdef";
    try {
        RunStore store(m_root / "r", other, header(other));
        FAIL() << "accepted another sweep's directory";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("another sweep"), std::string::npos) << e.what();
    }
    EXPECT_EQ(readJsonFile(m_root / "r" / "results.json").dump(), before);
}

TEST_F(RunStoreTest, RefusesAnUnwritableDirectory) {
    fs::create_directories(m_root);
    std::ofstream(m_root / "file") << "x";
    EXPECT_THROW(RunStore(m_root / "file" / "r", m_plan, header(m_plan)), std::runtime_error);
}

TEST_F(RunStoreTest, ShardsMergeIntoTheFullRun) {
    json full;
    {
        RunStore store(m_root / "full", m_plan, header(m_plan));
        for (const RunSpec& r : m_plan.runs) store.putRun(record(r, m_plan, 1.0));
        store.putView({{"id", "v1"}, {"scene_path", "default"}, {"reference_ms", 3.0}});
        store.putView({{"id", "v0"}, {"scene_path", "default"}, {"reference_ms", 3.0}});
        full = store.writeFinal();
        EXPECT_TRUE(full["complete"]);
        EXPECT_EQ(full["failed"], 1);
    }
    for (size_t k = 1; k <= 2; ++k) {
        json h = header(m_plan);
        h["shard"] = std::to_string(k) + "/2";
        RunStore store(m_root / ("s" + std::to_string(k)), m_plan, h, {k, 2});
        EXPECT_EQ(store.shardTotal(), 3u);
        for (const RunSpec& r : m_plan.runs)
            if (store.inShard(r)) store.putRun(record(r, m_plan, 5.0 * double(k)));
        store.putView({{"id", "v0"}, {"scene_path", "default"}, {"reference_ms", 1.0}});
        store.putView({{"id", "v1"}, {"scene_path", "default"}, {"reference_ms", 1.0}});
        EXPECT_TRUE(store.writeFinal()["complete"]);
    }
    const json merged = mergeReports({m_root / "s1", m_root / "s2"}, m_root / "m", "merge");
    json a = withoutTimings(full), b = withoutTimings(merged);
    EXPECT_EQ(a["runs"], b["runs"]);
    EXPECT_EQ(a["views"], b["views"]);
    for (const char* k : {"total", "done", "failed", "complete"}) EXPECT_EQ(a[k], b[k]) << k;
    EXPECT_FALSE(merged["header"].contains("shard"));
    EXPECT_EQ(merged["header"]["merged_from"].size(), 2u);
    EXPECT_EQ(readJsonFile(m_root / "m" / "results.json"), merged);

    // A shard of another sweep is refused.
    Plan other = m_plan;
    other.hash = "0123456789abcdef";
    { RunStore store(m_root / "x", other, header(other)); }
    EXPECT_THROW(mergeReports({m_root / "s1", m_root / "x"}, m_root / "m2", "merge"),
                 std::runtime_error);
}

// Runs with the IZB's work counters give results.json a cost model (cost_model.h), derived
// from the records alone: a resumed store and a merge of shards hold the one their records
// give, and withoutTimings removes it with the times it is fitted to.
TEST_F(RunStoreTest, CostModelComesFromTheRecordsAndLeavesWithTheTimes) {
    const auto withCounters = [&](const RunSpec& r, double timing) {
        json j = record(r, m_plan, timing * double(r.index + 1));
        const double n = double(r.index + 1);
        j["technique"] = "izb";
        j["counters"] = {{"triangles_drawn", 100 * n},
                         {"traverse_fragments", 50 * n * n},
                         {"simt_steps_wN", 7 * n * n * n},
                         {"samples_inserted", 1000 + n}};
        return j;
    };
    json full;
    {
        RunStore store(m_root / "full", m_plan, header(m_plan));
        for (const RunSpec& r : m_plan.runs) store.putRun(withCounters(r, 1.0));
        full = store.writeFinal();
    }
    ASSERT_TRUE(full.contains("cost_model"));
    ASSERT_EQ(full["cost_model"].size(), 1u);
    EXPECT_EQ(full["cost_model"][0]["technique"], "izb");
    EXPECT_EQ(full["cost_model"][0]["fits"][0]["pass"], "technique");
    EXPECT_EQ(full["cost_model"][0]["fits"][0]["runs"], 5);  // run 4 failed
    EXPECT_EQ(full["cost_model"][0]["fits"][0]["status"], "");
    EXPECT_EQ(RunStore(m_root / "full", m_plan, header(m_plan)).document()["cost_model"],
              full["cost_model"]);
    // The IZB ran, so its declared studies travel with the document (study.h), whole.
    ASSERT_TRUE(full.contains("studies"));
    const auto& declared = shadow::Registry::instance().get("izb").studies;
    ASSERT_EQ(full["studies"].size(), declared.size());
    EXPECT_EQ(full["studies"][0], shadow::toJson("izb", declared[0]));
    EXPECT_EQ(full["studies"][0]["name"], "layer_reduction");
    EXPECT_EQ(shadow::studyFromJson(full["studies"][0]).held, std::vector<std::string>{"izb.grid"});

    for (size_t k = 1; k <= 2; ++k) {
        json h = header(m_plan);
        h["shard"] = std::to_string(k) + "/2";
        RunStore store(m_root / ("s" + std::to_string(k)), m_plan, h, {k, 2});
        for (const RunSpec& r : m_plan.runs)
            if (store.inShard(r)) store.putRun(withCounters(r, 1.0));
        store.writeFinal();
    }
    const json merged = mergeReports({m_root / "s1", m_root / "s2"}, m_root / "m", "merge");
    EXPECT_EQ(merged["cost_model"], full["cost_model"]);
    EXPECT_EQ(merged["studies"], full["studies"]);
    EXPECT_FALSE(withoutTimings(full).contains("cost_model"));
    EXPECT_EQ(withoutTimings(full)["runs"], withoutTimings(merged)["runs"]);
}

metrics::ImageF image(uint32_t w, uint32_t h, std::vector<float> values) {
    metrics::ImageF im(w, h, 1);
    im.data = std::move(values);
    return im;
}

TEST(Duality, IdenticalImagesCorrelatePerfectly) {
    const metrics::ImageF list = image(4, 1, {1, 2, 4, 9});
    const json d = compareDuality(list, list);
    EXPECT_NEAR(d["correlation"].get<double>(), 1.0, 1e-12);
    EXPECT_EQ(d["pixels"], 4);
    ASSERT_EQ(d["bins"].size(), 4u);  // [1,2), [2,4), [4,8), [8,16)
    EXPECT_NEAR(d["bins"][0]["density"].get<double>(), std::sqrt(2.0), 1e-12);
    EXPECT_EQ(d["bins"][3]["mean_list_length"], 9.0);
    EXPECT_EQ(d["max_list_length"], 9.0);
    EXPECT_EQ(d["max_density"], 9.0);
    ASSERT_EQ(d["list_histogram"].size(), 4u);
    EXPECT_EQ(d["list_histogram"][2]["from"], 4.0);
    EXPECT_EQ(d["list_histogram"][2]["pixels"], 1);
    EXPECT_EQ(d["density_histogram"], d["list_histogram"]);
}

TEST(Duality, SkipsEmptyPixelsAndHandlesConstants) {
    const json d = compareDuality(image(4, 1, {0, 3, 3, 3}), image(4, 1, {5, 0, 2, 2}));
    EXPECT_EQ(d["pixels"], 2);
    EXPECT_EQ(d["correlation"], 0.0);  // constant: undefined, reported as 0
    const json anti = compareDuality(image(3, 1, {3, 2, 1}), image(3, 1, {1, 2, 3}));
    EXPECT_NEAR(anti["correlation"].get<double>(), -1.0, 1e-12);
    EXPECT_THROW(compareDuality(image(2, 1, {1, 1}), image(1, 1, {1})), std::invalid_argument);
}

TEST(Duality, PairsListAndDensityRunsOfOneView) {
    const fs::path dir =
        fs::temp_directory_path() / ("shadowlab_duality_" + std::to_string(getpid()));
    fs::create_directories(dir);
    metrics::writeExr(dir / "l.exr", image(2, 1, {1, 4}), {"pixel_list_length"});
    metrics::writeExr(dir / "d.exr", image(2, 1, {1, 5}), {"texel_density"});
    json doc = {{"views", {{{"id", "v0"}}, {{"id", "v1"}}}},
                {"runs",
                 {{{"id", "a"}, {"view", "v0"}, {"data", {{"pixel_list_length", "l.exr"}}}},
                  {{"id", "b"}, {"view", "v0"}, {"data", {{"texel_density", "d.exr"}}}},
                  {{"id", "c"}, {"view", "v1"}, {"data", {{"texel_density", "d.exr"}}}}}}};
    addDuality(doc, dir);
    ASSERT_EQ(doc["views"][0]["duality"].size(), 1u);
    // An explicit partner ("duality_with") replaces the all-pairs default.
    json paired = doc;
    paired["runs"][0]["duality_with"] = "c";  // another view's run: no pair at all
    addDuality(paired, dir);
    EXPECT_FALSE(paired["views"][0].contains("duality"));
    EXPECT_EQ(doc["views"][0]["duality"][0]["list_run"], "a");
    EXPECT_EQ(doc["views"][0]["duality"][0]["density_run"], "b");
    EXPECT_FALSE(doc["views"][1].contains("duality"));
    fs::remove_all(dir);
}

TEST(RunImages, SignedErrorColours) {
    const metrics::ImageF truth = image(3, 1, {0.5f, 0.5f, 0.5f});
    const metrics::ImageF tech = image(3, 1, {1.0f, 0.0f, 0.5f});
    const metrics::ImageF e = signedErrorImage(tech, truth, {1, 1, 0});
    EXPECT_EQ(e.at(0, 0, 0), 1.0f);  // brighter: red
    EXPECT_EQ(e.at(0, 0, 2), 0.5f);
    EXPECT_EQ(e.at(1, 0, 0), 0.5f);  // darker: blue
    EXPECT_EQ(e.at(1, 0, 2), 1.0f);
    EXPECT_EQ(e.at(2, 0, 1), 0.6f);  // background
}

TEST(RunImages, InsetFindsTheWorstEdgeAndEnlargesIt) {
    // Truth: a vertical edge at x = 20; the technique is wrong along it near the bottom only.
    metrics::ImageF truth(40, 40, 1), tech(40, 40, 1);
    for (uint32_t y = 0; y < 40; ++y)
        for (uint32_t x = 0; x < 40; ++x) {
            truth.at(x, y) = x < 20 ? 0.0f : 1.0f;
            tech.at(x, y) = truth.at(x, y);
            if (y >= 30 && x == 20) tech.at(x, y) = 0.0f;
        }
    const metrics::PixelMask valid(1600, 1);
    const Window w = worstEdgeWindow(tech, truth, valid, 8);
    EXPECT_EQ(w.size, 8u);
    EXPECT_LE(w.x, 20u);
    EXPECT_GT(w.x + 8, 20u);
    EXPECT_GE(w.y + 8, 31u);  // covers wrong rows
    EXPECT_GE(w.y, 22u);
    const metrics::ImageF crop = enlargedCrop(tech, w, 3);
    EXPECT_EQ(crop.width, 24u);
    EXPECT_EQ(crop.at(3 * (20 - w.x), 3 * (30 - w.y) + 2), 0.0f);
    for (uint32_t y = 0; y < 24; ++y)
        for (uint32_t x = 0; x < 24; ++x)
            ASSERT_EQ(crop.at(x, y), tech.at(w.x + x / 3, w.y + y / 3)) << x << " " << y;
    // Without edges: the centre.
    const Window c =
        worstEdgeWindow(truth, image(40, 40, std::vector<float>(1600, 1.0f)), valid, 8);
    EXPECT_EQ(c.x, 16u);
    EXPECT_EQ(c.y, 16u);
}

}  // namespace
}  // namespace shadowlab::compare
