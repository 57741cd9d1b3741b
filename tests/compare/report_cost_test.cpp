// The report's cost-model section and cost-duality plots (report_html_cost.cpp,
// report_cost_plots.cpp) on the synthetic document with IZB work counters added.

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "apps/compare/cost_model.h"
#include "apps/compare/report.h"
#include "apps/compare/report_data.h"
#include "report_document.h"

namespace shadowlab::compare {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

void writeWithImages(const nlohmann::json& results, const fs::path& dir) {
    testing::writeReferencedImages(results, dir);
    writeReport(results, dir);
}

// IZB runs with work counters: results.json's cost model becomes a table per technique, and each
// view with two or more such runs gets a cost-duality plot whose data names the paired density.
TEST(Report, CostModelTableAndCostDualityPlots) {
    nlohmann::json results = testing::syntheticResults(true);
    double k = 1.0;
    for (auto& run : results["runs"]) {
        if (run["technique"] != "izb" || run["failed"].get<bool>()) continue;
        const double ms = run["timing"]["technique_ms"];
        run["counters"] = {{"triangles_drawn", 1000 * k},
                           {"traverse_fragments", 5e4 * ms},
                           {"simt_steps_w32", 2e5 * ms + 1e4 * k},
                           {"simt_steps_wN", 2e5 * ms},
                           {"subgroup_size", 32},
                           {"samples_inserted", 3000 * k}};
        k += 1.0;
    }
    results["runs"][1]["duality_with"] = "r0004-casc";
    results["runs"][4]["counters"]["mean_texel_density"] = 2.25;
    results["cost_model"] = costModel(results);
    ASSERT_EQ(results["cost_model"].size(), 1u);
    TempDir dir;
    writeWithImages(results, dir.path());

    const std::string html = readFile(dir.path() / "index.html");
    const size_t section = html.find("<section id=\"cost-model\">");
    ASSERT_NE(section, std::string::npos);
    EXPECT_GT(section, html.find("<section id=\"duality\">"));
    EXPECT_TRUE(contains(html, "href=\"#cost-model\""));
    const std::string part = html.substr(section);
    EXPECT_TRUE(contains(part, "<table class=\"cost-model\">"));
    EXPECT_TRUE(contains(part, "izb on Test GPU &lt;synthetic&gt;, subgroup size 32"));
    EXPECT_TRUE(contains(part, "non-negative least squares"));
    for (const char* feature : kCostFeatures)
        EXPECT_TRUE(contains(part, std::string("<th>") + feature + "<br>ns per unit</th>"));
    // One row per fit: the technique's time and its three passes, each with a coefficient per
    // feature in ns (ms * 1e6).
    for (const char* pass : {"technique", "izb.cull", "izb.traverse", "izb.resolve"})
        EXPECT_TRUE(contains(part, std::string("<tr><td>") + pass + "</td>")) << pass;
    const double ns =
        results["cost_model"][0]["fits"][0]["coefficients"]["traverse_fragments"].get<double>() *
        1e6;
    EXPECT_TRUE(contains(part, formatNumber(ns, 4))) << ns;

    for (const char* view : {"v0", "v1", "v2"}) {
        const fs::path base = dir.path() / "plots" / (std::string("cost_duality_") + view);
        EXPECT_TRUE(fs::is_regular_file(fs::path(base) += ".gp")) << view;
        EXPECT_TRUE(contains(readFile(fs::path(base) += ".svg"), "</svg>")) << view;
        EXPECT_TRUE(contains(part, "src=\"plots/cost_duality_" + std::string(view) + ".svg\""));
    }
    // v0: two IZB runs, relative to the first; the paired run's density is in the data.
    const std::string data = readFile(dir.path() / "plots" / "cost_duality_v0.dat");
    EXPECT_TRUE(contains(data, "duality_with r0004-casc")) << data;
    EXPECT_TRUE(contains(data, "\n0 410000 2 1 1 2.25\n")) << data;
    EXPECT_TRUE(contains(data, "\n1 220000 1 ")) << data;
    EXPECT_TRUE(contains(data, " 0.5 -\n")) << data;

    // Without the counters: neither.
    TempDir plain;
    writeWithImages(testing::syntheticResults(true), plain.path());
    EXPECT_FALSE(contains(readFile(plain.path() / "index.html"), "cost-model"));
    EXPECT_FALSE(fs::exists(plain.path() / "plots" / "cost_duality_v0.svg"));
}

}  // namespace
}  // namespace shadowlab::compare
