// The viewer on lavapipe under Xvfb, started with a saved layout for a few frames and a
// screenshot: the image is not blank, the two panes differ where their techniques differ, the
// ImGui panel is there, and no validation error occurred. Other layouts and a tiny window run
// clean; a bad layout file is refused with one sentence.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "framework/metrics/image_io.h"
#include "tests/apps/cli_test_util.h"

namespace shadowlab::viewer {
namespace {

namespace fs = std::filesystem;

fs::path root() {
    return test::suiteDir("viewer");
}

struct Result {
    int exitCode;
    std::string err;
};

// The viewer under its own X server (xvfb-run -a picks a free display number).
Result runViewer(const std::string& args, const std::string& screen = "1280x800") {
    const fs::path err = root() / "stderr.txt";
    const std::string cmd = "timeout 300 xvfb-run -a -s '-screen 0 " + screen + "x24' " +
                            std::string(SHADOWLAB_VIEWER) + " " + args + " >/dev/null 2>" +
                            err.string();
    const int status = std::system(cmd.c_str());
    std::ifstream in(err);
    std::stringstream s;
    s << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
}

fs::path writeConfig(const std::string& name, const std::string& json) {
    const fs::path p = root() / name;
    std::ofstream(p) << json;
    return p;
}

double meanLuminance(const metrics::ImageF& im, int x0, int x1, int y0, int y1) {
    double sum = 0.0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c) sum += im.at(uint32_t(x), uint32_t(y), uint32_t(c));
    return sum / (3.0 * (x1 - x0) * (y1 - y0));
}

class ViewerTest : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!fs::exists("/usr/bin/xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
    }
};

TEST_F(ViewerTest, ScreenshotShowsBothPanesAndThePanel) {
    // Left: the IZB's shadows; right: no shadows at all. Same scene, camera and light.
    const fs::path config = writeConfig("two.json", R"({
        "scene": "default", "layout": "two", "split": 0.5, "window": [800, 450],
        "panes": [{"technique": "izb", "set": {"izb.grid": 512}, "show": "lit"},
                  {"technique": "none", "show": "lit"}]})");
    const fs::path shot = root() / "two.png";
    const Result r = runViewer("--config " + config.string() + " --frames 3 --screenshot " +
                               shot.string() + " --validation");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const metrics::ImageF im = metrics::readPng(shot);
    ASSERT_EQ(im.width, 800u);
    ASSERT_EQ(im.height, 450u);
    // Pane area: 800 - 360 (panel) = 440 pixels, split at 220.
    const double left = meanLuminance(im, 10, 210, 40, 440);
    const double right = meanLuminance(im, 230, 430, 40, 440);
    EXPECT_GT(right, left + 0.002) << "the unshadowed pane must be brighter (shadows only darken)";
    size_t differing = 0, bright = 0, bluish = 0;
    for (uint32_t y = 40; y < 440; ++y)
        for (uint32_t x = 0; x < 210; ++x) {
            double d = 0;
            for (uint32_t c = 0; c < 3; ++c) d += std::fabs(im.at(x, y, c) - im.at(x + 220, y, c));
            differing += d > 0.1;
        }
    EXPECT_GT(differing, 500u) << "shadows make the panes differ";
    // The ImGui panel: widget frames (blue-grey) and text (near white) right of x = 440.
    for (uint32_t y = 0; y < 450; ++y)
        for (uint32_t x = 445; x < 800; ++x) {
            const float rr = im.at(x, y, 0), g = im.at(x, y, 1), b = im.at(x, y, 2);
            bright += rr > 0.8f && g > 0.8f && b > 0.8f;
            bluish += b > rr + 0.12f;
        }
    EXPECT_GT(bright, 200u) << "the panel's text";
    EXPECT_GT(bluish, 2000u) << "the panel's widgets";
}

