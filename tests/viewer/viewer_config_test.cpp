// Saved viewer layouts: exact round trips, defaults, and a one-sentence refusal for every kind of
// bad file.

#include "apps/viewer/viewer_config.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <fstream>

#include <glm/glm.hpp>

#include "framework/metrics/atomic_file.h"
#include "framework/shadow/registry.h"

namespace shadowlab::viewer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A fresh folder per test, removed afterwards.
class TempDir {
  public:
    TempDir() {
        m_path = fs::temp_directory_path() /
                 ("viewer_config_test_" + std::to_string(::getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_path);
        fs::create_directories(m_path);
    }
    ~TempDir() { fs::remove_all(m_path); }
    const fs::path& path() const { return m_path; }

  private:
    fs::path m_path;
};

void writeText(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
}

// Every field away from its default, values that do not survive a careless float round trip.
ViewerConfig fullConfig() {
    ViewerConfig c;
    c.scene = "assets/scenes/sponza.json";
    view::Camera cam;
    cam.position = {1234.567890123, -0.1, 1e-3};
    cam.forward = glm::normalize(glm::vec3(0.3f, -0.2f, -0.9f));
    cam.up = glm::normalize(glm::cross(glm::cross(cam.forward, glm::vec3(0, 1, 0)), cam.forward));
    cam.fovY = 0.7f;
    cam.nearPlane = 0.1f;
    cam.farPlane = 1234.5f;
    c.camera = cam;
    c.lightFromScene = false;
    c.lightAzimuthDeg = 33.3f;
    c.lightElevationDeg = 12.7f;
    c.layout = Layout::Grid;
    c.split = 0.37f;
    c.panes = {
        {"izb",
         {{"izb.earlyout", "false"},
          {"izb.epsilon", "0.00123"},
          {"izb.fit", "cascades"},
          {"izb.grid", "1024"}},
         "lit"},
        {"shadowmap", {{"shadowmap.filter", "poisson"}, {"shadowmap.resolution", "auto"}}, "error"},
        {"none", {}, "visibility"},
        {"cascades", {}, "debug:cascade_index"},
    };
    c.width = 1920;
    c.height = 1080;
    return c;
}

std::string refusal(const json& j, const std::string& source = "layout.json") {
    try {
        parseViewerConfig(j, source);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted " << j.dump();
    return "";
}

// One sentence naming the file: what every refusal must look like.
void expectSentence(const std::string& message, const std::string& source) {
    EXPECT_EQ(message.rfind("viewer config '" + source + "': ", 0), 0u) << message;
    ASSERT_FALSE(message.empty());
    EXPECT_EQ(message.back(), '.') << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(ViewerConfig, PaneCounts) {
    EXPECT_EQ(paneCount(Layout::One), 1u);
    EXPECT_EQ(paneCount(Layout::Two), 2u);
    EXPECT_EQ(paneCount(Layout::Grid), 4u);
}

TEST(ViewerConfig, FullConfigRoundTripsExactly) {
    const ViewerConfig c = fullConfig();
    const json j = toJson(c);
    const ViewerConfig back = parseViewerConfig(j, "memory");
    EXPECT_TRUE(back == c) << j.dump(2);
    // Field by field too, so a failure says which one.
    ASSERT_TRUE(back.camera.has_value());
    EXPECT_EQ(back.camera->position, c.camera->position);
    EXPECT_EQ(back.camera->forward, c.camera->forward);
    EXPECT_EQ(back.camera->up, c.camera->up);
    EXPECT_EQ(back.camera->fovY, c.camera->fovY);
    EXPECT_EQ(back.camera->nearPlane, c.camera->nearPlane);
    EXPECT_EQ(back.camera->farPlane, c.camera->farPlane);
    EXPECT_EQ(back.lightAzimuthDeg, c.lightAzimuthDeg);
    EXPECT_EQ(back.lightElevationDeg, c.lightElevationDeg);
    EXPECT_EQ(back.lightFromScene, c.lightFromScene);
    EXPECT_EQ(back.layout, c.layout);
    EXPECT_EQ(back.split, c.split);
    EXPECT_EQ(back.panes, c.panes);
    EXPECT_EQ(back.width, c.width);
    EXPECT_EQ(back.height, c.height);
    // Through text as well (the file): the dump keeps every bit.
    EXPECT_TRUE(parseViewerConfig(json::parse(j.dump(2)), "text") == c);
}

TEST(ViewerConfig, WrittenFileIsReadable) {
    const json j = toJson(fullConfig());
    // Set values keep their JSON types; "auto" stays a string; floats are short decimals.
    EXPECT_EQ(j["panes"][0]["set"]["izb.grid"], json(1024));
    EXPECT_EQ(j["panes"][0]["set"]["izb.earlyout"], json(false));
    EXPECT_EQ(j["panes"][0]["set"]["izb.epsilon"], json(0.00123));
    EXPECT_EQ(j["panes"][1]["set"]["shadowmap.resolution"], json("auto"));
    EXPECT_EQ(j["split"], json(0.37));
    EXPECT_EQ(j["light"]["azimuth"], json(33.3));
    EXPECT_EQ(j["camera"]["far"], json(1234.5));
    EXPECT_EQ(j["layout"], json("grid"));
    EXPECT_EQ(j["window"], json({1920, 1080}));
    EXPECT_FALSE(j["camera"].contains("target"));
}

TEST(ViewerConfig, FieldOfViewRoundTripsForManyAngles) {
    for (float deg = 1.0f; deg < 179.0f; deg += 0.37f) {
        ViewerConfig c;
        view::Camera cam;
        cam.fovY = glm::radians(deg);
        c.camera = cam;
        const ViewerConfig back = parseViewerConfig(toJson(c), "memory");
        ASSERT_TRUE(back.camera.has_value());
        EXPECT_EQ(back.camera->fovY, cam.fovY) << deg;
    }
    // And degrees written by a person stay short when saved again.
    const ViewerConfig c = parseViewerConfig(
        json::parse(R"({"camera": {"position": [0, 1, 2], "target": [0, 0, 0], "fovY": 45}})"),
        "memory");
    EXPECT_EQ(toJson(c)["camera"]["fovY"], json(45));
}

TEST(ViewerConfig, ParsedCameraFollowsSceneFileRules) {
    const ViewerConfig c = parseViewerConfig(json::parse(R"({"camera": {
        "position": [0, 0, 5], "target": [0, 0, 0], "up": [0, 2, 1], "near": 0.5, "far": 80}})"),
                                             "memory");
    ASSERT_TRUE(c.camera.has_value());
    EXPECT_EQ(c.camera->position, glm::dvec3(0, 0, 5));
    EXPECT_NEAR(c.camera->forward.z, -1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(c.camera->up, c.camera->forward), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(c.camera->up), 1.0f, 1e-6f);
    EXPECT_NEAR(c.camera->up.y, 1.0f, 1e-6f);
    EXPECT_EQ(c.camera->nearPlane, 0.5f);
    EXPECT_EQ(c.camera->farPlane, 80.0f);
    EXPECT_EQ(c.camera->fovY, view::Camera{}.fovY);
    // A camera that came from a file saves and reloads unchanged.
    EXPECT_TRUE(parseViewerConfig(toJson(c), "memory") == c);
}

TEST(ViewerConfig, Defaults) {
    const ViewerConfig c = parseViewerConfig(json::object(), "empty.json");
    EXPECT_EQ(c.scene, "default");
    EXPECT_FALSE(c.camera.has_value());
    EXPECT_TRUE(c.lightFromScene);
    EXPECT_EQ(c.layout, Layout::Two);
    EXPECT_EQ(c.split, 0.5f);
    ASSERT_EQ(c.panes.size(), 2u);
    for (size_t k = 0; k < c.panes.size(); ++k) EXPECT_EQ(c.panes[k], defaultPane(k));
    EXPECT_EQ(defaultPane(0).show, "lit");
    EXPECT_EQ(c.width, 1280u);
    EXPECT_EQ(c.height, 720u);
    const json j = toJson(c);
    EXPECT_EQ(j["light"], json("scene"));
    EXPECT_FALSE(j.contains("camera"));
    EXPECT_TRUE(parseViewerConfig(j, "memory") == c);
}

TEST(ViewerConfig, MissingPanesArePaddedWithDefaults) {
    const ViewerConfig c = parseViewerConfig(
        json::parse(R"({"layout": "grid", "panes": [{"technique": "shadowmap"}]})"), "memory");
    ASSERT_EQ(c.panes.size(), 4u);
    EXPECT_EQ(c.panes[0].technique, "shadowmap");
    EXPECT_TRUE(c.panes[0].sets.empty());
    for (size_t i = 1; i < 4; ++i) EXPECT_EQ(c.panes[i], defaultPane(i));
}

// The built-in panes (assets/viewer/default_panes.json) are registered techniques with valid
// parameters, and a pane entry replaces only the keys it gives.
TEST(ViewerConfig, BuiltInPanesAreValidAndEntriesReplaceTheirKeys) {
    for (size_t k = 0; k < 8; ++k) {
        const PaneConfig p = defaultPane(k);
        EXPECT_FALSE(p.technique.empty()) << k;
        if (p.technique != shadow::kUnshadowed) {
            EXPECT_NE(shadow::Registry::instance().find(p.technique), nullptr) << p.technique;
        }
    }
    const ViewerConfig c = parseViewerConfig(
        json::parse(
            R"({"layout": "grid", "panes": [{"show": "visibility"}, {}, {}, {"set": {}}]})"),
        "memory");
    PaneConfig shown = defaultPane(0);
    shown.show = "visibility";
    EXPECT_EQ(c.panes[0], shown);
    EXPECT_EQ(c.panes[1], defaultPane(1));
    EXPECT_EQ(c.panes[3].technique, defaultPane(3).technique);
    EXPECT_TRUE(c.panes[3].sets.empty());
}

// Every view a pane offers can be saved and opened again, the flicker view included.
TEST(ViewerConfig, EveryShowModeIsAccepted) {
    for (const std::string show : {"lit", "visibility", "error", "flicker", "debug:list_length"}) {
        const ViewerConfig c = parseViewerConfig(
            json::parse(R"({"layout": "one", "panes": [{"technique": "izb", "set": {"izb.stats":
                "yes"}, "show": ")" +
                        show + R"("}]})"),
            "memory");
        EXPECT_EQ(c.panes[0].show, show);
    }
    EXPECT_THROW(parseViewerConfig(json::parse(R"({"panes": [{"show": "flickers"}]})"), "memory"),
                 std::invalid_argument);
}

