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

}  // namespace
}  // namespace shadowlab::compare