// Scripted input: a parameter change and a camera drag (mouse events through ImGui, as a user's
// would be) change the saved layout and the image.
TEST_F(ViewerTest, ScriptedSliderAndDragChangeTheParameterAndTheFrame) {
    const fs::path config = writeConfig("one.json", R"({"scene": "default", "layout": "one",
        "window": [640, 360], "panes": [{"technique": "izb", "set": {"izb.grid": 512}}]})");
    const fs::path before = root() / "before.json", after = root() / "after.json";
    const fs::path script = writeConfig("script.json", R"([
        {"frame": 0, "save": ")" + before.string() + R"("},
        {"frame": 1, "set": {"pane": 0, "name": "izb.grid", "value": 256}},
        {"frame": 2, "mouse": [100, 180], "down": false},
        {"frame": 3, "mouse": [100, 180], "down": true},
        {"frame": 4, "mouse": [120, 175], "down": true},
        {"frame": 5, "mouse": [140, 170], "down": true},
        {"frame": 6, "mouse": [140, 170], "down": false},
        {"frame": 7, "save": ")" + after.string() + R"("}])");
    const fs::path still = root() / "still.png", moved = root() / "moved.png";
    Result r =
        runViewer("--config " + config.string() + " --frames 8 --screenshot " + still.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runViewer("--config " + config.string() + " --script " + script.string() +
                  " --frames 8 --validation --screenshot " + moved.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto read = [](const fs::path& p) {
        std::ifstream in(p);
        return nlohmann::json::parse(in);
    };
    const nlohmann::json a = read(before), b = read(after);
    const auto grid = [](const nlohmann::json& c) {
        return c["panes"][0]["set"]["izb.grid"].dump();
    };
    EXPECT_EQ(grid(a), "512");
    EXPECT_EQ(grid(b), "256");
    EXPECT_NE(a["camera"], b["camera"]) << "the drag moved the camera";
    const metrics::ImageF x = metrics::readPng(still), y = metrics::readPng(moved);
    ASSERT_EQ(x.width, y.width);
    size_t differing = 0;
    for (uint32_t yy = 20; yy < 360; ++yy)
        for (uint32_t xx = 0; xx < 270; ++xx)
            differing += std::fabs(x.at(xx, yy, 0) - y.at(xx, yy, 0)) > 0.05f;
    EXPECT_GT(differing, 1000u) << "the dragged view differs from the still one";
}

// The error view: the reference is traced in the background and the pane then shows the signed
// error. The IZB is exact on its samples away from edges (almost all white); a coarse shadow
// map is not.
TEST_F(ViewerTest, ErrorViewShowsTheReferenceError) {
    const fs::path config = writeConfig("error.json", R"({"scene": "default", "layout": "two",
        "window": [800, 400],
        "panes": [{"technique": "izb", "show": "error"},
                  {"technique": "shadowmap", "set": {"shadowmap.resolution": 256,
                   "shadowmap.filter": "hard"}, "show": "error"}]})");
    const fs::path script = writeConfig("wait.json", R"([
        {"frame": 2, "wait": "reference"}, {"frame": 4, "wait": "reference"}])");
    const fs::path shot = root() / "error.png";
    const Result r = runViewer("--config " + config.string() + " --script " + script.string() +
                               " --frames 6 --validation --screenshot " + shot.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const metrics::ImageF im = metrics::readPng(shot);
    // Panes: x 0..219 and 221..439 (the panel takes 360 of 800).
    auto count = [&](uint32_t x0, uint32_t x1, size_t& white, size_t& coloured) {
        white = coloured = 0;
        for (uint32_t y = 24; y < 400; ++y)
            for (uint32_t x = x0; x < x1; ++x) {
                const float rr = im.at(x, y, 0), g = im.at(x, y, 1), b = im.at(x, y, 2);
                white += rr > 0.97f && g > 0.97f && b > 0.97f;
                coloured += std::fabs(rr - b) > 0.3f;
            }
    };
    size_t izbWhite = 0, izbColoured = 0, smWhite = 0, smColoured = 0;
    count(4, 216, izbWhite, izbColoured);
    count(225, 436, smWhite, smColoured);
    EXPECT_GT(izbWhite, 10000u) << "the error image, not the visibility";
    EXPECT_GT(smColoured, izbColoured) << "a 256^2 hard shadow map errs more than the IZB";
    EXPECT_GT(smColoured, 20u);
}

