// `shadowlab compare` end to end, on lavapipe: a small sweep over every technique with one
// configuration that must fail; the report in Chromium; a run killed and resumed; shards
// merged; bad input refused. The three ways of making one sweep's results must agree on every
// number that is not a time.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "framework/shadow/registry.h"

#include "apps/compare/results.h"
#include "apps/compare/run_store.h"
#include "tests/apps/cli_test_util.h"
#include "tests/compare/browser_check.h"

extern char** environ;

namespace shadowlab::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::runCli;

constexpr size_t kRuns = 12;  // 2 views x 6 configurations

fs::path root() {
    return test::suiteDir("compare");
}

fs::path sweepFile() {
    const fs::path path = root() / "sweep.json";
    if (fs::exists(path)) return path;
    const std::string dueling =
        std::string(SHADOWLAB_SOURCE_DIR) + "/assets/scenes/stress/default_dueling.json";
    std::ofstream(path) << R"({
      "scenes": ["default", ")"
                        << dueling << R"("], "sizes": ["96x54"],
      "frames": 2, "warmup": 1, "truth_rays": 4,
      "configurations": [
        {"name": "izb", "technique": "izb", "sweep": {"izb.grid": [128, 256]}},
        {"name": "izb-stats", "technique": "izb", "set": {"izb.grid": 128, "izb.stats": true}},
        {"name": "sm", "technique": "shadowmap", "set": {"shadowmap.resolution": 512}},
        {"name": "csm", "technique": "cascades",
         "set": {"cascades.count": 2, "cascades.resolution": 256, "cascades.fit": "samples",
                 "cascades.stats": true}},
        {"name": "broken", "technique": "vsm", "set": {"vsm.pool": 16384, "vsm.page": 512}}
      ]})";
    return path;
}

std::string compareArgs(const fs::path& out, const std::string& extra = "") {
    return "compare --sweep " + sweepFile().string() + " --out " + out.string() + " " + extra;
}

// The full run every other test compares with (made once).
const json& fullRun() {
    static const json doc = [] {
        const test::CommandResult r = runCli(compareArgs(root() / "full"));
        EXPECT_EQ(r.exitCode, 1) << r.err;  // the broken configuration
        EXPECT_NE(r.err.find("2 run(s) failed"), std::string::npos) << r.err;
        return readJsonFile(root() / "full" / "results.json");
    }();
    return doc;
}

// Everything but times, dates and how the document was made.
json comparable(const json& doc) {
    json d = withoutTimings(doc);
    d.erase("header");
    return d;
}

TEST(CompareCommand, MeasuresEveryRunAndReportsTheFailures) {
    const json& doc = fullRun();
    EXPECT_EQ(doc["format"], kResultsFormat);
    EXPECT_EQ(doc["total"], kRuns);
    EXPECT_EQ(doc["done"], kRuns);
    EXPECT_EQ(doc["failed"], 2);
    EXPECT_TRUE(doc["complete"]);
    EXPECT_EQ(doc["header"]["sweep"], sweepFile().string());
    EXPECT_FALSE(doc["header"]["device"].get<std::string>().empty());
    ASSERT_EQ(doc["views"].size(), 2u);
    for (const json& run : doc["runs"]) {
        SCOPED_TRACE(run["label"].get<std::string>());
        if (run["configuration"] == "broken") {
            EXPECT_TRUE(run["failed"]);
            // A size no device holds: refused by the technique on the device, so a failed run.
            EXPECT_NE(run["error"].get<std::string>().find("beyond the device"), std::string::npos)
                << run["error"];
            continue;
        }
        ASSERT_FALSE(run["failed"]);
        EXPECT_GT(run["timing"]["technique_ms"].get<double>(), 0.0);
        EXPECT_LE(run["timing"]["technique_min_ms"].get<double>(),
                  run["timing"]["technique_max_ms"].get<double>());
        EXPECT_FALSE(run["timing"]["passes"].empty());
        EXPECT_GT(run["error_truth"]["all"]["pixels"].get<int>(), 0);
        EXPECT_GT(run["memory_bytes"].get<double>(), 0.0);
        // The IZB is exact on the same samples away from shadow edges.
        if (run["technique"] == "izb") {
            EXPECT_EQ(run["error_same"]["interior"]["wrong_pixels"], 0);
        }
        for (const auto& [key, path] : run["images"].items())
            EXPECT_TRUE(fs::is_regular_file(root() / "full" / path.get<std::string>())) << key;
    }
    // The duality pair: the IZB's list lengths against the cascades' texel density.
    for (const json& view : doc["views"]) {
        ASSERT_TRUE(view.contains("duality")) << view["id"];
        EXPECT_GT(view["duality"][0]["pixels"].get<int>(), 0);
    }
    for (const char* file : {"index.html", "results.csv"})
        EXPECT_TRUE(fs::is_regular_file(root() / "full" / file)) << file;
    EXPECT_EQ(test::readFile(root() / "full" / "index.html").find("image missing"),
              std::string::npos);
}

