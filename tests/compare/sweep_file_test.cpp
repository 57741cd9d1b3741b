// Sweep files: parsing, validation against the parameter declarations, expansion into runs.

#include "apps/compare/sweep_file.h"

#include <set>

#include <gtest/gtest.h>

#include "framework/shadow/registry.h"

namespace shadowlab::compare {
namespace {

using Json = nlohmann::ordered_json;

Sweep parse(const std::string& text) {
    return parseSweep(Json::parse(text), "test.json", ".");
}

std::string refusal(const std::string& text) {
    try {
        parse(text);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "accepted";
}

TEST(SweepFile, ExpandsTheCartesianProductInFileOrder) {
    const Plan plan = expandSweep(parse(R"({
        "scenes": ["default"], "sizes": ["64x32", "32x16"], "frames": 2, "warmup": 0,
        "configurations": [
          {"name": "a", "technique": "shadowmap", "set": {"shadowmap.kernel": 5},
           "sweep": {"shadowmap.resolution": [512, 1024], "filter": ["hard", "pcf", "evsm"]}},
          {"technique": "izb"}]})"));
    ASSERT_EQ(plan.views.size(), 2u);
    EXPECT_EQ(plan.views[1].width, 32u);
    ASSERT_EQ(plan.runs.size(), 2u * (2 * 3 + 1));
    // The last range varies fastest; the fixed value and the defaults are in every run.
    EXPECT_EQ(plan.runs[0].label, "a resolution=512 filter=hard");
    EXPECT_EQ(plan.runs[1].label, "a resolution=512 filter=pcf");
    EXPECT_EQ(plan.runs[3].label, "a resolution=1024 filter=hard");
    EXPECT_EQ(plan.runs[3].params.at("shadowmap.kernel"), "5");
    EXPECT_EQ(plan.runs[3].params.at("shadowmap.bias_slope"), "1.5");
    EXPECT_EQ(plan.runs[6].label, "izb");
    EXPECT_EQ(plan.runs[6].configuration, "izb");
    EXPECT_EQ(plan.runs[7].view, 1u);
    std::set<std::string> ids;
    for (size_t i = 0; i < plan.runs.size(); ++i) {
        EXPECT_EQ(plan.runs[i].index, i);
        ids.insert(plan.runs[i].id);
    }
    EXPECT_EQ(ids.size(), plan.runs.size());
    EXPECT_EQ(plan.hash.size(), 16u);
}

// Values as the command line takes them: a JSON number for a numeric enum, every spelling of a
// boolean; each stored in its canonical text.
TEST(SweepFile, NumbersForNumericEnumsAndBooleanSpellings) {
    const Sweep s = parse(R"({"scenes": ["default"], "configurations": [
          {"technique": "izb", "set": {"izb.spp": 32, "izb.cull": "no"},
           "sweep": {"izb.nlcull": ["yes", 0, "on", false]}}]})");
    ASSERT_EQ(s.entries.size(), 1u);
    EXPECT_EQ(s.entries[0].sets, (std::vector<std::pair<std::string, std::string>>{
                                     {"izb.spp", "32"}, {"izb.cull", "false"}}));
    ASSERT_EQ(s.entries[0].ranges.size(), 1u);
    EXPECT_EQ(s.entries[0].ranges[0].second,
              (std::vector<std::string>{"true", "false", "true", "false"}));
}

TEST(SweepFile, IdsDependOnTheirOwnRunOnly) {
    const char* base = R"({"scenes": ["default"], "configurations": [
        {"name": "a", "technique": "shadowmap", "sweep": {"shadowmap.resolution": [%s]}},
        {"name": "b", "technique": "izb", "set": {"izb.grid": 256}}]})";
    char one[512], two[512];
    std::snprintf(one, sizeof one, base, "512, 1024");
    std::snprintf(two, sizeof two, base, "512, 2048");
    const Plan a = expandSweep(parse(one)), b = expandSweep(parse(two));
    EXPECT_EQ(a.runs[0].id, b.runs[0].id);  // unchanged run: its results stay reusable
    EXPECT_NE(a.runs[1].id, b.runs[1].id);
    EXPECT_EQ(a.runs[2].id, b.runs[2].id);
    EXPECT_NE(a.hash, b.hash);
    EXPECT_EQ(expandSweep(parse(one)).hash, a.hash);  // deterministic
}

