// The report's cost-model section and cost-duality plots (report_html_cost.cpp,
// report_cost_plots.cpp) on the synthetic document with IZB work counters added, and a declared
// study's tables (studies.cpp: the IZB's layers and hot spot) on a small hand-made document.

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "apps/compare/cost_model.h"
#include "apps/compare/report.h"
#include "apps/compare/report_data.h"
#include "apps/compare/studies.h"
#include "report_document.h"

namespace shadowlab::compare {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

using testing::contains;
using testing::readFile;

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

// An IZB run of the hand-made document: `params` over the IZB's defaults, the three counters
// the comparison divides (a negative value leaves that counter out) and the cost model's others.
nlohmann::json izbRun(const std::string& id, const std::string& view, const std::string& label,
                      const std::map<std::string, std::string>& params, double steps,
                      double triangles, double fragments, double ms, int spp = 1) {
    nlohmann::json run = testing::detail::run(id, view, "izb", "izb", label,
                                              nlohmann::json::object(), ms, 0.01, 1.0);
    run["params"] = {{"izb.grid", "1024"},
                     {"izb.fit", "samples"},
                     {"izb.hotspot", "0"},
                     {"izb.cascades", "1"},
                     {"izb.stats", "false"}};
    for (const auto& [name, value] : params) run["params"][name] = value;
    run["samples_per_pixel"] = spp;
    run["counters"] = nlohmann::json::object();
    const std::pair<const char*, double> counters[] = {{"simt_steps_w32", steps},
                                                       {"triangles_drawn", triangles},
                                                       {"traverse_fragments", fragments}};
    for (const auto& [name, value] : counters) {
        if (value >= 0.0) run["counters"][name] = value;
    }
    // The cost model's other features, so the section also has its fits' table.
    run["counters"]["simt_steps_wN"] = steps;
    run["counters"]["samples_inserted"] = 3000.0 * ms;
    return run;
}

// A study as the IZB declares its layers and hot spot (techniques/izb/izb_info.cpp), written
// here so that the report's tests need no technique.
nlohmann::json layerStudy() {
    using Op = shadow::ParamTest::Op;
    const shadow::StudyDecl study{
        "layer_reduction",
        "Layers and hot spot",
        "Against one grid fitted to the samples (izb.fit=samples): the claim.",
        {{"fit", Op::Equal, "samples"}, {"hotspot", Op::Equal, "0"}},
        {{"fit", Op::Equal, "cascades"}, {"hotspot", Op::NotEqual, "0"}},
        {"grid"},
        {"fit", "cascades", "hotspot"},
        {"simt_steps_w32", "warp_steps"},
        {{"triangles_drawn", "triangles"}, {"traverse_fragments", "fragments"}}};
    return nlohmann::json::array({shadow::toJson("izb", study)});
}

// v0 at 1 spp: a first fit=samples run on another grid (not the baseline: most runs use 1024),
// the baseline, a layered and a hot-spot run that compare, and runs that must not (other grid,
// neither layers nor hot spot, a counter missing, failed, not the IZB). v0 at 32 spp: its own
// baseline, one ratio undefined. v1: layers but no baseline, so no table.
nlohmann::json layerDocument() {
    using nlohmann::json;
    json runs = json::array();
    runs.push_back(izbRun("a-512", "v0", "izb-fit fit=samples grid=512", {{"izb.grid", "512"}}, 9e5,
                          900, 4e4, 1.5));
    runs.push_back(izbRun("b-base", "v0", "izb fit=samples", {}, 1e6, 1000, 5e4, 2.0));
    runs.push_back(izbRun("c-layers", "v0", "izb-layers izb.cascades=2",
                          {{"izb.fit", "cascades"}, {"izb.cascades", "2"}}, 4e5, 1100, 6e4, 1.5));
    runs.push_back(izbRun("d-hot", "v0", "izb-hot izb.hotspot=2", {{"izb.hotspot", "2"}}, 8e5, 1000,
                          5.1e4, 1.8));
    runs.push_back(izbRun("e-layers512", "v0", "izb-layers grid=512",
                          {{"izb.fit", "cascades"}, {"izb.grid", "512"}}, 3e5, 800, 3e4, 1.0));
    runs.push_back(
        izbRun("f-scene", "v0", "izb fit=scene", {{"izb.fit", "scene"}}, 7e5, 1000, 5e4, 1.7));
    runs.push_back(izbRun("g-nofrag", "v0", "izb-hot no fragments", {{"izb.hotspot", "16"}}, 6e5,
                          1000, -1.0, 1.6));
    json failed = izbRun("h-failed", "v0", "izb-layers failed", {{"izb.fit", "cascades"}}, 1e5, 100,
                         1e4, 1.0);
    failed["failed"] = true;
    runs.push_back(failed);
    runs.push_back(testing::detail::run("i-sm", "v0", "shadowmap", "shadowmap", "shadowmap",
                                        json::object(), 0.5, 0.03, 1.0));
    runs.push_back(izbRun("j-base32", "v0", "izb32", {{"izb.spp", "32"}}, 2e6, 1000, 1e5, 4.0, 32));
    runs.push_back(izbRun("k-layers32", "v0", "izb32-layers izb.cascades=4",
                          {{"izb.spp", "32"}, {"izb.fit", "cascades"}, {"izb.cascades", "4"}}, 5e5,
                          2000, 1e5, 3.0, 32));
    runs.push_back(izbRun("l-hot32", "v0", "izb32-hot", {{"izb.spp", "32"}, {"izb.hotspot", "2"}},
                          0, 1000, 1.5e5, 4.4, 32));
    runs.push_back(izbRun("m-v1-layers", "v1", "izb-layers izb.cascades=2",
                          {{"izb.fit", "cascades"}, {"izb.cascades", "2"}}, 4e5, 1100, 6e4, 1.5));
    runs.push_back(izbRun("n-v1-hot", "v1", "izb-hot izb.hotspot=2", {{"izb.hotspot", "2"}}, 8e5,
                          1000, 5.1e4, 1.8));
    for (size_t i = 0; i < runs.size(); ++i) runs[i]["index"] = i;
    return {{"format", "shadowlab-compare-1"},
            {"header", {{"device", "Test GPU"}, {"sweep", "layers.json"}}},
            {"total", runs.size()},
            {"done", runs.size()},
            {"failed", 1},
            {"complete", true},
            {"views", json::array({testing::detail::view("v0", "boxes", 64, 48, 1200),
                                   testing::detail::view("v1", "city", 64, 48, 250000)})},
            {"runs", runs},
            {"studies", layerStudy()}};
}

TEST(Report, StudyRowsAndRatios) {
    const nlohmann::json results = layerDocument();
    const ReportIndex index = indexResults(results);
    const std::vector<Study> all = studies(index);
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(all[0].technique, "izb");
    const std::vector<StudyGroup>& groups = all[0].groups;
    ASSERT_EQ(groups.size(), 2u);

    const StudyGroup& one = groups[0];
    EXPECT_EQ(textAt(*one.view, {"id"}), "v0");
    EXPECT_EQ(one.samplesPerPixel, 1.0);
    EXPECT_EQ(textAt(*one.baseline, {"id"}), "b-base");
    ASSERT_EQ(one.rows.size(), 2u);
    EXPECT_EQ(textAt(*one.rows[0].run, {"id"}), "c-layers");
    EXPECT_DOUBLE_EQ(*one.rows[0].cut, 2.5);
    EXPECT_DOUBLE_EQ(*one.rows[0].ratios[0], 1.1);
    EXPECT_DOUBLE_EQ(*one.rows[0].ratios[1], 1.2);
    EXPECT_DOUBLE_EQ(*one.rows[0].time, 0.75);
    EXPECT_EQ(textAt(*one.rows[1].run, {"id"}), "d-hot");
    EXPECT_DOUBLE_EQ(*one.rows[1].cut, 1.25);
    EXPECT_DOUBLE_EQ(*one.rows[1].ratios[0], 1.0);
    EXPECT_DOUBLE_EQ(*one.rows[1].ratios[1], 1.02);
    EXPECT_DOUBLE_EQ(*one.rows[1].time, 0.9);

    const StudyGroup& many = groups[1];
    EXPECT_EQ(many.samplesPerPixel, 32.0);
    EXPECT_EQ(textAt(*many.baseline, {"id"}), "j-base32");
    ASSERT_EQ(many.rows.size(), 2u);
    EXPECT_DOUBLE_EQ(*many.rows[0].cut, 4.0);
    EXPECT_DOUBLE_EQ(*many.rows[0].ratios[0], 2.0);
    EXPECT_DOUBLE_EQ(*many.rows[0].ratios[1], 1.0);
    EXPECT_DOUBLE_EQ(*many.rows[0].time, 0.75);
    EXPECT_FALSE(many.rows[1].cut.has_value());  // no steps to divide by
    EXPECT_DOUBLE_EQ(*many.rows[1].ratios[1], 1.5);
}

// The same rows on the page (2 decimals and "x", one table per view and spp, below the fits'
// tables and above the cost-duality plots) and in layer_reduction.csv (full precision).
TEST(Report, StudyTablesAndCsv) {
    nlohmann::json results = layerDocument();
    results["cost_model"] = costModel(results);
    TempDir dir;
    writeWithImages(results, dir.path());

    const std::string html = readFile(dir.path() / "index.html");
    const size_t section = html.find("<section id=\"cost-model\">");
    ASSERT_NE(section, std::string::npos);
    const std::string part = html.substr(section);
    const size_t layers = part.find("<h3 id=\"layer-reduction\">Layers and hot spot</h3>");
    ASSERT_NE(layers, std::string::npos);
    EXPECT_GT(layers, part.find("<table class=\"cost-model\">"));
    EXPECT_LT(layers, part.find("<h3>Cost duality</h3>"));
    EXPECT_TRUE(contains(
        part, "<p>Against one grid fitted to the samples (izb.fit=samples): the claim.</p>"));
    EXPECT_TRUE(contains(part,
                         "<th>warp steps cut<br>baseline / run</th><th>triangles<br>run / "
                         "baseline</th><th>fragments<br>run / baseline</th>"));
    const std::string head1 =
        "<h4>v0 boxes 64x48, 1 sample per pixel: against izb fit=samples (izb.grid=1024)</h4>";
    const std::string head32 =
        "<h4>v0 boxes 64x48, 32 samples per pixel: against izb32 (izb.grid=1024)</h4>";
    ASSERT_TRUE(contains(part, head1)) << part;
    ASSERT_TRUE(contains(part, head32)) << part;
    EXPECT_LT(part.find(head1), part.find(head32));
    EXPECT_FALSE(contains(part, "<h4>v1"));
    const auto row = [](const std::string& label, const std::string& cells) {
        return "<tr><td class=\"label\">" + label + "</td>" + cells + "</tr>";
    };
    const auto num = [](const char* v) { return std::string("<td class=\"num\">") + v + "</td>"; };
    EXPECT_TRUE(contains(part, row("izb-layers izb.cascades=2",
                                   num("2.50x") + num("1.10x") + num("1.20x") + num("0.75x"))));
    EXPECT_TRUE(contains(part, row("izb-hot izb.hotspot=2",
                                   num("1.25x") + num("1.00x") + num("1.02x") + num("0.90x"))));
    EXPECT_TRUE(contains(part, row("izb32-layers izb.cascades=4",
                                   num("4.00x") + num("2.00x") + num("1.00x") + num("0.75x"))));
    EXPECT_TRUE(contains(
        part, row("izb32-hot", num("&ndash;") + num("1.00x") + num("1.50x") + num("1.10x"))));
    // Only the four rows: not the other grid, fit=scene, a missing counter, a failed run.
    const std::string tables = part.substr(layers, part.find("<h3>Cost duality</h3>") - layers);
    size_t rows = 0;
    for (size_t at = tables.find("<tr><td"); at != std::string::npos;
         at = tables.find("<tr><td", at + 1)) {
        ++rows;
    }
    EXPECT_EQ(rows, 4u) << tables;
    EXPECT_TRUE(contains(html, "<a href=\"layer_reduction.csv\">layer_reduction.csv</a>"));

    const std::string csv = readFile(dir.path() / "layer_reduction.csv");
    EXPECT_TRUE(csv.starts_with("view_id,samples_per_pixel,baseline_id,baseline_label,id,label,"))
        << csv;
    EXPECT_TRUE(contains(csv,
                         "\r\nv0,1,b-base,izb fit=samples,c-layers,izb-layers izb.cascades=2,"
                         "1024,cascades,2,0,1000000,400000,2.5,1.1,1.2,0.75\r\n"))
        << csv;
    EXPECT_TRUE(contains(csv,
                         "\r\nv0,32,j-base32,izb32,l-hot32,izb32-hot,1024,samples,1,2,"
                         "2000000,0,,1,1.5,1.1\r\n"))
        << csv;
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // the header and four rows

    // No IZB run to compare: no tables, no link, a header-only CSV (no stale rows).
    nlohmann::json plain = testing::syntheticResults(true);
    plain["studies"] = layerStudy();
    writeWithImages(plain, dir.path());
    EXPECT_FALSE(contains(readFile(dir.path() / "index.html"), "layer-reduction"));
    const std::string plainCsv = readFile(dir.path() / "layer_reduction.csv");
    EXPECT_EQ(std::count(plainCsv.begin(), plainCsv.end(), '\n'), 1) << plainCsv;
}

}  // namespace
}  // namespace shadowlab::compare