TEST(CompareCommand, ReportLoadsInChromium) {
    fullRun();
    if (!browser::browserAvailable()) {
        if (const char* r = std::getenv("SHADOWLAB_REQUIRE_BROWSER"); r && std::string(r) == "1")
            FAIL() << browser::kChromium << " is not installed";
        GTEST_SKIP() << browser::kChromium << " is not installed";
    }
    const browser::BrowserCheck check =
        browser::checkReportInBrowser(root() / "full" / "index.html", SHADOWLAB_COMPARE_SCREENSHOT);
    ASSERT_TRUE(check.ok) << check.errors;
    EXPECT_GT(check.imagesTotal, 20);
    EXPECT_EQ(check.imagesLoaded, check.imagesTotal);
    EXPECT_GE(check.tables, 3);
}

std::vector<std::string> runFiles(const fs::path& dir) {
    std::vector<std::string> out;
    if (!fs::is_directory(dir / "runs")) return out;
    for (const auto& e : fs::directory_iterator(dir / "runs"))
        if (e.path().extension() == ".json") out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(CompareCommand, ResumesAKilledRunWithTheSameResults) {
    const json& full = fullRun();
    const fs::path dir = root() / "killed";
    const std::string sweep = sweepFile().string(), out = dir.string();
    std::vector<const char*> argv = {SHADOWLAB_BINARY, "compare",   "--sweep", sweep.c_str(),
                                     "--out",          out.c_str(), nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, SHADOWLAB_BINARY, &actions, nullptr,
                          const_cast<char* const*>(argv.data()), environ),
              0);
    posix_spawn_file_actions_destroy(&actions);
    // Killed (no chance to clean up) once a few runs are on disk.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (runFiles(dir).size() < 3 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const std::vector<std::string> kept = runFiles(dir);
    ASSERT_GE(kept.size(), 3u);
    ASSERT_LT(kept.size(), kRuns) << "the run finished before it could be killed";
    std::map<std::string, std::string> before;
    for (const std::string& f : kept) before[f] = test::readFile(dir / "runs" / f);

    const test::CommandResult r = runCli(compareArgs(dir));
    EXPECT_EQ(r.exitCode, 1) << r.err;
    const json resumed = readJsonFile(dir / "results.json");
    EXPECT_EQ(comparable(resumed), comparable(full));
    // What was measured before the kill was kept, not measured again.
    for (const auto& [f, text] : before) EXPECT_EQ(test::readFile(dir / "runs" / f), text) << f;
}

// A lost device (injected: the device's N-th submission and all after it fail with
// VK_ERROR_DEVICE_LOST; N doubled until some runs finish first) stops the call with one
// sentence; what was measured is kept, the run that met the loss is not recorded as the
// configuration's failure, and the same command then resumes to the full run.
TEST(CompareCommand, DeviceLossKeepsTheMeasuredRunsAndResumes) {
    const json& full = fullRun();
    const fs::path dir = root() / "lost";
    test::CommandResult lost{0, ""};
    for (int n = 8; n <= 512; n *= 2) {
        fs::remove_all(dir);
        setenv("SHADOWLAB_FAULT_DEVICE_LOST_AFTER", std::to_string(n).c_str(), 1);
        lost = runCli(compareArgs(dir));
        unsetenv("SHADOWLAB_FAULT_DEVICE_LOST_AFTER");
        if (readJsonFile(dir / "results.json")["done"].get<size_t>() >= 1) break;
    }
    EXPECT_EQ(lost.exitCode, 1) << lost.err;
    EXPECT_NE(lost.err.find("the device was lost"), std::string::npos) << lost.err;
    EXPECT_NE(lost.err.find("the same command resumes"), std::string::npos) << lost.err;
    const json partial = readJsonFile(dir / "results.json");
    EXPECT_FALSE(partial["complete"]);
    EXPECT_GE(partial["done"].get<size_t>(), 1u);
    EXPECT_LT(partial["done"].get<size_t>(), kRuns);
    for (const json& run : partial["runs"])
        EXPECT_EQ(run["failed"], run["configuration"] == "broken") << run["label"];
    std::map<std::string, std::string> before;
    for (const std::string& f : runFiles(dir)) before[f] = test::readFile(dir / "runs" / f);
    ASSERT_FALSE(before.empty());

    const test::CommandResult resumed = runCli(compareArgs(dir));
    EXPECT_EQ(resumed.exitCode, 1) << resumed.err;  // the broken configuration only
    EXPECT_EQ(comparable(readJsonFile(dir / "results.json")), comparable(full));
    for (const auto& [f, text] : before) EXPECT_EQ(test::readFile(dir / "runs" / f), text) << f;
}