TEST(SweepFile, RefusesBadInputNamingTheFileAndTheProblem) {
    EXPECT_NE(refusal(R"({"scenes": ["default"], "configurations": [{"technique": "nope"}]})")
                  .find("nope"),
              std::string::npos);
    const std::string range = refusal(R"({"scenes": ["default"], "configurations": [
        {"technique": "izb", "sweep": {"izb.grid": [16]}}]})");
    EXPECT_NE(range.find("test.json"), std::string::npos) << range;
    EXPECT_NE(range.find("64..8192"), std::string::npos) << range;
    EXPECT_NE(refusal(R"({"scenes": ["default"], "configurations": [
        {"technique": "izb", "set": {"izb.nonsense": 1}}]})")
                  .find("nonsense"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["default"], "colours": 1, "configurations": [
        {"technique": "izb"}]})")
                  .find("unknown key \"colours\""),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["/no/such/scene.json"], "configurations": [
        {"technique": "izb"}]})")
                  .find("does not exist"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["default"], "sizes": ["0x10"], "configurations": [
        {"technique": "izb"}]})")
                  .find("0x10"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["default"], "configurations": [
        {"name": "x", "technique": "izb"}, {"name": "x", "technique": "shadowmap"}]})")
                  .find("two configurations"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["default"], "configurations": [
        {"technique": "izb", "sweep": {"izb.grid": []}}]})")
                  .find("non-empty"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": [], "configurations": [{"technique": "izb"}]})").find("scenes"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["default"], "frames": 0, "configurations": [
        {"technique": "izb"}]})")
                  .find("frames"),
              std::string::npos);
    EXPECT_THROW(readSweepFile("/no/such/sweep.json"), std::invalid_argument);
}

// A scene may be a sequence: its views carry it, it enters the run ids (a still view's ids are
// what they were without the key), and bad values are refused with the file named.
TEST(SweepFile, SequencesParseIntoTheirViewsAndBadOnesAreRefused) {
    const Plan plan = expandSweep(parse(R"({"scenes": ["default",
        {"path": "default", "sequence": {"frames": 12, "fps": 24, "sun_degrees_per_second": -3}}],
        "configurations": [{"technique": "izb"}]})"));
    ASSERT_EQ(plan.views.size(), 2u);
    EXPECT_EQ(plan.views[0].sequence.frames, 0);
    EXPECT_EQ(plan.views[1].sequence, (SequenceSpec{12, 24.0, -3.0}));
    EXPECT_NE(plan.runs[0].id.substr(6), plan.runs[1].id.substr(6));
    const Plan still =
        expandSweep(parse(R"({"scenes": ["default"], "configurations": [{"technique": "izb"}]})"));
    EXPECT_EQ(still.runs[0].id, plan.runs[0].id);
    for (const char* bad : {R"({"frames": 1})", R"({"fps": 30})", R"({"frames": 4, "fps": 0})",
                            R"({"frames": 4, "fps": "30"})", R"({"frames": 4, "speed": 1})",
                            R"({"frames": 4, "sun_degrees_per_second": 1e9})", R"(12)"}) {
        const std::string why =
            refusal(std::string(R"({"scenes": [{"path": "default", "sequence": )") + bad +
                    R"(}], "configurations": [{"technique": "izb"}]})");
        EXPECT_NE(why.find("test.json"), std::string::npos) << bad << ": " << why;
        EXPECT_NE(why.find("sequence"), std::string::npos) << bad << ": " << why;
    }
}

