// `shadowlab bench` end to end on a tiny frame: one JSON run per configuration (sweep values,
// ablations at one of them, the floor), a refused configuration recorded while the others go
// on, and bad input refused before anything is written.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/apps/cli_test_util.h"

namespace shadowlab::test {

TEST(BenchCommand, SweepAblationsAndFloorEachGetARun) {
    std::filesystem::path dir = freshDir("bench");
    std::filesystem::create_directories(dir);
    std::filesystem::path out = dir / "bench.json";
    CommandResult r = runCli(
        "bench --size 96x54 --sweep izb.grid=64,128 --ablate-at 128 "
        "--ablate izb.cull=false --ablate izb.layout=compact --floor "
        "--frames 1 --warmup 0 --out " +
        out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    nlohmann::json doc = nlohmann::json::parse(readFile(out));
    EXPECT_TRUE(doc["complete"].get<bool>());
    EXPECT_FALSE(doc["device"].get<std::string>().empty());
    // 64: base, floor; 128: base, 2 ablations, floor.
    const auto& runs = doc["runs"];
    ASSERT_EQ(runs.size(), 6u);
    std::vector<std::string> labels;
    for (const auto& run : runs)
        labels.push_back(run["sweep_value"].get<std::string>() + " " +
                         run["configuration"].get<std::string>());
    EXPECT_EQ(labels,
              (std::vector<std::string>{"64 base", "64 floor", "128 base", "128 izb.cull=false",
                                        "128 izb.layout=compact", "128 floor"}));
    for (const auto& run : runs) {
        EXPECT_GT(run["technique_ms"].get<double>(), 0.0) << run["configuration"];
        EXPECT_EQ(run["width"].get<int>(), 96);
        bool sawTechniquePass = false;
        for (const auto& p : run["passes"]) sawTechniquePass |= p["technique"].get<bool>();
        EXPECT_TRUE(sawTechniquePass) << run["configuration"];
    }
    EXPECT_EQ(runs[2]["counters"]["grid"].get<double>(), 128.0);
    // The floor rasterises at the grid of the base run before it.
    bool floorPass = false;
    for (const auto& p : runs[5]["passes"])
        floorPass |= p["name"].get<std::string>() == "floor.lightdepth";
    EXPECT_TRUE(floorPass);
}

// The sample floor reads every covered sample once: with N.L culling off and a directional
// light every covered sample enters the IZB's lists, so the two counts agree exactly (a floor
// that skipped pixels, or read the wrong image, would count fewer or others).
TEST(BenchCommand, TheSampleFloorReadsEveryCoveredSample) {
    std::filesystem::path dir = freshDir("bench_sample_floor");
    std::filesystem::create_directories(dir);
    std::filesystem::path out = dir / "bench.json";
    CommandResult r = runCli(
        "bench --size 97x55 --technique izb --set izb.nlcull=false --floor --frames 1 "
        "--warmup 0 --out " +
        out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json doc = nlohmann::json::parse(readFile(out));
    const auto& runs = doc["runs"];
    ASSERT_EQ(runs.size(), 2u);
    const double inserted = runs[0]["counters"]["samples_inserted"].get<double>();
    EXPECT_GT(inserted, 100.0);  // the default view covers about 13 % of the frame
    EXPECT_EQ(runs[1]["counters"]["samplefloor_covered"].get<double>(), inserted);
    bool timed = false;
    for (const auto& p : runs[1]["passes"]) timed |= p["name"] == "samplefloor.read";
    EXPECT_TRUE(timed);
    // The floor's time is the light-depth raster alone; the sample read stands beside it.
    double lightDepth = 0.0;
    for (const auto& p : runs[1]["passes"])
        if (p["name"] == "floor.lightdepth") lightDepth = p["median_ms"].get<double>();
    EXPECT_DOUBLE_EQ(runs[1]["technique_ms"].get<double>(), lightDepth);
}

// A configuration the device refuses (8 grids of 8192^2 texels exceed a storage buffer on a
// device with lavapipe's 128 MiB limit): that run fails with its reason, the other is measured,
// the file is complete, and the exit code says something failed. A device with room for it
// measures both.
TEST(BenchCommand, AFailingConfigurationIsRecordedAndTheOthersGoOn) {
    std::filesystem::path dir = freshDir("bench_failing");
    std::filesystem::create_directories(dir);
    std::filesystem::path out = dir / "bench.json";
    CommandResult r = runCli(
        "bench --size 96x54 --set izb.fit=cascades --set izb.cascades=8 "
        "--sweep izb.grid=8192,64 --frames 1 --warmup 0 --out " +
        out.string());
    nlohmann::json doc = nlohmann::json::parse(readFile(out));
    EXPECT_EQ(doc["technique"], "izb");  // from the parameters' names
    EXPECT_TRUE(doc["complete"].get<bool>());
    const auto& runs = doc["runs"];
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_FALSE(runs[1].contains("failed"));
    EXPECT_GT(runs[1]["technique_ms"].get<double>(), 0.0);
    if (!runs[0].contains("failed")) return;  // a device with room for it
    EXPECT_NE(r.exitCode, 0);
    EXPECT_EQ(doc["failed"].get<int>(), 1);
    EXPECT_NE(runs[0]["error"].get<std::string>().find("storage-buffer limit"), std::string::npos);
    EXPECT_NE(r.err.find("izb.grid=8192"), std::string::npos) << r.err;
}

TEST(BenchCommand, BadInputIsRefusedBeforeAnythingIsWritten) {
    std::filesystem::path dir = freshDir("bench_bad");
    std::filesystem::create_directories(dir);
    std::filesystem::path out = dir / "bench.json";
    for (const char* args :
         {"bench --sweep izb.grid=64,0x", "bench --sweep izb.nosuch=1", "bench --sweep izb.grid=",
          "bench --sweep izb.grid=64 --ablate-at 128 --ablate izb.cull=false",
          "bench --ablate izb.cull=maybe", "bench --size 0x10", "bench --size 64",
          "bench --technique nosuch", "bench --scene /nonexistent/scene.gltf",
          // what a technique refuses of its parameters alone, before the device (check)
          "bench --technique cascades --set cascades.splits=sdsm --sweep "
          "cascades.fit=stable,samples",
          // one technique per bench, named or given by the parameters' names
          "bench --sweep izb.grid=64 --set shadowmap.resolution=512", "bench"}) {
        CommandResult r =
            runCli(std::string(args) + " --frames 1 --warmup 0 --out " + out.string());
        EXPECT_NE(r.exitCode, 0) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
        EXPECT_FALSE(std::filesystem::exists(out)) << args;
    }
}

}  // namespace shadowlab::test