TEST(CompareCommand, ShardsMergeIntoTheFullRun) {
    const json& full = fullRun();
    const test::CommandResult a = runCli(compareArgs(root() / "s1", "--shard 1/2"));
    const test::CommandResult b = runCli(compareArgs(root() / "s2", "--shard 2/2"));
    // Both broken runs (indices 5 and 11) are in shard 2.
    EXPECT_EQ(a.exitCode, 0) << a.err;
    EXPECT_EQ(b.exitCode, 1) << b.err;
    const json s1 = readJsonFile(root() / "s1" / "results.json");
    EXPECT_EQ(s1["done"], kRuns / 2);
    EXPECT_TRUE(s1["complete"]);
    EXPECT_EQ(s1["header"]["shard"], "1/2");
    const test::CommandResult m =
        runCli("compare --merge " + (root() / "s1").string() + " " + (root() / "s2").string() +
               " --out " + (root() / "merged").string());
    EXPECT_EQ(m.exitCode, 1) << m.err;
    const json merged = readJsonFile(root() / "merged" / "results.json");
    EXPECT_EQ(comparable(merged), comparable(full));
    EXPECT_TRUE(fs::is_regular_file(root() / "merged" / "index.html"));
    for (const json& run : merged["runs"]) {
        const json images = run.value("images", json::object());
        for (const auto& [key, path] : images.items())
            EXPECT_TRUE(fs::is_regular_file(root() / "merged" / path.get<std::string>())) << key;
    }
}

TEST(CompareCommand, RetriesOnlyTheFailedRunsWhenAsked) {
    fullRun();
    const fs::path dir = root() / "retry";
    fs::copy(root() / "full", dir, fs::copy_options::recursive);
    std::map<std::string, fs::file_time_type> before;
    for (const std::string& f : runFiles(dir)) before[f] = fs::last_write_time(dir / "runs" / f);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // mtime resolution
    EXPECT_EQ(runCli(compareArgs(dir)).exitCode, 1);             // a plain resume: nothing to do
    for (const std::string& f : runFiles(dir))
        EXPECT_EQ(fs::last_write_time(dir / "runs" / f), before[f]) << f;
    EXPECT_EQ(runCli(compareArgs(dir, "--retry-failed")).exitCode, 1);  // still refused
    const json doc = readJsonFile(dir / "results.json");
    for (const json& run : doc["runs"]) {
        const fs::path f = dir / "runs" / (run["id"].get<std::string>() + ".json");
        if (run["failed"])
            EXPECT_NE(fs::last_write_time(f), before[f.filename()]) << f;
        else
            EXPECT_EQ(fs::last_write_time(f), before[f.filename()]) << f;
    }
    EXPECT_EQ(comparable(doc), comparable(fullRun()));
}