TEST(SweepFile, AGroundForcedOnOrOffIsAViewOfItsOwn) {
    const Plan plan = expandSweep(parse(R"({"scenes": ["default",
        {"path": "default", "ground": true}, {"path": "default", "ground": false}],
        "configurations": [{"technique": "izb"}]})"));
    ASSERT_EQ(plan.views.size(), 3u);
    EXPECT_EQ(plan.views[0].ground, scene::GroundChoice::SceneDefault);
    EXPECT_EQ(plan.views[1].ground, scene::GroundChoice::On);
    EXPECT_EQ(plan.views[2].ground, scene::GroundChoice::Off);
    const std::set<std::string> ids = {plan.runs[0].id.substr(6), plan.runs[1].id.substr(6),
                                       plan.runs[2].id.substr(6)};
    EXPECT_EQ(ids.size(), 3u);
    const std::string why = refusal(
        R"({"scenes": [{"path": "default", "ground": "no"}], "configurations": [{"technique": "izb"}]})");
    EXPECT_NE(why.find("\"ground\" must be true or false"), std::string::npos) << why;
}

TEST(SweepFile, DefaultSweepCoversEveryTechnique) {
    const Plan plan = expandSweep(defaultSweep());
    std::set<std::string> techniques;
    for (const RunSpec& r : plan.runs) techniques.insert(r.technique);
    for (const shadow::TechniqueInfo* t : shadow::Registry::instance().all()) {
        if (t->name == shadow::kJudgeTechnique) continue;  // every run is compared with it
        EXPECT_TRUE(techniques.count(t->name)) << t->name;
    }
    EXPECT_GE(plan.views.size(), 1u);
    EXPECT_EQ(plan.sweep.source, "built-in");
}

TEST(SweepFile, DualityPairsTheKthCombinations) {
    const Plan plan = expandSweep(parse(R"({
        "scenes": ["default"], "sizes": ["64x32", "32x16"],
        "configurations": [
          {"name": "lists", "technique": "izb", "set": {"izb.stats": true, "izb.fit": "cascades"},
           "sweep": {"izb.cascades": [1, 2]}, "duality": "maps"},
          {"name": "maps", "technique": "cascades", "set": {"cascades.stats": true},
           "sweep": {"cascades.count": [1, 2]}}]})"));
    ASSERT_EQ(plan.runs.size(), 8u);
    for (size_t v = 0; v < 2; ++v) {
        const size_t base = v * 4;
        EXPECT_EQ(plan.runs[base + 0].dualityWith, plan.runs[base + 2].id);
        EXPECT_EQ(plan.runs[base + 1].dualityWith, plan.runs[base + 3].id);
        EXPECT_TRUE(plan.runs[base + 2].dualityWith.empty());
    }
    EXPECT_NE(refusal(R"({"scenes": ["default"], "configurations": [
        {"name": "a", "technique": "izb", "duality": "nobody"}]})")
                  .find("nobody"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["default"], "configurations": [
        {"name": "a", "technique": "izb", "sweep": {"izb.grid": [128, 256]}, "duality": "b"},
        {"name": "b", "technique": "shadowmap"}]})")
                  .find("different numbers of combinations (2 and 1)"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["default"], "configurations": [
        {"name": "a", "technique": "izb", "duality": "a"}]})")
                  .find("another configuration"),
              std::string::npos);
}