// Keys: in fly mode W moves the camera; the arrow keys turn the sun.
TEST_F(ViewerTest, FlyKeysMoveTheCameraAndArrowsTurnTheSun) {
    const fs::path config = writeConfig("fly.json", R"({"layout": "one", "window": [480, 270],
        "panes": [{"technique": "shadowmap", "set": {"shadowmap.resolution": 512}}]})");
    const fs::path before = root() / "fly_before.json", after = root() / "fly_after.json";
    const fs::path script = writeConfig("fly_script.json", R"([
        {"frame": 0, "save": ")" + before.string() + R"("},
        {"frame": 1, "camera": "fly"},
        {"frame": 2, "key": "W", "down": true}, {"frame": 6, "key": "W", "down": false},
        {"frame": 7, "key": "RIGHT", "down": true}, {"frame": 11, "key": "RIGHT", "down": false},
        {"frame": 12, "save": ")" + after.string() + R"("}])");
    const Result r = runViewer("--config " + config.string() + " --script " + script.string() +
                               " --frames 14 --validation");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto read = [](const fs::path& p) {
        std::ifstream in(p);
        return nlohmann::json::parse(in);
    };
    const nlohmann::json a = read(before), b = read(after);
    EXPECT_NE(a["camera"]["position"], b["camera"]["position"]) << "W flew forward";
    EXPECT_EQ(a["camera"]["forward"], b["camera"]["forward"]) << "flying does not turn";
    EXPECT_EQ(a["light"], "scene");
    ASSERT_TRUE(b["light"].is_object()) << b["light"];
    EXPECT_GT(b["light"]["azimuth"].get<double>(), 0.0) << "RIGHT turned the sun";
}

// Debug images as heat maps: the IZB's per-pixel list length (purple to yellow over black).
TEST_F(ViewerTest, DebugImagesShowAsHeatMaps) {
    const fs::path config = writeConfig("heat.json", R"({"layout": "one", "window": [640, 360],
        "overlays": false,
        "panes": [{"technique": "izb", "set": {"izb.stats": true},
                   "show": "debug:pixel_list_length"}]})");
    const fs::path shot = root() / "heat.png";
    const Result r = runViewer("--config " + config.string() + " --frames 3 --validation " +
                               "--screenshot " + shot.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const metrics::ImageF im = metrics::readPng(shot);
    size_t purple = 0, hot = 0;
    for (uint32_t y = 24; y < 360; ++y)
        for (uint32_t x = 0; x < 270; ++x) {
            const float rr = im.at(x, y, 0), g = im.at(x, y, 1), b = im.at(x, y, 2);
            purple += b > 0.3f && rr > 0.15f && g < 0.15f;
            hot += rr > 0.8f && g > 0.3f && b < 0.4f;
        }
    EXPECT_GT(purple, 1000u) << "short lists";
    EXPECT_GT(hot, 0u) << "the longest lists";
}

