// The report as a reader sees it: index.html rendered by headless Chromium from file://.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "apps/compare/report.h"
#include "browser_check.h"
#include "report_document.h"

namespace shadowlab::compare {
namespace {

namespace fs = std::filesystem;

#ifndef SHADOWLAB_REPORT_SCREENSHOT
#define SHADOWLAB_REPORT_SCREENSHOT "report_screenshot.png"
#endif

bool browserRequired() {
    const char* value = std::getenv("SHADOWLAB_REQUIRE_BROWSER");
    return value && std::string(value) == "1";
}

TEST(ReportBrowser, PageLoadsEveryImageAndShowsItsTables) {
    if (!browser::browserAvailable()) {
        if (browserRequired()) {
            GTEST_FAIL() << browser::kChromium
                         << " is missing and SHADOWLAB_REQUIRE_BROWSER=1 (install chromium).";
        }
        GTEST_SKIP() << browser::kChromium
                     << " is not installed: the page is not checked in a browser.";
    }
    testing::TempDir dir;
    const nlohmann::json results = testing::syntheticResults(false);
    testing::writeReferencedImages(results, dir.path());
    writeReport(results, dir.path());

    const fs::path screenshot = SHADOWLAB_REPORT_SCREENSHOT;
    const browser::BrowserCheck check =
        browser::checkReportInBrowser(dir.path() / "index.html", screenshot);
    EXPECT_TRUE(check.ok) << check.errors;
    EXPECT_GT(check.imagesTotal, 40);
    EXPECT_EQ(check.imagesLoaded, check.imagesTotal);
    // header, failed runs, then results and images for each of the three measured views and
    // the images of the view without runs.
    EXPECT_EQ(check.tables, 2 + 3 * 2 + 1);
    EXPECT_GT(check.screenshotVariance, 1e-4);
    EXPECT_TRUE(fs::is_regular_file(screenshot));
    // The DOM is the page after its script ran: the header's device made it through escaped.
    EXPECT_NE(check.dom.find("Test GPU &lt;synthetic&gt;"), std::string::npos);
}

TEST(ReportBrowser, MissingImagesAreCountedNotLoaded) {
    if (!browser::browserAvailable()) GTEST_SKIP() << browser::kChromium << " is not installed.";
    testing::TempDir dir;
    const nlohmann::json results = testing::syntheticResults(true);
    testing::writeReferencedImages(results, dir.path());
    writeReport(results, dir.path());
    // A plot that vanished after the page was written must show up as not loaded.
    fs::remove(dir.path() / "plots" / "scale_pixels.svg");
    const browser::BrowserCheck check =
        browser::checkReportInBrowser(dir.path() / "index.html", dir.path() / "shot.png");
    EXPECT_FALSE(check.ok);
    EXPECT_EQ(check.imagesLoaded, check.imagesTotal - 1) << check.errors;
}

// The synthetic document with a cluster of runs on v0 that nearly coincide in time and error
// (and a shadow-only MAE for them), where naive point labels would pile up.
nlohmann::json clusteredResults() {
    nlohmann::json results = testing::syntheticResults(true);
    for (int i = 0; i < 14; ++i) {
        const std::string id = "r9" + std::to_string(i) + "-cluster";
        nlohmann::json run = testing::detail::run(
            id, "v0", i % 2 ? "shadowmap" : "cascades", i % 2 ? "shadowmap" : "cascades",
            "cluster " + std::to_string(i), nlohmann::json::object(), 3.0 + 0.01 * i,
            0.004 + 0.00002 * i, 1.0);
        results["runs"].push_back(run);
    }
    for (nlohmann::json& run : results["runs"]) {
        if (run.value("failed", false) || !run.contains("error_truth")) continue;
        run["error_shadow"] = run["error_truth"];
    }
    return results;
}

TEST(ReportBrowser, MetricSelectorLabelsAndEnlargedImages) {
    if (!browser::browserAvailable()) {
        if (browserRequired()) GTEST_FAIL() << browser::kChromium << " is missing.";
        GTEST_SKIP() << browser::kChromium << " is not installed.";
    }
    testing::TempDir dir;
    const nlohmann::json results = clusteredResults();
    testing::writeReferencedImages(results, dir.path());
    writeReport(results, dir.path());
    const browser::InteractionCheck check = browser::checkReportInteraction(dir.path());
    ASSERT_TRUE(check.ran) << check.errors;
    // The selector offers every error-time metric the runs have; before the switch the first
    // (shadow-only) plot alone is shown, after it the second alone.
    EXPECT_EQ(check.options, 4);
    EXPECT_EQ(check.shownBefore, "shadow_all_mae|plots/error_time_v0_shadow_all_mae.svg");
    EXPECT_EQ(check.selected, "same_interior_wrong_fraction");
    EXPECT_EQ(check.shownAfter,
              "same_interior_wrong_fraction|plots/error_time_v0_same_interior_wrong_fraction.svg");
    // No two text boxes of any error-time SVG intersect: point labels, the numbered key, the
    // axes' ticks and titles (4 metrics on each of the 3 views with runs).
    EXPECT_EQ(check.plots, 12);
    EXPECT_GT(check.texts, 10 * 10);
    EXPECT_EQ(check.overlaps, 0) << check.firstOverlap;
    // A click on a thumbnail opens it in the overlay, far larger than the thumbnail.
    EXPECT_TRUE(check.lightboxOpen);
    EXPECT_GE(check.thumbWidth, 190.0);
    EXPECT_GT(check.enlargedWidth, 3.0 * check.thumbWidth);

    // An address naming a metric selects it; an unknown one is said in one sentence.
    std::string out, err;
    const std::string page = "file://" + fs::absolute(dir.path() / "index.html").string();
    browser::detail::runChromium("--dump-dom", page + "#metric=flip_all", dir.path(), "bad", out,
                                 err);
    EXPECT_NE(out.find("Unknown metric 'flip_all' in the address (known: shadow_all_mae, "
                       "same_interior_wrong_fraction, same_edge_wrong_fraction, truth_all_mae)."),
              std::string::npos)
        << browser::detail::tail(out);
    browser::detail::runChromium("--dump-dom", page + "#metric=truth_all_mae", dir.path(), "good",
                                 out, err);
    EXPECT_EQ(out.find("id=\"bad-metric\""), std::string::npos);
    // Its figure shown (no hidden attribute left), the first one hidden.
    EXPECT_NE(out.find("data-metric=\"truth_all_mae\"><a"), std::string::npos)
        << browser::detail::tail(out);
    EXPECT_NE(out.find("data-metric=\"shadow_all_mae\" hidden"), std::string::npos);
}

}  // namespace
}  // namespace shadowlab::compare