TEST(ViewerConfig, SetNamesAreQualifiedAndValuesCanonical) {
    const ViewerConfig c = parseViewerConfig(json::parse(R"({"layout": "one", "panes": [
        {"technique": "izb", "set": {"grid": "2048", "izb.cull": "off", "spp": "32",
                                     "izb.lambda": 0.25, "izb.cascades": 2}}]})"),
                                             "memory");
    const std::vector<std::pair<std::string, std::string>> expected = {{"izb.cascades", "2"},
                                                                       {"izb.cull", "false"},
                                                                       {"izb.grid", "2048"},
                                                                       {"izb.lambda", "0.25"},
                                                                       {"izb.spp", "32"}};
    EXPECT_EQ(c.panes[0].sets, expected);
}

// JSON numbers for a numeric enum (izb.spp: "1" or "32") and every spelling of a boolean, as
// `--set` takes them.
TEST(ViewerConfig, NumbersForNumericEnumsAndBooleanSpellings) {
    const ViewerConfig c = parseViewerConfig(json::parse(R"({"layout": "two", "panes": [
        {"technique": "izb", "set": {"izb.spp": 32, "izb.cull": "yes"}},
        {"technique": "izb", "set": {"izb.spp": 1, "izb.cull": 0, "izb.stats": "on"}}]})"),
                                             "memory");
    EXPECT_EQ(c.panes[0].sets, (std::vector<std::pair<std::string, std::string>>{
                                   {"izb.cull", "true"}, {"izb.spp", "32"}}));
    EXPECT_EQ(c.panes[1].sets,
              (std::vector<std::pair<std::string, std::string>>{
                  {"izb.cull", "false"}, {"izb.spp", "1"}, {"izb.stats", "true"}}));
    const std::string refused =
        refusal(json::parse(R"({"panes": [{"technique": "izb", "set": {"izb.spp": 7}}]})"));
    EXPECT_NE(refused.find("one of: 1, 32, got '7'"), std::string::npos) << refused;
    for (const char* on : {"true", "1", "\"yes\"", "\"on\""}) {
        const ViewerConfig sun = parseViewerConfig(
            json::parse(std::string(R"({"light": {"fromScene": )") + on + "}}"), "memory");
        EXPECT_TRUE(sun.lightFromScene) << on;
    }
    EXPECT_FALSE(parseViewerConfig(json::parse(R"({"light": {"fromScene": "off"}})"), "memory")
                     .lightFromScene);
}