// The scene's animation: at t = 2 s the camera is on its path between the second and third
// keys, the light has turned and the moving box has moved, so the image differs from t = 0.
TEST_F(ViewerTest, AnimationPlaysTheCameraPathLightAndMovingObject) {
    const std::string animated = std::string(SHADOWLAB_SOURCE_DIR) + "/assets/scenes/animated.json";
    const fs::path config = writeConfig("anim.json", R"({"scene": ")" + animated + R"(",
        "layout": "one", "window": [480, 270], "panes": [{"technique": "izb"}]})");
    const fs::path still = root() / "anim0.png", played = root() / "anim2.png";
    const fs::path saved = root() / "anim_layout.json";
    Result r =
        runViewer("--config " + config.string() + " --frames 2 --screenshot " + still.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const fs::path script = writeConfig("anim_script.json", R"([
        {"frame": 1, "animation": "play", "time": 2.0},
        {"frame": 2, "animation": "pause"},
        {"frame": 3, "save": ")" + saved.string() + R"("}])");
    r = runViewer("--config " + config.string() + " --script " + script.string() +
                  " --frames 5 --validation --screenshot " + played.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(saved);
    const nlohmann::json layout = nlohmann::json::parse(in);
    // Keys 2 and 3 of the path are (-24, 16, -24) and (24, 12, -24); a little after t = 2 s
    // (frames take real time) the camera is early on that segment.
    const nlohmann::json& pos = layout["camera"]["position"];
    EXPECT_NEAR(pos[2].get<double>(), -24.0, 1e-3);
    EXPECT_GE(pos[0].get<double>(), -24.0 - 1e-3);
    EXPECT_LT(pos[0].get<double>(), 0.0);
    const metrics::ImageF a = metrics::readPng(still), b = metrics::readPng(played);
    size_t differing = 0;
    for (uint32_t y = 24; y < 270; ++y)
        for (uint32_t x = 0; x < 120; ++x)
            differing += std::fabs(a.at(x, y, 1) - b.at(x, y, 1)) > 0.05f;
    EXPECT_GT(differing, 1000u);
}

// The flicker view while the animation plays: every frame judged against its own reference.
// The IZB's pane stays black (and grey where there is no geometry); a coarse hard map's pane
// shows the heat ramp's colours where its shadow edges step.
TEST_F(ViewerTest, FlickerViewIsBlackForTheIzbAndColouredForACoarseMap) {
    const std::string animated = std::string(SHADOWLAB_SOURCE_DIR) + "/assets/scenes/animated.json";
    const fs::path config = writeConfig("flicker.json", R"({"scene": ")" + animated + R"(",
        "layout": "two", "window": [800, 300], "overlays": false,
        "panes": [{"technique": "izb", "show": "flicker"},
                  {"technique": "shadowmap", "show": "flicker",
                   "set": {"shadowmap.resolution": 256, "shadowmap.filter": "hard"}}]})");
    const fs::path script = writeConfig("flicker_script.json", R"([
        {"frame": 1, "animation": "play"}])");
    const fs::path shot = root() / "flicker.png";
    const Result r = runViewer("--config " + config.string() + " --script " + script.string() +
                               " --frames 12 --validation --screenshot " + shot.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const metrics::ImageF im = metrics::readPng(shot);
    // Heat colours are far from grey (black and the background are grey); below the labels.
    const auto coloured = [&](uint32_t x0, uint32_t x1) {
        size_t n = 0;
        for (uint32_t y = 24; y < im.height; ++y)
            for (uint32_t x = x0; x < x1; ++x) {
                const float a = im.at(x, y, 0), g = im.at(x, y, 1), b = im.at(x, y, 2);
                n += std::max({a, g, b}) - std::min({a, g, b}) > 0.1f;
            }
        return n;
    };
    size_t black = 0;  // the IZB's pane shows its map, not only the background
    for (uint32_t y = 24; y < im.height; ++y)
        for (uint32_t x = 0; x < 215; ++x) black += im.at(x, y, 0) + im.at(x, y, 1) < 0.01f;
    EXPECT_GT(black, 10000u);
    const size_t izb = coloured(0, 215), map = coloured(225, 435);
    std::printf("[ INFO     ] coloured pixels: izb %zu, shadowmap 256 hard %zu\n", izb, map);
    EXPECT_EQ(izb, 0u);
    EXPECT_GT(map, 50u);
}