// Instrumentation runs: "debug" as given, else on when the technique's stats parameter is.
TEST(SweepFile, DebugMarksInstrumentationRuns) {
    const Plan plan = expandSweep(parse(R"({
        "scenes": ["default"], "sizes": ["64x32"],
        "configurations": [
          {"name": "stats", "technique": "izb", "set": {"izb.stats": true}},
          {"name": "plain", "technique": "izb"},
          {"name": "declared", "technique": "shadowmap", "debug": true},
          {"name": "stats-timed", "technique": "cascades", "set": {"cascades.stats": true},
           "debug": false}]})"));
    ASSERT_EQ(plan.runs.size(), 4u);
    EXPECT_TRUE(plan.runs[0].debug);
    EXPECT_FALSE(plan.runs[1].debug);
    EXPECT_TRUE(plan.runs[2].debug);
    EXPECT_FALSE(plan.runs[3].debug);
    // Not part of a run's identity: the ids stay those of a sweep without the key.
    const Plan without = expandSweep(parse(R"({
        "scenes": ["default"], "sizes": ["64x32"],
        "configurations": [{"name": "declared", "technique": "shadowmap"}]})"));
    EXPECT_EQ(without.runs[0].id.substr(6), plan.runs[2].id.substr(6));
    EXPECT_NE(refusal(R"({"scenes": ["default"], "configurations": [
        {"name": "a", "technique": "izb", "debug": "yes"}]})")
                  .find("\"debug\" of 'a' must be true or false"),
              std::string::npos);
}

// A configuration's "scenes" limits it to those views; the names are checked against the
// sweep's scenes before anything runs.
TEST(SweepFile, ConfigurationScenesLimitWhereItRuns) {
    const std::string foliage = std::string(SHADOWLAB_SOURCE_DIR) + "/assets/scenes/foliage.json";
    const Plan plan = expandSweep(parseSweep(Json::parse(R"({
        "scenes": ["default", ")" + foliage + R"("], "sizes": ["64x32"],
        "configurations": [
          {"name": "every", "technique": "shadowmap"},
          {"name": "alpha", "technique": "izb", "set": {"izb.alpha": "fragment"},
           "sweep": {"izb.spp": ["1", "32"]}, "scenes": [")" +
                                                         foliage + R"("]}]})"),
                                             "test.json", "."));
    ASSERT_EQ(plan.views.size(), 2u);
    ASSERT_EQ(plan.runs.size(), 1u + 3u);
    EXPECT_EQ(plan.runs[0].configuration, "every");
    EXPECT_EQ(plan.runs[0].view, 0u);
    for (size_t i = 1; i < 4; ++i) EXPECT_EQ(plan.runs[i].view, 1u) << i;
    EXPECT_EQ(plan.runs[2].label, "alpha spp=1");
    EXPECT_NE(refusal(R"({"scenes": ["default"], "configurations": [
        {"name": "a", "technique": "izb", "scenes": ["nowhere.json"]}]})")
                  .find("'nowhere.json', which is not one of the sweep's scenes"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["default"], "configurations": [
        {"name": "a", "technique": "izb", "scenes": []}]})")
                  .find("non-empty array"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["default", ")" + foliage + R"("], "configurations": [
        {"name": "a", "technique": "izb", "scenes": ["default"]}]})")
                  .find("no configuration runs on scene"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scenes": ["default", ")" + foliage + R"("], "configurations": [
        {"name": "a", "technique": "izb", "set": {"izb.stats": true}, "duality": "b"},
        {"name": "b", "technique": "cascades", "scenes": ["default"]}]})")
                  .find("same \"scenes\""),
              std::string::npos);
}

TEST(SweepFile, ShippedSweepsAreValid) {
    const std::filesystem::path dir = std::string(SHADOWLAB_SOURCE_DIR) + "/assets/sweeps";
    size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        SCOPED_TRACE(e.path().string());
        const Plan plan = expandSweep(readSweepFile(e.path()));
        EXPECT_GT(plan.runs.size(), 0u);
        ++files;
    }
    EXPECT_GT(files, 0u);
}

TEST(SweepFile, ShardsAreOneBased) {
    EXPECT_EQ(parseShard("1/1"), (std::pair<size_t, size_t>{1, 1}));
    EXPECT_EQ(parseShard("2/3"), (std::pair<size_t, size_t>{2, 3}));
    for (const char* bad : {"0/2", "3/2", "1/0", "1", "a/b", "1/2x", ""})
        EXPECT_THROW(parseShard(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace shadowlab::compare