TEST(ViewerConfig, LightAnglesSurviveTheSceneToggle) {
    ViewerConfig c = parseViewerConfig(json::object(), "memory");  // with its two panes
    c.lightFromScene = true;
    c.lightAzimuthDeg = 120.0f;
    c.lightElevationDeg = -10.5f;
    const json j = toJson(c);
    EXPECT_EQ(j["light"]["fromScene"], json(true));
    EXPECT_TRUE(parseViewerConfig(j, "memory") == c);
    const ViewerConfig sun =
        parseViewerConfig(json::parse(R"({"light": {"azimuth": 200, "elevation": 30}})"), "memory");
    EXPECT_FALSE(sun.lightFromScene);
    EXPECT_EQ(sun.lightAzimuthDeg, 200.0f);
    EXPECT_EQ(sun.lightElevationDeg, 30.0f);
}

TEST(ViewerConfig, RefusesMissingFileNamingIt) {
    const fs::path missing = fs::temp_directory_path() / "no_such_viewer_layout.json";
    try {
        readViewerConfig(missing);
        FAIL() << "accepted a missing file";
    } catch (const std::invalid_argument& e) {
        expectSentence(e.what(), missing.string());
        EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    }
}

TEST(ViewerConfig, RefusesBadJson) {
    TempDir dir;
    const fs::path file = dir.path() / "broken.json";
    writeText(file, "{\"layout\": \"two\",\n  \"split\": }");
    try {
        readViewerConfig(file);
        FAIL() << "accepted bad JSON";
    } catch (const std::invalid_argument& e) {
        expectSentence(e.what(), file.string());
        EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
}

TEST(ViewerConfig, RefusesEveryBadValueWithOneSentence) {
    struct Case {
        const char* doc;
        std::vector<std::string> mentions;  // each must appear in the message
    };
    const std::vector<Case> cases = {
        {R"({"colour": 1})", {"unknown key 'colour'"}},
        {R"({"panes": [{"techniqe": "izb"}]})", {"panes[0]", "unknown key 'techniqe'"}},
        {R"({"camera": {"position": [0,0,0], "forward": [0,0,-1], "fov": 40}})",
         {"camera", "unknown key 'fov'"}},
        {R"({"light": {"azimuth": 10, "elev": 5}})", {"light", "unknown key 'elev'"}},
        {R"({"panes": [{"technique": "pcss"}]})",
         {"panes[0].technique", "unknown technique 'pcss'", "izb", "shadowmap"}},
        {R"({"panes": [{"technique": "izb", "set": {"izb.grid": 10}}]})",
         {"panes[0].set", "izb.grid", "64..8192 or auto", "got 10"}},
        {R"({"panes": [{}, {"technique": "shadowmap", "set": {"filter": "blurry"}}]})",
         {"panes[1].set", "shadowmap.filter", "one of: hard, pcf2x2"}},
        {R"({"panes": [{"technique": "izb", "set": {"izb.gird": 1024}}]})",
         {"has no parameter 'izb.gird'", "izb.grid"}},
        {R"({"panes": [{"technique": "izb", "set": {"shadowmap.kernel": 3}}]})",
         {"does not belong to technique 'izb'"}},
        {R"({"panes": [{"technique": "izb", "set": {"grid": 512, "izb.grid": 1024}}]})",
         {"'izb.grid' is set twice"}},
        {R"({"panes": [{"technique": "none", "set": {"izb.grid": 512}}]})",
         {"technique 'none' has no parameters"}},
        {R"({"panes": [{"technique": "izb", "set": [1]}]})",
         {"panes[0].set", "expected an object"}},
        {R"({"layout": "one", "panes": [{}, {}]})", {"layout 'one' has 1 pane(s), got 2"}},
        {R"({"panes": [{}, {}, {}]})", {"layout 'two' has 2 pane(s), got 3"}},
        {R"({"split": 0.99})", {"split", "[0.05, 0.95]"}},
        {R"({"split": 0.01})", {"split", "[0.05, 0.95]"}},
        {R"({"split": "half"})", {"split", "expected a number"}},
        {R"({"layout": "three"})", {"layout", "'three' is not one of one, two, grid"}},
        {R"({"layout": 2})", {"layout", "expected a string"}},
        {R"({"panes": [{"show": "shadows"}]})", {"panes[0].show", "'shadows' is not one of"}},
        {R"({"panes": [{"show": "debug:"}]})", {"panes[0].show", "'debug:'"}},
        // a debug image the technique never draws would be a blank pane
        {R"({"panes": [{"technique": "izb", "show": "debug:nope"}]})",
         {"panes[0].show", "technique 'izb' has no debug image 'nope'", "list_length"}},
        {R"({"panes": [{"technique": "none", "show": "debug:list_length"}]})",
         {"panes[0].show", "it has none"}},
        // ... or does not draw as configured
        {R"({"panes": [{"technique": "izb", "show": "debug:list_length"}]})",
         {"panes[0].show", "debug image 'list_length' needs izb.stats=true", "\"set\""}},
        {R"({"window": [0, 720]})", {"window", "1..16384"}},
        {R"({"window": [1280]})", {"window", "expected [width, height]"}},
        {R"({"window": [1280.5, 720]})", {"window", "integer"}},
        {R"({"light": "sun"})", {"light", "\"scene\""}},
        {R"({"light": {"elevation": 100}})", {"light.elevation", "[-90, 90]"}},
        {R"({"light": {"azimuth": 1e300}})", {"light.azimuth", "too large"}},
        {R"({"light": {"fromScene": 2}})", {"light.fromScene", "true or false"}},
        {R"({"light": {"fromScene": "maybe"}})", {"light.fromScene", "yes/no"}},
        {R"({"camera": {"forward": [0,0,-1]}})", {"camera", "'position'"}},
        {R"({"camera": {"position": [0,0,0], "forward": [0,0,-1], "target": [1,1,1]}})",
         {"camera", "exactly one of 'target' and 'forward'"}},
        {R"({"camera": {"position": [0,0,0], "forward": [0,1,0]}})", {"camera.up", "parallel"}},
        {R"({"camera": {"position": [0,0], "forward": [0,0,-1]}})",
         {"camera.position", "3 numbers"}},
        {R"({"camera": {"position": [0,0,0], "forward": [0,0,-1], "fovY": 180}})",
         {"camera.fovY", "(0, 180)"}},
        {R"({"camera": {"position": [0,0,0], "forward": [0,0,-1], "near": 5, "far": 1}})",
         {"camera", "0 < near < far"}},
        {R"({"scene": ""})", {"scene"}},
        {R"([1, 2])", {"expected an object"}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.doc);
        const std::string message = refusal(json::parse(c.doc));
        expectSentence(message, "layout.json");
        for (const std::string& m : c.mentions)
            EXPECT_NE(message.find(m), std::string::npos) << "'" << m << "' not in: " << message;
    }
}

TEST(ViewerConfig, RefusalsFromAFileNameTheFile) {
    TempDir dir;
    const fs::path file = dir.path() / "wide.json";
    writeText(file, R"({"layout": "grid", "panes": [{}, {}, {}, {}, {}]})");
    try {
        readViewerConfig(file);
        FAIL() << "accepted five panes";
    } catch (const std::invalid_argument& e) {
        expectSentence(e.what(), file.string());
    }
}

TEST(ViewerConfig, WriteIsAtomicAndReadsBack) {
    TempDir dir;
    const fs::path file = dir.path() / "layout.json";
    writeViewerConfig(file, fullConfig());
    EXPECT_TRUE(fs::is_regular_file(file));
    EXPECT_FALSE(fs::exists(metrics::atomicTempPath(file)));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 1);
    EXPECT_TRUE(readViewerConfig(file) == fullConfig());
    // Overwriting replaces the whole file, again without a leftover temporary.
    ViewerConfig small;
    small.layout = Layout::One;
    small.panes = {PaneConfig{"reference", {{"reference.rays", "8"}}, "visibility"}};
    writeViewerConfig(file, small);
    EXPECT_FALSE(fs::exists(metrics::atomicTempPath(file)));
    EXPECT_TRUE(readViewerConfig(file) == small);
}

TEST(ViewerConfig, WriteIntoAMissingFolderThrowsNamingTheFile) {
    TempDir dir;
    const fs::path file = dir.path() / "missing" / "layout.json";
    try {
        writeViewerConfig(file, ViewerConfig{});
        FAIL() << "wrote into a missing folder";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(metrics::atomicTempPath(file)));
}

}  // namespace
}  // namespace shadowlab::viewer