// A real click on the panel's generated slider: the map resolution slider's left end is its
// smallest power of two. The layout file shows the new value and the image changes with it.
TEST_F(ViewerTest, ClickingTheResolutionSliderReallocatesTheMap) {
    const fs::path config = writeConfig("click.json", R"({"layout": "one", "window": [640, 360],
        "panes": [{"technique": "shadowmap",
                   "set": {"shadowmap.resolution": 2048, "shadowmap.filter": "hard"}}]})");
    const fs::path saved = root() / "click_layout.json";
    const fs::path script = writeConfig("click_script.json", R"([
        {"frame": 2, "click": "pane0/shadowmap.resolution", "at": 0.0},
        {"frame": 6, "save": ")" + saved.string() + R"("}])");
    const fs::path before = root() / "click0.png", after = root() / "click1.png";
    Result r =
        runViewer("--config " + config.string() + " --frames 8 --screenshot " + before.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runViewer("--config " + config.string() + " --script " + script.string() +
                  " --frames 8 --validation --screenshot " + after.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(saved);
    const nlohmann::json layout = nlohmann::json::parse(in);
    EXPECT_EQ(layout["panes"][0]["set"]["shadowmap.resolution"].dump(), "256");
    const metrics::ImageF a = metrics::readPng(before), b = metrics::readPng(after);
    size_t differing = 0;
    for (uint32_t y = 24; y < 360; ++y)
        for (uint32_t x = 0; x < 280; ++x)
            differing += std::fabs(a.at(x, y, 0) - b.at(x, y, 0)) > 0.05f;
    EXPECT_GT(differing, 50u) << "a 256^2 map's shadows differ from a 2048^2 map's";
}

// Several panes at 1600x900: a pane's tab holds all the parameters that apply to it without
// scrolling (a real click on the last one, after a click on the tab, changes it); every pane
// has its overlay, and a heat map its colour bar, where the same run without overlays has
// the bare image (and a lit pane has no bar).
void checkPanesFit(const std::string& name, const std::string& layout, const std::string& panes,
                   int tab, const std::string& lastParam,
                   const std::vector<std::pair<int, int>>& paneOrigins, int paneHeight,
                   int heatPane) {
    SCOPED_TRACE(name);
    auto config = [&](bool overlays) {
        return writeConfig(name + (overlays ? "_on.json" : "_off.json"),
                           R"({"layout": ")" + layout +
                               R"(", "window": [1600, 900], "overlays": )" +
                               (overlays ? "true" : "false") + R"(, "panes": )" + panes + "}");
    };
    const fs::path saved = root() / (name + "_layout.json");
    const std::string pane = "pane" + std::to_string(tab);
    const fs::path script = writeConfig(name + "_script.json", R"([
        {"frame": 2, "click": "tab/)" + pane + R"("},
        {"frame": 6, "click": ")" + pane + "/" + lastParam + R"("},
        {"frame": 10, "save": ")" + saved.string() + R"("}])");
    const fs::path on = root() / (name + "_on.png"), off = root() / (name + "_off.png");
    Result r = runViewer("--config " + config(true).string() + " --script " + script.string() +
                             " --frames 12 --validation --screenshot " + on.string(),
                         "1600x900");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(saved);
    const nlohmann::json l = nlohmann::json::parse(in);
    EXPECT_EQ(l["panes"][size_t(tab)]["set"][lastParam], true) << l.dump();
    // The same clicks without overlays: the panes' images are the same.
    r = runViewer("--config " + config(false).string() + " --script " + script.string() +
                      " --frames 12 --screenshot " + off.string(),
                  "1600x900");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const metrics::ImageF a = metrics::readPng(on), b = metrics::readPng(off);
    ASSERT_EQ(a.width, 1600u);
    auto differing = [&](int x0, int y0, int w, int h) {
        size_t n = 0;
        for (int y = y0; y < y0 + h; ++y)
            for (int x = x0; x < x0 + w; ++x)
                n += std::fabs(a.at(uint32_t(x), uint32_t(y), 0) -
                               b.at(uint32_t(x), uint32_t(y), 0)) +
                         std::fabs(a.at(uint32_t(x), uint32_t(y), 2) -
                                   b.at(uint32_t(x), uint32_t(y), 2)) >
                     0.1f;
        return n;
    };
    for (size_t i = 0; i < paneOrigins.size(); ++i) {
        const auto [x, y] = paneOrigins[i];
        SCOPED_TRACE("pane " + std::to_string(i));
        EXPECT_GT(differing(x, y, 200, 40), 400u) << "its overlay";
        // The colour bar sits at the pane's bottom-left: 160 px wide, above two text lines.
        const size_t bar = differing(x + 6, y + paneHeight - 56, 160, 26);
        if (int(i) == heatPane)
            EXPECT_GT(bar, 1000u) << "the heat map's colour bar";
        else
            EXPECT_EQ(bar, 0u) << "no colour bar without a heat map";
    }
}

