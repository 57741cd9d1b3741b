// The metric declarations (apps/compare/metrics_decl.h): the report's metric columns come from
// them, an appended declaration becomes a CSV and a results-table column, an optional one shows
// nowhere without its data, and the report of the declarations is the one written before them.

#include "apps/compare/metrics_decl.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "apps/compare/report.h"
#include "apps/compare/report_csv.h"
#include "apps/compare/report_html.h"
#include "csv_parse.h"
#include "report_document.h"

namespace shadowlab::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using testing::contains;
using testing::readFile;

// Removes the one occurrence of `part` from `text` (a failure when it is not there once).
void eraseOnce(std::string& text, const std::string& part) {
    const size_t at = text.find(part);
    ASSERT_NE(at, std::string::npos) << part;
    EXPECT_EQ(text.find(part, at + 1), std::string::npos) << part;
    text.erase(at, part.size());
}

std::vector<std::string> columnNames(const std::vector<MetricColumn>& columns) {
    std::vector<std::string> names;
    for (const MetricColumn& c : columns) names.push_back(c.name);
    return names;
}

// results.csv and the v0 results table of testing::syntheticResults(true) as the report wrote
// them before the metrics were declared (the CSV's lines without their CRLF), plus the column
// declared since (same_interior_false_lit, CSV only).
const char* const kCsvHeader =
    "id,view_id,scene,view,width,height,triangles,configuration,technique,label,failed,error,"
    "samples_per_pixel,technique_ms,technique_min_ms,technique_max_ms,frame_ms,same_all_mae,"
    "same_interior_wrong_fraction,same_edge_wrong_fraction,truth_all_mae,truth_all_rmse,"
    "truth_edge_mae,truth_interior_mae,same_interior_false_lit,memory_bytes,izb.grid,"
    "shadowmap.filter";
const char* const kCsvIzbRow =
    "r0001-izb1024,v0,boxes,default,64,48,1200,izb,izb,izb izb.grid=1024,false,,1,2.0,1.8,2.6,"
    "3.0,0.002,0.006,0.02,0.004,0.008,0.016,0.004,0.002,3158073,1024,";
const char* const kCsvQuotedRow =
    "r0003-sm,v0,boxes,default,64,48,1200,shadowmap,shadowmap,\"sm \"\"pcf\"\", 3x3 it's \\ok_1\","
    "false,,1,0.5,0.45,0.65,1.5,0.015,0.045,0.15,0.03,0.06,0.12,0.03,0.015,3158073,,pcf";
const char* const kCsvFailedRow =
    "r0005-izb8192,v0,boxes,default,64,48,1200,izb,izb,izb izb.grid=8192,true,izb.grid=8192 "
    "exceeds the device's limit <4096> & cannot run.,,,,,,,,,,,,,,,8192,";
const char* const kTableHead =
    "<thead><tr><th>run</th><th>spp</th><th>technique ms<br>median [min&ndash;max]</th>"
    "<th>frame ms</th><th>truth MAE (antialiased)<br>all</th><th>truth MAE (antialiased)<br>"
    "edge</th><th>truth MAE (antialiased)<br>interior</th><th>same-samples "
    "wrong<br>interior</th><th>same-samples wrong<br>edge</th>"
    "<th>memory MiB</th><th>counters</th></tr></thead>\n";
const char* const kTableIzbRow =
    "<tr><td class=\"label\">izb izb.grid=1024 <span class=\"front\" title=\"on the Pareto front "
    "of same-samples wrong, interior and time (debug runs left out)\">Pareto</span></td><td "
    "class=\"num\">1</td><td class=\"num\">2 <span "
    "class=\"range\">[1.8&ndash;2.6]</span></td><td class=\"num\">3</td><td class=\"num\">0.004"
    "</td><td class=\"num\">0.016</td><td class=\"num\">0.004</td><td class=\"num\">0.6&nbsp;%"
    "</td><td class=\"num\">2&nbsp;%</td><td class=\"num\">3.01</td><td class=\"counters\">"
    "<details><summary>2 counters</summary>list_max=12, texels=4096.5</details></td></tr>\n";
const char* const kTableFailedRow =
    "<tr><td class=\"label\">izb izb.grid=8192</td><td colspan=\"10\" class=\"error\">failed: "
    "izb.grid=8192 exceeds the device&#39;s limit &lt;4096&gt; &amp; cannot run.</td></tr>\n";

