// Viewer scripts: every event kind parses into its own alternative of ScriptAction with its
// values and defaults, and every malformed script is refused with one sentence that names the
// file and the problem.

#include "apps/viewer/viewer_script.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "tests/apps/cli_test_util.h"

namespace shadowlab::viewer {
namespace {

namespace fs = std::filesystem;

fs::path writeScript(const std::string& name, const std::string& text) {
    const fs::path p = test::suiteDir("viewer_script") / name;
    std::ofstream(p) << text;
    return p;
}

// The event's action as T; fails the test (and gives a default T) when it is another kind.
template <class T>
T actionAs(const ScriptEvent& e) {
    EXPECT_TRUE(std::holds_alternative<T>(e.action)) << "the event at frame " << e.frame;
    return std::holds_alternative<T>(e.action) ? std::get<T>(e.action) : T{};
}

// The message readScript refuses `text` with ("" when it does not).
std::string refusal(const std::string& text) {
    try {
        readScript(writeScript("bad.json", text));
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(ViewerScript, EachKindParsesIntoItsAlternative) {
    const fs::path file = writeScript("all.json", R"([
        {"frame": 1, "set": {"pane": 1, "name": "izb.grid", "value": 256}},
        {"frame": 1, "set": {"pane": 0, "name": "shadowmap.filter", "value": "hard"}},
        {"frame": 2, "mouse": [100, 200.5], "down": true},
        {"frame": 3, "save": "layout.json"},
        {"frame": 4, "wait": "reference"},
        {"frame": 5, "scene": "default"},
        {"frame": 6, "resize": [64, 48]},
        {"frame": 7, "window": "iconify"}, {"frame": 7, "window": "restore"},
        {"frame": 7, "window": "close"},
        {"frame": 8, "camera": "fly"}, {"frame": 8, "camera": "orbit"},
        {"frame": 9, "key": "W", "down": true}, {"frame": 9, "key": "LEFT"},
        {"frame": 10, "animation": "play", "time": 2.5}, {"frame": 10, "animation": "pause"},
        {"frame": 11, "click": "pane0/shadowmap.resolution", "at": 0.0},
        {"frame": 12, "click": "button/export"}])");
    const std::vector<ScriptEvent> events = readScript(file);
    ASSERT_EQ(events.size(), 18u);
    EXPECT_EQ(events[0].frame, 1);
    EXPECT_EQ(events[17].frame, 12);
    const SetParam set = actionAs<SetParam>(events[0]);
    EXPECT_EQ(set.pane, 1u);
    EXPECT_EQ(set.name, "izb.grid");
    EXPECT_EQ(set.value, "256") << "a number as JSON text";
    EXPECT_EQ(actionAs<SetParam>(events[1]).value, "hard") << "a string as is";
    const Mouse mouse = actionAs<Mouse>(events[2]);
    EXPECT_EQ(mouse.x, 100.0f);
    EXPECT_EQ(mouse.y, 200.5f);
    EXPECT_TRUE(mouse.down);
    EXPECT_EQ(actionAs<Save>(events[3]).file, fs::path("layout.json"));
    actionAs<WaitReference>(events[4]);  // no values
    EXPECT_EQ(actionAs<SwitchScene>(events[5]).path, "default");
    const Resize resize = actionAs<Resize>(events[6]);
    EXPECT_EQ(resize.width, 64);
    EXPECT_EQ(resize.height, 48);
    EXPECT_EQ(actionAs<WindowOp>(events[7]).action, WindowAction::Iconify);
    EXPECT_EQ(actionAs<WindowOp>(events[8]).action, WindowAction::Restore);
    EXPECT_EQ(actionAs<WindowOp>(events[9]).action, WindowAction::Close);
    EXPECT_EQ(actionAs<SetCamera>(events[10]).mode, CameraMode::Fly);
    EXPECT_EQ(actionAs<SetCamera>(events[11]).mode, CameraMode::Orbit);
    const Key w = actionAs<Key>(events[12]);
    EXPECT_EQ(w.code, GLFW_KEY_W);
    EXPECT_TRUE(w.down);
    const Key left = actionAs<Key>(events[13]);
    EXPECT_EQ(left.code, GLFW_KEY_LEFT);
    EXPECT_FALSE(left.down) << "\"down\" defaults to false";
    const Animation play = actionAs<Animation>(events[14]);
    EXPECT_EQ(play.playback, Playback::Play);
    ASSERT_TRUE(play.time.has_value());
    EXPECT_EQ(*play.time, 2.5);
    const Animation pause = actionAs<Animation>(events[15]);
    EXPECT_EQ(pause.playback, Playback::Pause);
    EXPECT_FALSE(pause.time.has_value());
    const Click click = actionAs<Click>(events[16]);
    EXPECT_EQ(click.target, "pane0/shadowmap.resolution");
    EXPECT_EQ(click.at, 0.0f);
    EXPECT_EQ(actionAs<Click>(events[17]).at, 0.5f) << "the middle by default";
}

TEST(ViewerScript, AnEmptyScriptHasNoEvents) {
    EXPECT_TRUE(readScript(writeScript("empty.json", "[]")).empty());
}

TEST(ViewerScript, AFileThatIsNoScriptIsRefused) {
    const std::string missing = (test::suiteDir("viewer_script") / "missing.json").string();
    try {
        readScript(missing);
        ADD_FAILURE() << "a missing file was read";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("cannot be read"), std::string::npos) << e.what();
    }
    EXPECT_NE(refusal("[{\"frame\": 1,").find("is not valid JSON"), std::string::npos);
    EXPECT_NE(refusal("{}").find("must be an array of events"), std::string::npos);
}

// Each malformed event, and the words its refusal must have.
TEST(ViewerScript, MalformedEventsAreRefusedWithOneSentence) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {R"([3])", "every event needs a \"frame\" >= 0."},
        {R"([{"save": "a.json"}])", "every event needs a \"frame\""},
        {R"([{"frame": -1, "save": "a.json"}])", "every event needs a \"frame\""},
        {R"([{"frame": 1.5, "save": "a.json"}])", "every event needs a \"frame\""},
        {R"([{"frame": 1}])",
         "an event needs one of \"set\", \"mouse\", \"save\", \"wait\", "
         "\"scene\", \"resize\", \"window\", \"camera\", \"key\", "
         "\"animation\" or \"click\"."},
        {R"([{"frame": 1, "down": true}])", "an event needs one of"},
        {R"([{"frame": 1, "save": "a.json", "scene": "default"}])",
         "not both \"save\" and \"scene\""},
        {R"([{"frame": 1, "set": {"pane": 0, "name": "izb.grid", "value": 1}, "mouse": [1, 2]}])",
         "not both \"set\" and \"mouse\""},
        {R"([{"frame": 1, "save": "a.json", "down": true}])", "a \"save\" event has no \"down\""},
        {R"([{"frame": 1, "click": "button/export", "time": 1}])",
         "a \"click\" event has no \"time\""},
        {R"([{"frame": 1, "wait": "reference", "comment": "x"}])",
         "a \"wait\" event has no \"comment\""},
        {R"([{"frame": 1, "set": {"pane": 0, "name": "izb.grid"}}])",
         "\"set\" needs \"pane\", \"name\", \"value\""},
        {R"([{"frame": 1, "set": {"pane": -1, "name": "izb.grid", "value": 1}}])", "\"set\" needs"},
        {R"([{"frame": 1, "set": {"pane": 0, "name": "izb.grid", "value": 1, "x": 2}}])",
         "\"set\" has no \"x\""},
        {R"([{"frame": 1, "mouse": [1]}])", "\"mouse\" must be [x, y]"},
        {R"([{"frame": 1, "mouse": "here"}])", "\"mouse\" must be [x, y]"},
        {R"([{"frame": 1, "mouse": [1, 2], "down": 1}])", "\"down\" must be true or false"},
        {R"([{"frame": 1, "save": 3}])", "\"save\" must be a non-empty string"},
        {R"([{"frame": 1, "save": ""}])", "\"save\" must be a non-empty string"},
        {R"([{"frame": 1, "wait": "forever"}])", "\"wait\" must be \"reference\""},
        {R"([{"frame": 1, "scene": ""}])", "\"scene\" must be a non-empty string"},
        {R"([{"frame": 1, "resize": [0, 5]}])", "\"resize\" must be [width, height], both >= 1"},
        {R"([{"frame": 1, "resize": [1.5, 2]}])", "\"resize\" must be"},
        {R"([{"frame": 1, "resize": [4]}])", "\"resize\" must be"},
        {R"([{"frame": 1, "window": "maximise"}])",
         "\"window\" must be \"iconify\", \"restore\" or \"close\""},
        {R"([{"frame": 1, "camera": "top"}])", "\"camera\" must be \"fly\" or \"orbit\""},
        {R"([{"frame": 1, "key": "w"}])", "unknown key \"w\""},
        {R"([{"frame": 1, "key": "SPACE"}])", "unknown key \"SPACE\""},
        {R"([{"frame": 1, "key": 87}])", "\"key\" must be a capital letter"},
        {R"([{"frame": 1, "key": "W", "down": "yes"}])", "\"down\" must be true or false"},
        {R"([{"frame": 1, "animation": "stop"}])", "\"animation\" must be \"play\" or \"pause\""},
        {R"([{"frame": 1, "animation": "play", "time": -1}])", "\"time\" must be a number >= 0"},
        {R"([{"frame": 1, "animation": "play", "time": "2"}])", "\"time\" must be a number >= 0"},
        {R"([{"frame": 1, "click": ""}])", "\"click\" must be a non-empty string"},
        {R"([{"frame": 1, "click": "button/export", "at": 1.5}])", "\"at\" must be in [0, 1]"},
        {R"([{"frame": 1, "click": "button/export", "at": "left"}])", "\"at\" must be in [0, 1]"},
    };
    const std::string file = (test::suiteDir("viewer_script") / "bad.json").string();
    for (const auto& [text, words] : cases) {
        const std::string message = refusal(text);
        ASSERT_FALSE(message.empty()) << "accepted: " << text;
        EXPECT_EQ(message.rfind("script '" + file + "': ", 0), 0u) << message;
        EXPECT_NE(message.find(words), std::string::npos) << text << "\n  " << message;
        // One sentence: a full stop at the end and nowhere else after the file name.
        const std::string problem = message.substr(file.size() + 11);  // after "script 'F': "
        EXPECT_EQ(problem.back(), '.') << message;
        EXPECT_EQ(problem.find(". "), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

// The refusal says which event: by position (from 1) and frame.
TEST(ViewerScript, ARefusalNamesTheEvent) {
    const std::string message = refusal(R"([{"frame": 0, "wait": "reference"},
        {"frame": 3, "resize": [0, 0]}])");
    EXPECT_NE(message.find("event 2 (frame 3): \"resize\""), std::string::npos) << message;
}

}  // namespace
}  // namespace shadowlab::viewer
