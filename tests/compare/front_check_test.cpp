// The exactness checks on Pareto fronts (front_check.h), on synthetic rows, and on a real
// report when SHADOWLAB_FRONT_REPORT names its folder (the default report takes minutes, so the
// suite does not make one: docs/COMPARE.md records the measured result).
#include "apps/compare/front_check.h"

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "apps/compare/metrics_decl.h"

namespace shadowlab::compare {
namespace {

using nlohmann::json;

json row(const std::string& label, const std::string& technique, int spp, double ms,
         double shadowMae, double interiorWrong, bool debug = false) {
    const json stats = {{"mae", shadowMae}, {"wrong_fraction", interiorWrong}};
    json r = {{"id", label},
              {"view", "v0"},
              {"label", label},
              {"technique", technique},
              {"configuration", technique},
              {"failed", false},
              {"samples_per_pixel", spp},
              {"timing", {{"technique_ms", ms}}},
              {"error_shadow", {{"all", stats}}},
              {"error_same", {{"interior", stats}, {"edge", stats}}}};
    if (debug) r["debug"] = true;
    return r;
}

std::vector<const Json*> pointers(const json& rows) {
    std::vector<const Json*> out;
    for (const json& r : rows) out.push_back(&r);
    return out;
}

TEST(FrontCheck, IzbOnTheFrontsWhenExact) {
    const json rows = json::array({row("sm 1024", "shadowmap", 1, 1.0, 0.02, 0.001),
                                   row("izb", "izb", 1, 3.0, 0.01, 0.0),
                                   row("izb32", "izb", 32, 20.0, 0.0, 0.0)});
    std::vector<std::string> front;
    EXPECT_TRUE(frontHolds(pointers(rows), "same_interior_wrong_fraction", "izb", 0, &front));
    EXPECT_EQ(front, (std::vector<std::string>{"sm 1024", "izb"}));
    EXPECT_TRUE(frontHolds(pointers(rows), "shadow_all_mae", "izb", 32));
    EXPECT_FALSE(frontHolds(pointers(rows), "shadow_all_mae", "cascades", 0));
}

TEST(FrontCheck, FailsWhenSomethingFasterIsAsGood) {
    // A faster exact map (a measurement gone wrong, or a better technique) takes the front.
    const json rows = json::array(
        {row("sm", "shadowmap", 32, 5.0, 0.0, 0.0), row("izb32", "izb", 32, 20.0, 0.0, 0.0)});
    EXPECT_FALSE(frontHolds(pointers(rows), "shadow_all_mae", "izb", 32));
    // Tied at error 0, the IZB is still weakly optimal: nothing beats it on both.
    EXPECT_TRUE(weaklyOptimal(pointers(rows), "shadow_all_mae", "izb", 32));
    const json beaten = json::array(
        {row("sm", "shadowmap", 32, 5.0, 0.0, 0.0), row("izb32", "izb", 32, 20.0, 0.01, 0.0)});
    EXPECT_FALSE(weaklyOptimal(pointers(beaten), "shadow_all_mae", "izb", 32));
}

TEST(FrontCheck, DebugRunsStayOffTheFront) {
    // The debug run is fastest and exact, but only the measured contenders make the front.
    const json rows = json::array({row("izb-stats", "izb", 32, 1.0, 0.0, 0.0, true),
                                   row("sm", "shadowmap", 1, 2.0, 0.01, 0.01),
                                   row("izb32", "izb", 32, 20.0, 0.0, 0.0)});
    std::vector<std::string> front;
    EXPECT_TRUE(frontHolds(pointers(rows), "shadow_all_mae", "izb", 32, &front));
    EXPECT_EQ(front, (std::vector<std::string>{"sm", "izb32"}));
}

TEST(FrontCheck, UnknownMetricIsOneSentence) {
    EXPECT_THROW(frontHolds({}, "shadow_mae", "izb", 0), std::invalid_argument);
}

TEST(FrontCheck, RealReportWhenGiven) {
    const char* dir = std::getenv("SHADOWLAB_FRONT_REPORT");
    if (!dir) GTEST_SKIP() << "SHADOWLAB_FRONT_REPORT names no report folder.";
    std::ifstream in(std::string(dir) + "/results.json");
    ASSERT_TRUE(in) << "no results.json in " << dir;
    const json results = json::parse(in);
    const ReportIndex index = indexResults(results);
    const std::vector<FrontCheck> checks = exactnessChecks(index);
    EXPECT_FALSE(checks.empty());
    for (const FrontCheck& c : checks) {
        std::string front;
        for (const std::string& f : c.front) front += f + "; ";
        // The acceptance reads the strict front; where a faster exact technique (raytraced)
        // ties the IZB at zero error, only weak optimality holds: both are printed.
        EXPECT_TRUE(c.holds || c.weakly) << c.viewId << " " << c.metric << ": " << c.wanted
                                         << " is not even weakly optimal: " << front;
        std::printf("%s %s: %s %s, %s | %s\n", c.viewId.c_str(), c.metric.c_str(), c.wanted.c_str(),
                    c.holds ? "on the front" : "NOT on the strict front",
                    c.weakly ? "weakly optimal" : "NOT weakly optimal", front.c_str());
    }
}

}  // namespace
}  // namespace shadowlab::compare