TEST(MetricDecls, DeclareTheReportsColumns) {
    EXPECT_NO_THROW(checkMetricDecls(metricDecls()));
    EXPECT_EQ(columnNames(metricColumns(metricDecls())),
              (std::vector<std::string>{"truth_all_mae",
                                        "truth_edge_mae",
                                        "truth_interior_mae",
                                        "shadow_all_mae",
                                        "shadow_edge_mae",
                                        "shadow_interior_mae",
                                        "flip_all_mean",
                                        "flip_edge_mean",
                                        "flip_interior_mean",
                                        "same_interior_wrong_fraction",
                                        "same_edge_wrong_fraction",
                                        "same_interior_false_lit",
                                        "same_all_mae",
                                        "truth_all_rmse",
                                        "flicker_excess",
                                        "flicker_edge",
                                        "flicker_interior",
                                        "flicker_pixels",
                                        "sequence_worst_wrong",
                                        "sequence_truth_mae",
                                        "frame_p95_ms",
                                        "frame_max_ms",
                                        "frame_cv"}));
    const MetricColumn& plotted = errorTimeMetric();
    EXPECT_EQ(plotted.name, "shadow_all_mae");
    EXPECT_EQ(plotted.path, (std::vector<std::string>{"error_shadow", "all", "mae"}));
    std::vector<std::string> plottedNames;
    for (const MetricColumn& c : errorTimeMetrics()) plottedNames.push_back(c.name);
    EXPECT_EQ(plottedNames, (std::vector<std::string>{
                                "shadow_all_mae", "same_interior_wrong_fraction",
                                "same_edge_wrong_fraction", "flip_all_mean", "truth_all_mae"}));
    EXPECT_EQ(errorTimeMetricNamed("flip_all_mean").path,
              (std::vector<std::string>{"flip", "all", "mean"}));
    try {
        errorTimeMetricNamed("flip");
        ADD_FAILURE() << "expected an exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(),
                     "unknown error-time metric 'flip' (known: shadow_all_mae, "
                     "same_interior_wrong_fraction, same_edge_wrong_fraction, flip_all_mean, "
                     "truth_all_mae).");
    }
    const std::vector<MetricColumn> columns = metricColumns(metricDecls());
    const MetricColumn* flicker = findColumn(columns, "flicker_excess");
    ASSERT_NE(flicker, nullptr);
    EXPECT_EQ(flicker->decl->scope, MetricScope::PerSequence);
    EXPECT_EQ(flicker->path, (std::vector<std::string>{"error_sequence", "flicker", "excess"}));
}

TEST(MetricDecls, ReportIsTheOneWrittenBeforeTheDeclarations) {
    const json results = testing::syntheticResults(true);
    const ReportIndex index = indexResults(results);
    const std::string csv = resultsCsv(index);
    const auto line = [&](size_t n) {  // the n-th CRLF-ended line, 0 = the header
        size_t from = 0;
        for (size_t i = 0; i < n; ++i) from = csv.find("\r\n", from) + 2;
        return csv.substr(from, csv.find("\r\n", from) - from);
    };
    EXPECT_EQ(line(0), kCsvHeader);
    EXPECT_EQ(line(2), kCsvIzbRow);
    EXPECT_EQ(line(4), kCsvQuotedRow);
    EXPECT_EQ(line(6), kCsvFailedRow);
    EXPECT_EQ(testing::parseCsv(csv).size(), results["runs"].size() + 1);

    const std::string table = resultsTableHtml(index.runsOf("v0"));
    EXPECT_TRUE(table.starts_with("<div class=\"scroll\"><table class=\"results\">\n")) << table;
    EXPECT_TRUE(contains(table, kTableHead)) << table;
    EXPECT_TRUE(contains(table, kTableIzbRow)) << table;
    EXPECT_TRUE(contains(table, kTableFailedRow)) << table;
}

// The synthetic document with a largest error at all pixels and at edges that differs per run,
// so each value can be found in its row.
json withMaxErrors() {
    json results = testing::syntheticResults(true);
    int i = 0;
    for (json& run : results["runs"]) {
        if (run["failed"].get<bool>()) continue;
        ++i;
        run["error_truth"]["all"]["max"] = 0.61 + 0.01 * i;
        run["error_truth"]["edge"]["max"] = 0.91 + 0.001 * i;
    }
    return results;
}

std::vector<MetricDecl> withTruthMax() {
    std::vector<MetricDecl> decls = metricDecls();
    decls.push_back({.name = "truth_max",
                     .unit = "visibility",
                     .help = "largest visibility error against the truth",
                     .source = "error_truth",
                     .field = "max",
                     .splits = {"all", "edge"},
                     .tableTitle = "truth max",
                     .format = MetricFormat::Number,
                     .digits = 3});
    return decls;
}