TEST_F(ViewerTest, TwoAndFourPanesFitTheirParametersAndShowOverlaysAndColourBars) {
    checkPanesFit("two_panes", "two",
                  R"([{"technique": "cascades", "set": {"cascades.count": 2},
                       "show": "debug:cascade_index"},
                      {"technique": "shadowmap", "set": {"shadowmap.filter": "evsm"}}])",
                  1, "shadowmap.stats", {{0, 0}, {621, 0}}, 900, 0);
    checkPanesFit("four_panes", "grid",
                  R"([{"technique": "izb"}, {"technique": "shadowmap"},
                      {"technique": "cascades", "set": {"cascades.count": 2},
                       "show": "debug:cascade_index"},
                      {"technique": "vsm"}])",
                  3, "vsm.receiver_plane", {{0, 0}, {621, 0}, {0, 451}, {621, 451}}, 449, 2);
}

// The panel's screenshot and EXR export buttons, clicked: a PNG of the window and one
// visibility EXR per pane.
TEST_F(ViewerTest, ScreenshotAndExportButtonsWriteTheirFiles) {
    const fs::path config = writeConfig("buttons.json", R"({"layout": "two", "window": [640, 360],
        "panes": [{"technique": "izb"}, {"technique": "shadowmap"}]})");
    const fs::path out = root() / "exports";
    fs::create_directories(out);
    const fs::path script = writeConfig("buttons_script.json", R"([
        {"frame": 2, "click": "button/screenshot"}, {"frame": 6, "click": "button/export"}])");
    const Result r = runViewer("--config " + config.string() + " --script " + script.string() +
                               " --export-dir " + out.string() + " --frames 10 --validation");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(metrics::readPng(out / "viewer_screenshot.png").width, 640u);
    for (const char* name : {"pane1_visibility.exr", "pane2_visibility.exr"}) {
        const metrics::ImageF v = metrics::readExr(out / name);
        EXPECT_EQ(v.channels, 1u) << name;
        EXPECT_GT(v.width, 100u) << name;
    }
}

// Dragging the split line of the two-pane layout moves it (and not the camera).
TEST_F(ViewerTest, TheSplitLineDrags) {
    const fs::path config = writeConfig("split.json", R"({"layout": "two", "split": 0.5,
        "window": [640, 360], "panes": [{"technique": "none"}, {"technique": "none"}]})");
    const fs::path saved = root() / "split_layout.json";
    // The pane area is 640 - 360 = 280 pixels wide: the line starts at x = 140.
    const fs::path script = writeConfig("split_script.json", R"([
        {"frame": 2, "mouse": [140, 200], "down": false}, {"frame": 3, "mouse": [140, 200], "down": true},
        {"frame": 4, "mouse": [170, 200], "down": true}, {"frame": 5, "mouse": [210, 200], "down": true},
        {"frame": 6, "mouse": [210, 200], "down": false},
        {"frame": 7, "save": ")" + saved.string() + R"("}])");
    const Result r = runViewer("--config " + config.string() + " --script " + script.string() +
                               " --frames 8 --validation");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(saved);
    const nlohmann::json layout = nlohmann::json::parse(in);
    EXPECT_NEAR(layout["split"].get<double>(), 210.0 / 280.0, 0.01);
}