// A configuration too large for the device is refused before any allocation, with the
// numbers; it is recorded as failed and every other run is measured (lavapipe: 128 MiB per
// storage binding refuses the 8192^2 grid's heads; a device that takes them runs it).
TEST(CompareCommand, OversizedConfigurationIsRecordedWithTheNumbers) {
    const fs::path dir = root() / "oversized";
    const fs::path sweep = root() / "oversized.json";
    std::ofstream(sweep) << R"({"scenes": ["default"], "sizes": ["64x36"], "frames": 1,
      "warmup": 0, "truth_rays": 1, "configurations": [
        {"name": "huge", "technique": "izb", "set": {"izb.grid": 8192, "izb.fit": "cascades",
                                                     "izb.cascades": 8}},
        {"name": "sm", "technique": "shadowmap", "set": {"shadowmap.resolution": 256}}]})";
    const test::CommandResult r =
        runCli("compare --sweep " + sweep.string() + " --out " + dir.string());
    const json doc = readJsonFile(dir / "results.json");
    EXPECT_TRUE(doc["complete"]);
    ASSERT_EQ(doc["runs"].size(), 2u);
    for (const json& run : doc["runs"]) {
        if (run["configuration"] == "sm") {
            EXPECT_FALSE(run["failed"]);
            continue;
        }
        if (!run["failed"]) continue;  // a device with room for it
        EXPECT_EQ(r.exitCode, 1);
        const std::string error = run["error"].get<std::string>();
        EXPECT_NE(error.find("izb.grid=8192 with 8 layers"), std::string::npos) << error;
        EXPECT_NE(error.find("MiB storage-buffer limit"), std::string::npos) << error;
    }
}

TEST(CompareCommand, ScenesAndSizesReplaceTheSweeps) {
    // The built-in sweep's configurations on one small view.
    const fs::path dir = root() / "own_scene";
    const test::CommandResult r =
        runCli("compare --scene default --size 48x27 --out " + dir.string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const json doc = readJsonFile(dir / "results.json");
    ASSERT_EQ(doc["views"].size(), 1u);
    EXPECT_EQ(doc["views"][0]["width"], 48);
    EXPECT_EQ(doc["views"][0]["scene_path"], "default");
    std::set<std::string> techniques;
    for (const json& run : doc["runs"]) techniques.insert(run["technique"].get<std::string>());
    // Every registered technique but the judge: the built-in sweep names some, the rest run at
    // their defaults.
    std::set<std::string> registered;
    for (const shadow::TechniqueInfo* t : shadow::Registry::instance().all())
        if (t->name != shadow::kJudgeTechnique) registered.insert(t->name);
    EXPECT_EQ(techniques, registered);
    EXPECT_EQ(doc["failed"], 0);
    const test::CommandResult bad = runCli("compare --scene /no/such.glb --out " + dir.string());
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.err.find("/no/such.glb"), std::string::npos) << bad.err;
    EXPECT_NE(runCli("compare --size 0x5 --out " + dir.string()).exitCode, 0);
}

TEST(CompareCommand, RefusesBadInputAndLosesNothing) {
    const fs::path dir = root() / "bad";
    auto refused = [](const test::CommandResult& r, const std::string& text) {
        EXPECT_NE(r.exitCode, 0);
        EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one sentence
    };
    refused(runCli("compare --sweep /no/such.json --out " + dir.string()), "/no/such.json");
    refused(runCli(compareArgs(dir, "--shard 3/2")), "--shard");
    refused(runCli("compare --frobnicate"), "--frobnicate");
    refused(runCli("compare --merge " + dir.string()), "--out");
    fs::create_directories(root());
    std::ofstream(root() / "a_file") << "x";
    refused(runCli(compareArgs(root() / "a_file" / "sub")), "a_file");
    // A directory holding another sweep's report is refused and left as it was.
    fullRun();
    const std::string results = test::readFile(root() / "full" / "results.json");
    std::ofstream(root() / "other.json") << R"({"scenes": ["default"], "sizes": ["32x16"],
        "configurations": [{"technique": "shadowmap"}]})";
    refused(runCli("compare --sweep " + (root() / "other.json").string() + " --out " +
                   (root() / "full").string()),
            "another sweep");
    EXPECT_EQ(test::readFile(root() / "full" / "results.json"), results);
    // A combination the technique never runs is refused while planning, before any device
    // starts (no "device:" line), naming the configuration; nothing is written.
    std::ofstream(root() / "combination.json") << R"({"scenes": ["default"], "sizes": ["32x16"],
        "configurations": [{"name": "gpu-splits", "technique": "cascades",
                            "set": {"cascades.splits": "sdsm"}}]})";
    const fs::path none = root() / "combination_report";
    const test::CommandResult c = runCli(
        "compare --sweep " + (root() / "combination.json").string() + " --out " + none.string());
    refused(c, "configuration 'gpu-splits': cascades.splits=sdsm needs cascades.fit=samples");
    EXPECT_EQ(c.out.find("device:"), std::string::npos) << c.out;
    EXPECT_FALSE(fs::exists(none / "results.json"));
}

}  // namespace
}  // namespace shadowlab::compare