TEST(MetricDecls, AppendedDeclarationAddsACsvColumnPerSplit) {
    const json results = withMaxErrors();
    const ReportIndex index = indexResults(results);
    const auto plain = testing::parseCsv(resultsCsv(index));
    auto added = testing::parseCsv(resultsCsv(index, withTruthMax()));
    ASSERT_EQ(added.size(), plain.size());
    const auto& header = added[0];
    const auto at = std::find(header.begin(), header.end(), "truth_all_max");
    ASSERT_NE(at, header.end());
    const size_t column = size_t(at - header.begin());
    // After the metric columns it had, before memory_bytes (the metrics stay one block).
    EXPECT_EQ(header[column - 1], "same_interior_false_lit");
    EXPECT_EQ(header[column + 1], "truth_edge_max");
    EXPECT_EQ(header[column + 2], "memory_bytes");
    for (size_t r = 1; r < added.size(); ++r) {
        const json& run = results["runs"][r - 1];
        const bool failed = run["failed"].get<bool>();
        EXPECT_EQ(added[r][column], failed ? "" : run["error_truth"]["all"]["max"].dump()) << r;
        EXPECT_EQ(added[r][column + 1], failed ? "" : run["error_truth"]["edge"]["max"].dump());
    }
    // Without the two new columns, every row is the one the plain declarations give.
    for (auto& row : added) row.erase(row.begin() + column, row.begin() + column + 2);
    EXPECT_EQ(added, plain);

    const json list = metricsJson(withTruthMax(), index.runs)["metrics"];
    ASSERT_FALSE(list.empty());
    EXPECT_EQ(list.back()["name"], "truth_max");
    EXPECT_EQ(list.back()["columns"], json::array({"truth_all_max", "truth_edge_max"}));
}

TEST(MetricDecls, AppendedDeclarationAddsATableColumnPerSplit) {
    const json results = withMaxErrors();
    const ReportIndex index = indexResults(results);
    const std::vector<const Json*>& runs = index.runsOf("v0");
    std::string table = resultsTableHtml(runs, withTruthMax());
    const std::string headers = "<th>truth max<br>all</th><th>truth max<br>edge</th>";
    EXPECT_TRUE(
        contains(table, "<th>same-samples wrong<br>edge</th>" + headers + "<th>memory MiB</th>"));
    // The izb run (the second successful one): its values between its same-samples wrong edge
    // cell and its memory cell.
    const std::string izbCells = "<td class=\"num\">0.63</td><td class=\"num\">0.912</td>";
    EXPECT_TRUE(contains(
        table, "<td class=\"num\">2&nbsp;%</td>" + izbCells + "<td class=\"num\">3.01</td>"))
        << table;
    EXPECT_TRUE(contains(table, "<td colspan=\"12\" class=\"error\">")) << table;

    // Without the new header, cells and the wider failed row, the table is the plain one.
    eraseOnce(table, headers);
    for (int i = 1; i <= 5; ++i) {
        eraseOnce(table, "<td class=\"num\">" + formatNumber(0.61 + 0.01 * i, 3) +
                             "</td><td class=\"num\">" + formatNumber(0.91 + 0.001 * i, 3) +
                             "</td>");
    }
    eraseOnce(table, "colspan=\"12\"");
    EXPECT_EQ(table.find("colspan=\"10\""), std::string::npos);
    const std::string plain = resultsTableHtml(runs);
    std::string expected = plain;
    eraseOnce(expected, "colspan=\"10\"");
    EXPECT_EQ(table, expected);
}

TEST(MetricDecls, MissingValuesAreEmptyNotZero) {
    json results = withMaxErrors();
    results["runs"][1]["error_truth"]["all"].erase("max");
    results["runs"][1]["error_truth"]["edge"]["max"] = nullptr;  // NaN as a JSON library writes it
    const ReportIndex index = indexResults(results);
    const auto rows = testing::parseCsv(resultsCsv(index, withTruthMax()));
    const auto& header = rows[0];
    const size_t column =
        size_t(std::find(header.begin(), header.end(), "truth_all_max") - header.begin());
    ASSERT_LT(column + 1, header.size());
    EXPECT_EQ(rows[2][column], "");
    EXPECT_EQ(rows[2][column + 1], "");
    const std::string table = resultsTableHtml(index.runsOf("v0"), withTruthMax());
    EXPECT_TRUE(contains(table,
                         "<td class=\"num\">2&nbsp;%</td><td class=\"num\">&ndash;</td>"
                         "<td class=\"num\">&ndash;</td><td class=\"num\">3.01</td>"))
        << table;
}