TEST_F(ViewerTest, GridLayoutAndATinyWindowRunClean) {
    const fs::path grid = writeConfig("grid.json", R"({
        "scene": "default", "layout": "grid", "window": [640, 400],
        "panes": [{"technique": "izb", "show": "visibility"},
                  {"technique": "shadowmap", "set": {"shadowmap.resolution": 512}},
                  {"technique": "cascades", "set": {"cascades.count": 2}, "show": "debug:cascade_index"},
                  {"technique": "none"}]})");
    Result r = runViewer("--config " + grid.string() + " --frames 2 --validation");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    // Narrower than the panel: the panes shrink to a pixel, nothing breaks.
    const fs::path tiny = writeConfig("tiny.json", R"({"layout": "one", "window": [96, 64],
        "panes": [{"technique": "shadowmap", "set": {"shadowmap.resolution": 256}}]})");
    r = runViewer("--config " + tiny.string() + " --frames 2 --validation --screenshot " +
                  (root() / "tiny.png").string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(metrics::readPng(root() / "tiny.png").width, 96u);
}

// Resizing to a few pixels and back, iconifying and restoring, switching scenes and closing the
// window: no validation error, a clean exit.
TEST_F(ViewerTest, ResizeIconifySceneSwitchAndCloseRunClean) {
    const fs::path config = writeConfig("life.json", R"({"layout": "two", "window": [640, 360],
        "panes": [{"technique": "izb"}, {"technique": "cascades", "set": {"cascades.count": 2}}]})");
    const std::string grazing =
        std::string(SHADOWLAB_SOURCE_DIR) + "/assets/scenes/stress/default_grazing.json";
    const fs::path script = writeConfig("life_script.json", R"([
        {"frame": 1, "resize": [24, 16]}, {"frame": 3, "resize": [900, 500]},
        {"frame": 5, "window": "iconify"}, {"frame": 7, "window": "restore"},
        {"frame": 9, "scene": ")" + grazing + R"("},
        {"frame": 11, "set": {"pane": 1, "name": "cascades.count", "value": 3}},
        {"frame": 13, "window": "close"}])");
    const Result r = runViewer("--config " + config.string() + " --script " + script.string() +
                               " --frames 60 --validation");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("error"), std::string::npos) << r.err;
}

// Without --frames the script still runs frame by frame: its close at frame 3 ends the viewer.
TEST_F(ViewerTest, AScriptRunsWithoutAFrameCount) {
    const fs::path config = writeConfig("open.json", R"({"layout": "one", "window": [320, 200],
        "panes": [{"technique": "none"}]})");
    const fs::path saved = root() / "open_layout.json";
    const fs::path script = writeConfig("open_script.json", R"([
        {"frame": 2, "save": ")" + saved.string() + R"("}, {"frame": 3, "window": "close"}])");
    const Result r =
        runViewer("--config " + config.string() + " --script " + script.string() + " --validation");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(saved));
}

TEST_F(ViewerTest, BadLayoutFileIsRefusedWithOneSentence) {
    const fs::path bad = writeConfig("bad.json", R"({"layout": "three"})");
    const Result r = runViewer("--config " + bad.string() + " --frames 1");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    const Result missing = runViewer("--config /no/such/layout.json --frames 1");
    EXPECT_NE(missing.exitCode, 0);
    EXPECT_NE(missing.err.find("/no/such/layout.json"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace shadowlab::viewer
