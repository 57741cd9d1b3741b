#include "apps/viewer/viewer_script.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace shadowlab::viewer {

namespace {

using nlohmann::json;

// Every message is `where` (the file, the event) followed by the problem, one sentence.
[[noreturn]] void fail(const std::string& where, const std::string& problem) {
    throw std::invalid_argument(where + problem);
}

bool downOf(const json& j, const std::string& where) {
    if (!j.contains("down")) return false;
    if (!j["down"].is_boolean()) fail(where, "\"down\" must be true or false.");
    return j["down"].get<bool>();
}

// A string the event's kind must have, not empty.
std::string nameOf(const json& j, const char* kind, const std::string& where) {
    if (!j[kind].is_string() || j[kind].get<std::string>().empty())
        fail(where, std::string("\"") + kind + "\" must be a non-empty string.");
    return j[kind].get<std::string>();
}

ScriptAction parseSet(const json& j, const std::string& where) {
    const json& s = j["set"];
    if (!s.is_object() || !s.contains("pane") || !s["pane"].is_number_unsigned() ||
        !s.contains("name") || !s["name"].is_string() || !s.contains("value"))
        fail(where, "\"set\" needs \"pane\", \"name\", \"value\".");
    for (const auto& [key, value] : s.items())
        if (key != "pane" && key != "name" && key != "value")
            fail(where, "\"set\" has no \"" + key + "\".");
    const json& v = s["value"];
    return SetParam{s["pane"].get<size_t>(), s["name"].get<std::string>(),
                    v.is_string() ? v.get<std::string>() : v.dump()};
}

ScriptAction parseMouse(const json& j, const std::string& where) {
    const json& m = j["mouse"];
    if (!m.is_array() || m.size() != 2 || !m[0].is_number() || !m[1].is_number())
        fail(where, "\"mouse\" must be [x, y].");
    return Mouse{m[0].get<float>(), m[1].get<float>(), downOf(j, where)};
}

ScriptAction parseSave(const json& j, const std::string& where) {
    return Save{nameOf(j, "save", where)};
}

ScriptAction parseWait(const json& j, const std::string& where) {
    if (j["wait"] != "reference") fail(where, "\"wait\" must be \"reference\".");
    return WaitReference{};
}

ScriptAction parseScene(const json& j, const std::string& where) {
    return SwitchScene{nameOf(j, "scene", where)};
}

ScriptAction parseResize(const json& j, const std::string& where) {
    const json& r = j["resize"];
    if (!r.is_array() || r.size() != 2 || !r[0].is_number_integer() || !r[1].is_number_integer() ||
        r[0].get<int>() < 1 || r[1].get<int>() < 1)
        fail(where, "\"resize\" must be [width, height], both >= 1.");
    return Resize{r[0].get<int>(), r[1].get<int>()};
}

ScriptAction parseWindow(const json& j, const std::string& where) {
    const json& w = j["window"];
    if (w == "iconify") return WindowOp{WindowAction::Iconify};
    if (w == "restore") return WindowOp{WindowAction::Restore};
    if (w == "close") return WindowOp{WindowAction::Close};
    fail(where, "\"window\" must be \"iconify\", \"restore\" or \"close\".");
}

ScriptAction parseCamera(const json& j, const std::string& where) {
    if (j["camera"] == "fly") return SetCamera{CameraMode::Fly};
    if (j["camera"] == "orbit") return SetCamera{CameraMode::Orbit};
    fail(where, "\"camera\" must be \"fly\" or \"orbit\".");
}

ScriptAction parseKey(const json& j, const std::string& where) {
    if (!j["key"].is_string())
        fail(where, "\"key\" must be a capital letter, \"LEFT\", \"RIGHT\", \"UP\" or \"DOWN\".");
    const std::string k = j["key"];
    int code = -1;
    if (k.size() == 1 && k[0] >= 'A' && k[0] <= 'Z')
        code = GLFW_KEY_A + (k[0] - 'A');
    else if (k == "LEFT")
        code = GLFW_KEY_LEFT;
    else if (k == "RIGHT")
        code = GLFW_KEY_RIGHT;
    else if (k == "UP")
        code = GLFW_KEY_UP;
    else if (k == "DOWN")
        code = GLFW_KEY_DOWN;
    else
        fail(where, "unknown key \"" + k + "\".");
    return Key{code, downOf(j, where)};
}

ScriptAction parseAnimation(const json& j, const std::string& where) {
    Animation a;
    if (j["animation"] == "play")
        a.playback = Playback::Play;
    else if (j["animation"] == "pause")
        a.playback = Playback::Pause;
    else
        fail(where, "\"animation\" must be \"play\" or \"pause\".");
    if (j.contains("time")) {
        if (!j["time"].is_number() || !(j["time"].get<double>() >= 0.0))
            fail(where, "\"time\" must be a number >= 0.");
        a.time = j["time"].get<double>();
    }
    return a;
}

ScriptAction parseClick(const json& j, const std::string& where) {
    Click c{nameOf(j, "click", where)};
    if (j.contains("at")) {
        if (!j["at"].is_number() || !(j["at"].get<float>() >= 0.0f && j["at"].get<float>() <= 1.0f))
            fail(where, "\"at\" must be in [0, 1].");
        c.at = j["at"].get<float>();
    }
    return c;
}

// An event kind: the key that names it, the other fields it may have (besides "frame"), and
// its parser, which gets the whole event.
struct Kind {
    std::string key;
    std::vector<std::string> fields;
    ScriptAction (*parse)(const json& event, const std::string& where);
};

const std::vector<Kind>& kinds() {
    static const std::vector<Kind> k = {
        {"set", {}, parseSet},         {"mouse", {"down"}, parseMouse},
        {"save", {}, parseSave},       {"wait", {}, parseWait},
        {"scene", {}, parseScene},     {"resize", {}, parseResize},
        {"window", {}, parseWindow},   {"camera", {}, parseCamera},
        {"key", {"down"}, parseKey},   {"animation", {"time"}, parseAnimation},
        {"click", {"at"}, parseClick},
    };
    return k;
}

// "\"set\", \"mouse\", ... or \"click\"", for the message about an event of no kind.
std::string kindList() {
    std::string out;
    for (size_t i = 0; i < kinds().size(); ++i) {
        if (i > 0) out += i + 1 == kinds().size() ? " or " : ", ";
        out += "\"" + kinds()[i].key + "\"";
    }
    return out;
}

// The one kind `j` has; refuses none, two, and a field that kind does not have.
const Kind& kindOf(const json& j, const std::string& where) {
    const Kind* found = nullptr;
    for (const Kind& k : kinds()) {
        if (!j.contains(k.key)) continue;
        if (found)
            fail(where,
                 "an event has one kind, not both \"" + found->key + "\" and \"" + k.key + "\".");
        found = &k;
    }
    if (!found) fail(where, "an event needs one of " + kindList() + ".");
    for (const auto& [key, value] : j.items()) {
        if (key == "frame" || key == found->key) continue;
        if (std::find(found->fields.begin(), found->fields.end(), key) == found->fields.end())
            fail(where, "a \"" + found->key + "\" event has no \"" + key + "\".");
    }
    return *found;
}

}  // namespace

std::vector<ScriptEvent> readScript(const std::filesystem::path& file) {
    const std::string where = "script '" + file.string() + "': ";
    std::ifstream in(file);
    if (!in) fail(where, "cannot be read.");
    json doc;
    try {
        doc = json::parse(in);
    } catch (const std::exception& e) {
        fail(where, "is not valid JSON (" + std::string(e.what()) + ").");
    }
    if (!doc.is_array()) fail(where, "must be an array of events.");
    std::vector<ScriptEvent> events;
    for (size_t i = 0; i < doc.size(); ++i) {
        const json& j = doc[i];
        if (!j.is_object() || !j.contains("frame") || !j["frame"].is_number_integer() ||
            j["frame"].get<int>() < 0)
            fail(where, "every event needs a \"frame\" >= 0.");
        const int frame = j["frame"].get<int>();
        // Which event, by position (from 1) and frame: a script often has several per frame.
        const std::string at =
            where + "event " + std::to_string(i + 1) + " (frame " + std::to_string(frame) + "): ";
        const Kind& kind = kindOf(j, at);
        events.push_back({frame, kind.parse(j, at)});
    }
    return events;
}

}  // namespace shadowlab::viewer