TEST(MetricDecls, FlickerShowsNowhereWithoutItsData) {
    testing::TempDir dir;
    const json results = testing::syntheticResults(true);
    testing::writeReferencedImages(results, dir.path());
    writeReport(results, dir.path());
    EXPECT_FALSE(contains(readFile(dir.path() / "results.csv"), "flicker"));
    EXPECT_FALSE(contains(readFile(dir.path() / "index.html"), "flicker"));
    const json metrics = json::parse(readFile(dir.path() / "metrics.json"));
    EXPECT_EQ(metrics["format"], "shadowlab-metrics-1");
    EXPECT_FALSE(contains(metrics.dump(), "flicker"));
    ASSERT_EQ(metrics["metrics"].size(), 5u);
    EXPECT_EQ(metrics["metrics"][0]["name"], "truth_mae");
    EXPECT_EQ(metrics["metrics"][0]["columns"],
              json::array({"truth_all_mae", "truth_edge_mae", "truth_interior_mae"}));
    EXPECT_EQ(metrics["metrics"][1]["unit"], "fraction of pixels");
    EXPECT_TRUE(metrics["metrics"][1]["lower_is_better"].get<bool>());
}

TEST(MetricDecls, FlickerShowsWhereARunHasIt) {
    json results = testing::syntheticResults(true);
    results["runs"][1]["error_sequence"] = {
        {"flicker", {{"technique", 0.02}, {"reference", 0.0125}, {"excess", 0.0075}}}};
    const ReportIndex index = indexResults(results);
    const auto rows = testing::parseCsv(resultsCsv(index));
    const auto& header = rows[0];
    const auto at = std::find(header.begin(), header.end(), "flicker_excess");
    ASSERT_NE(at, header.end());
    const size_t column = size_t(at - header.begin());
    EXPECT_EQ(header[column - 1], "same_interior_false_lit");
    for (size_t r = 1; r < rows.size(); ++r) EXPECT_EQ(rows[r][column], r == 2 ? "0.0075" : "");

    // In the table of the view that has it, and only there.
    const std::string v0 = resultsTableHtml(index.runsOf("v0"));
    EXPECT_TRUE(contains(v0, "<th>same-samples wrong<br>edge</th><th>flicker excess</th>"));
    EXPECT_TRUE(contains(v0, "<td class=\"num\">2&nbsp;%</td><td class=\"num\">0.0075</td>"));
    EXPECT_TRUE(contains(v0, "<td colspan=\"11\" class=\"error\">"));
    EXPECT_FALSE(contains(resultsTableHtml(index.runsOf("v1")), "flicker"));

    const json list = metricsJson(metricDecls(), index.runs)["metrics"];
    ASSERT_EQ(list.size(), 6u);
    EXPECT_EQ(list[5]["name"], "flicker_excess");
    EXPECT_EQ(list[5]["scope"], "per_sequence");
    EXPECT_EQ(list[5]["columns"], json::array({"flicker_excess"}));
}

TEST(MetricDecls, BrokenDeclarationsAreRefused) {
    const MetricDecl good = metricDecls().front();
    const auto refused = [&](auto edit) {
        std::vector<MetricDecl> decls = {good};
        edit(decls);
        EXPECT_THROW(checkMetricDecls(decls), std::logic_error);
    };
    refused([](auto& d) { d.push_back(d[0]); });  // the same columns twice
    refused([](auto& d) { d[0].splits = {"all", "corner"}; });
    refused([](auto& d) { d[0].splits = {"edge", "edge"}; });
    refused([](auto& d) { d[0].splits.clear(); });
    refused([](auto& d) { d[0].name = "mae"; });  // no word to put the split after
    refused([](auto& d) { d[0].field.clear(); });
    refused([](auto& d) { d[0].digits = 0; });
    refused([](auto& d) { d[0].scope = MetricScope::PerSequence; });  // with splits
    try {
        checkMetricDecls({good, good});
        ADD_FAILURE() << "expected an exception";
    } catch (const std::logic_error& e) {
        EXPECT_STREQ(e.what(),
                     "metric declaration 'truth_mae' gives the column 'truth_all_mae', which is "
                     "already taken.");
    }
}

}  // namespace
}  // namespace shadowlab::compare
