#pragma once
// Opens a report page in headless Chromium the way a reader would (file://, no network) and
// reports what the browser saw: how many of the page's images loaded (the page's own script
// writes data-images-total / data-images-loaded on <body> at window load), how many of its
// videos have a decoded frame and play (data-videos-total / -loaded / -played), how many tables
// the rendered DOM holds, and a full-page screenshot. Shared by the report writer's test and
// the end-to-end compare test.

#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "framework/metrics/image_io.h"

// Its own namespace (not `testing`): including it must not hide gtest's ::testing from code in
// shadowlab::compare.
namespace shadowlab::compare::browser {

inline constexpr const char* kChromium = "/usr/bin/chromium";

struct BrowserCheck {
    bool ok = false;       // every check below passed
    int imagesTotal = -1;  // -1: the attribute was not there (the script did not run)
    int imagesLoaded = -1;
    int videosTotal = -1;  // -1: the attributes were not there
    int videosLoaded = -1;
    int videosPlayed = -1;
    int tables = 0;                   // <table> elements in the rendered DOM
    double screenshotVariance = 0.0;  // of the screenshot's luminance; 0 for a blank page
    std::string dom;                  // the rendered DOM (--dump-dom)
    std::string errors;               // what went wrong, with Chromium's output when it failed
};

inline bool browserAvailable() {
    return ::access(kChromium, X_OK) == 0;
}

namespace detail {

inline std::string shellQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

inline std::string readText(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Chromium's own chatter (D-Bus, GPU process) is noise; keep the tail for failures.
inline std::string tail(const std::string& s, size_t n = 3000) {
    return s.size() <= n ? s : "..." + s.substr(s.size() - n);
}

// Runs Chromium headless on `url` with `mode` (--dump-dom or --screenshot=...), a fresh
// profile, nothing that reaches the network, and a time limit. Returns the exit status.
inline int runChromium(const std::string& mode, const std::string& url,
                       const std::filesystem::path& work, const std::string& tag, std::string& out,
                       std::string& err) {
    const std::filesystem::path profile = work / ("profile-" + tag);
    const std::filesystem::path outFile = work / (tag + ".out");
    const std::filesystem::path errFile = work / (tag + ".err");
    const std::string command =
        "timeout 120 " + std::string(kChromium) +
        " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
        " --disable-background-networking --disable-component-update --disable-sync"
        " --user-data-dir=" +
        shellQuote(profile.string()) + " --virtual-time-budget=10000 " + mode + " " +
        shellQuote(url) + " > " + shellQuote(outFile.string()) + " 2> " +
        shellQuote(errFile.string()) + " < /dev/null";
    const int status = std::system(command.c_str());
    out = readText(outFile);
    err = readText(errFile);
    return status;
}

inline int bodyAttribute(const std::string& body, const std::string& name) {
    std::smatch m;
    if (std::regex_search(body, m, std::regex(name + "=\"(\\d+)\""))) return std::stoi(m[1]);
    return -1;
}

inline double luminanceVariance(const metrics::ImageF& image) {
    if (image.empty() || image.channels == 0) return 0.0;
    double sum = 0.0, sum2 = 0.0;
    const size_t n = image.pixelCount();
    for (size_t i = 0; i < n; ++i) {
        double v = 0.0;
        const uint32_t colours = std::min<uint32_t>(image.channels, 3);
        for (uint32_t c = 0; c < colours; ++c) v += image.data[i * image.channels + c];
        v /= colours;
        sum += v;
        sum2 += v * v;
    }
    const double mean = sum / double(n);
    return std::max(0.0, sum2 / double(n) - mean * mean);
}

}  // namespace detail

// Renders `indexHtml` (absolute or relative) and writes a 1280x4000 screenshot to
// `screenshot`. ok needs: images counted (> 0) and all loaded, every video loaded and playing
// (its time advanced within the virtual time budget), at least one table, and a screenshot
// that is not one flat colour.
inline BrowserCheck checkReportInBrowser(const std::filesystem::path& indexHtml,
                                         const std::filesystem::path& screenshot) {
    BrowserCheck check;
    if (!browserAvailable()) {
        check.errors = std::string(kChromium) + " is not installed.";
        return check;
    }
    std::string pattern =
        (std::filesystem::temp_directory_path() / "shadowlab_chromium_XXXXXX").string();
    if (!::mkdtemp(pattern.data())) {
        check.errors = "cannot create a temporary folder for Chromium.";
        return check;
    }
    const std::filesystem::path work = pattern;
    const std::string url = "file://" + std::filesystem::absolute(indexHtml).string();

    std::string out, err;
    int status = detail::runChromium("--dump-dom", url, work, "dom", out, err);
    check.dom = out;
    if (status != 0 || out.empty()) {
        check.errors += "chromium --dump-dom failed (status " + std::to_string(status) +
                        "): " + detail::tail(err) + "\n";
    }
    std::smatch body;
    if (std::regex_search(check.dom, body, std::regex("<body[^>]*>"))) {
        check.imagesTotal = detail::bodyAttribute(body[0], "data-images-total");
        check.imagesLoaded = detail::bodyAttribute(body[0], "data-images-loaded");
        check.videosTotal = detail::bodyAttribute(body[0], "data-videos-total");
        check.videosLoaded = detail::bodyAttribute(body[0], "data-videos-loaded");
        check.videosPlayed = detail::bodyAttribute(body[0], "data-videos-played");
    }
    for (size_t at = check.dom.find("<table"); at != std::string::npos;
         at = check.dom.find("<table", at + 1)) {
        ++check.tables;
    }

    std::error_code ec;
    std::filesystem::remove(screenshot, ec);
    if (!screenshot.parent_path().empty()) {
        std::filesystem::create_directories(screenshot.parent_path(), ec);
    }
    status = detail::runChromium(
        "--screenshot=" + detail::shellQuote(std::filesystem::absolute(screenshot).string()) +
            " --window-size=1280,4000",
        url, work, "shot", out, err);
    if (status != 0 || !std::filesystem::is_regular_file(screenshot, ec)) {
        check.errors += "chromium --screenshot failed (status " + std::to_string(status) +
                        "): " + detail::tail(err) + "\n";
    } else {
        try {
            check.screenshotVariance = detail::luminanceVariance(metrics::readPng(screenshot));
        } catch (const std::exception& e) {
            check.errors += std::string("cannot read the screenshot: ") + e.what() + "\n";
        }
    }
    std::filesystem::remove_all(work, ec);

    if (check.imagesTotal <= 0) check.errors += "the page counted no images.\n";
    if (check.imagesLoaded != check.imagesTotal) {
        check.errors += std::to_string(check.imagesLoaded) + " of " +
                        std::to_string(check.imagesTotal) + " images loaded.\n";
    }
    if (check.videosTotal < 0) check.errors += "the page did not count its videos.\n";
    if (check.videosLoaded != check.videosTotal || check.videosPlayed != check.videosTotal) {
        check.errors += "of " + std::to_string(check.videosTotal) + " videos " +
                        std::to_string(check.videosLoaded) + " loaded and " +
                        std::to_string(check.videosPlayed) + " played.\n";
    }
    if (check.tables == 0) check.errors += "the rendered page has no table.\n";
    if (check.screenshotVariance <= 1e-4) check.errors += "the screenshot is blank.\n";
    check.ok = check.errors.empty();
    return check;
}

}  // namespace shadowlab::compare::browser
