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

// What a reader's clicks do on the page, measured in Chromium: a harness page beside
// index.html loads it in a frame (file:// frames may script each other under
// --allow-file-access-from-files), switches the first metric selector to its second option,
// clicks the first thumbnail, and loads every error-time plot's SVG to read its text boxes.
struct InteractionCheck {
    bool ran = false;           // the harness wrote its result (else see errors)
    std::string shownBefore;    // "metric|src" of the visible error-time figures, before
    std::string shownAfter;     // ... and after switching the selector
    std::string selected;       // the selector's value after switching
    int options = 0;            // options of the first selector
    bool lightboxOpen = false;  // the overlay opened on the click
    double thumbWidth = 0.0;    // the thumbnail's and the enlarged image's rendered widths
    double enlargedWidth = 0.0;
    int plots = 0;             // error-time SVGs read
    int texts = 0;             // <text> boxes in them
    int overlaps = 0;          // pairs of text boxes of one SVG that intersect
    std::string firstOverlap;  // the first such pair, for the message
    std::string errors;
};

namespace detail {

inline constexpr const char* kHarness = R"html(<!DOCTYPE html>
<html><body><iframe id="page" src="index.html" style="width:1280px;height:2000px"></iframe>
<div id="svgs"></div>
<script>
function done(result) {
  for (var k in result) document.body.setAttribute('data-' + k, String(result[k]));
  document.body.setAttribute('data-ran', '1');
}
function box(t) { var r = t.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; }
function overlap(a, b) {
  return Math.min(a[2], b[2]) - Math.max(a[0], b[0]) > 0.5 &&
         Math.min(a[3], b[3]) - Math.max(a[1], b[1]) > 0.5;
}
document.getElementById('page').addEventListener('load', function () {
  var d = this.contentDocument, r = {};
  try {
    var group = d.querySelector('.metric-plots'), sel = group.querySelector('select');
    var shown = function () {
      var figs = group.querySelectorAll('figure.error-time'), v = [];
      for (var i = 0; i < figs.length; ++i) {
        if (d.defaultView.getComputedStyle(figs[i]).display !== 'none')
          v.push(figs[i].getAttribute('data-metric') + '|' +
                 figs[i].querySelector('img').getAttribute('src'));
      }
      return v.join(',');
    };
    r.options = sel.options.length;
    r.before = shown();
    sel.value = sel.options[1].value;
    sel.dispatchEvent(new Event('change'));
    r.after = shown();
    r.selected = sel.value;
    var link = d.querySelector('figure.thumb a');
    r.thumb = link.querySelector('img').getBoundingClientRect().width;
    link.click();
    var lb = d.getElementById('lightbox');
    r.open = lb.classList.contains('open') ? 1 : 0;
  } catch (e) { done({error: String(e)}); return; }
  var big = d.querySelector('#lightbox img');
  var svgs = d.querySelectorAll('figure.error-time img'), pending = svgs.length;
  r.plots = 0; r.texts = 0; r.overlaps = 0; r.first = '';
  var finish = function () {
    if (--pending > 0) return;
    r.enlarged = big.getBoundingClientRect().width;
    done(r);
  };
  pending += 1;
  if (big.complete) finish(); else big.addEventListener('load', finish);
  for (var i = 0; i < svgs.length; ++i) {
    var f = document.createElement('iframe');
    f.style.width = '1400px'; f.style.height = '1400px';
    f.addEventListener('load', function () {
      var texts = this.contentDocument.querySelectorAll('text'), boxes = [];
      r.plots += 1;
      for (var t = 0; t < texts.length; ++t) {
        if (!texts[t].textContent.trim()) continue;
        boxes.push([box(texts[t]), texts[t].textContent]);
      }
      r.texts += boxes.length;
      for (var a = 0; a < boxes.length; ++a)
        for (var b = a + 1; b < boxes.length; ++b)
          if (overlap(boxes[a][0], boxes[b][0])) {
            r.overlaps += 1;
            if (!r.first) r.first = this.src + ': "' + boxes[a][1] + '" and "' + boxes[b][1] + '"';
          }
      finish();
    });
    f.src = svgs[i].getAttribute('src');
    document.getElementById('svgs').appendChild(f);
  }
});
</script></body></html>
)html";

inline std::string bodyText(const std::string& body, const std::string& name) {
    std::smatch m;
    if (std::regex_search(body, m, std::regex(name + "=\"([^\"]*)\""))) return m[1];
    return "";
}

}  // namespace detail

// Runs the harness on the report in `reportDir` (it writes interaction_check.html there).
inline InteractionCheck checkReportInteraction(const std::filesystem::path& reportDir) {
    InteractionCheck check;
    if (!browserAvailable()) {
        check.errors = std::string(kChromium) + " is not installed.";
        return check;
    }
    const std::filesystem::path harness = reportDir / "interaction_check.html";
    std::ofstream(harness) << detail::kHarness;
    std::string pattern =
        (std::filesystem::temp_directory_path() / "shadowlab_chromium_XXXXXX").string();
    if (!::mkdtemp(pattern.data())) {
        check.errors = "cannot create a temporary folder for Chromium.";
        return check;
    }
    std::string out, err;
    const int status = detail::runChromium("--allow-file-access-from-files --dump-dom",
                                           "file://" + std::filesystem::absolute(harness).string(),
                                           pattern, "interact", out, err);
    std::error_code ec;
    std::filesystem::remove_all(pattern, ec);
    std::smatch body;
    if (status != 0 || !std::regex_search(out, body, std::regex("<body[^>]*>"))) {
        check.errors = "chromium --dump-dom failed (status " + std::to_string(status) +
                       "): " + detail::tail(err);
        return check;
    }
    const std::string b = body[0];
    const auto number = [&](const char* name) {
        const std::string text = detail::bodyText(b, name);
        return text.empty() ? 0.0 : std::stod(text);
    };
    check.ran = detail::bodyText(b, "data-ran") == "1";
    check.errors = detail::bodyText(b, "data-error");
    check.shownBefore = detail::bodyText(b, "data-before");
    check.shownAfter = detail::bodyText(b, "data-after");
    check.selected = detail::bodyText(b, "data-selected");
    check.options = int(number("data-options"));
    check.lightboxOpen = number("data-open") == 1.0;
    check.thumbWidth = number("data-thumb");
    check.enlargedWidth = number("data-enlarged");
    check.plots = int(number("data-plots"));
    check.texts = int(number("data-texts"));
    check.overlaps = int(number("data-overlaps"));
    check.firstOverlap = detail::bodyText(b, "data-first");
    if (!check.ran && check.errors.empty()) check.errors = "the harness did not finish.";
    return check;
}

}  // namespace shadowlab::compare::browser
