#include "apps/viewer/viewer_script.h"

#include <GLFW/glfw3.h>

#include <fstream>
#include <stdexcept>

namespace shadowlab::viewer {

std::vector<ScriptEvent> readScript(const std::filesystem::path& file) {
    const std::string where = "script '" + file.string() + "': ";
    std::ifstream in(file);
    if (!in) throw std::invalid_argument(where + "cannot be read.");
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw std::invalid_argument(where + "is not valid JSON (" + e.what() + ").");
    }
    if (!doc.is_array()) throw std::invalid_argument(where + "must be an array of events.");
    std::vector<ScriptEvent> events;
    for (const nlohmann::json& j : doc) {
        ScriptEvent e;
        if (!j.is_object() || !j.contains("frame") || !j["frame"].is_number_integer() ||
            j["frame"].get<int>() < 0)
            throw std::invalid_argument(where + "every event needs a \"frame\" >= 0.");
        e.frame = j["frame"];
        if (j.contains("set")) {
            const nlohmann::json& s = j["set"];
            if (!s.is_object() || !s.contains("pane") || !s["pane"].is_number_unsigned() ||
                !s.contains("name") || !s["name"].is_string() || !s.contains("value"))
                throw std::invalid_argument(where + "\"set\" needs \"pane\", \"name\", \"value\".");
            e.pane = s["pane"].get<size_t>();
            e.name = s["name"];
            e.value = s["value"].is_string() ? s["value"].get<std::string>() : s["value"].dump();
        } else if (j.contains("mouse")) {
            const nlohmann::json& m = j["mouse"];
            if (!m.is_array() || m.size() != 2 || !m[0].is_number() || !m[1].is_number())
                throw std::invalid_argument(where + "\"mouse\" must be [x, y].");
            e.mouse = std::pair<float, float>(m[0].get<float>(), m[1].get<float>());
            e.down = j.value("down", false);
        } else if (j.contains("save") && j["save"].is_string()) {
            e.save = j["save"].get<std::string>();
        } else if (j.contains("wait") && j["wait"] == "reference") {
            e.waitReference = true;
        } else if (j.contains("scene") && j["scene"].is_string()) {
            e.scene = j["scene"].get<std::string>();
        } else if (j.contains("resize")) {
            const nlohmann::json& r = j["resize"];
            if (!r.is_array() || r.size() != 2 || !r[0].is_number_integer() ||
                !r[1].is_number_integer() || r[0].get<int>() < 1 || r[1].get<int>() < 1)
                throw std::invalid_argument(where +
                                            "\"resize\" must be [width, height], both >= 1.");
            e.resize = std::pair<int, int>(r[0].get<int>(), r[1].get<int>());
        } else if (j.contains("camera") && (j["camera"] == "fly" || j["camera"] == "orbit")) {
            e.camera = j["camera"].get<std::string>();
        } else if (j.contains("key") && j["key"].is_string()) {
            const std::string k = j["key"];
            if (k.size() == 1 && k[0] >= 'A' && k[0] <= 'Z')
                e.key = GLFW_KEY_A + (k[0] - 'A');
            else if (k == "LEFT")
                e.key = GLFW_KEY_LEFT;
            else if (k == "RIGHT")
                e.key = GLFW_KEY_RIGHT;
            else if (k == "UP")
                e.key = GLFW_KEY_UP;
            else if (k == "DOWN")
                e.key = GLFW_KEY_DOWN;
            else
                throw std::invalid_argument(where + "unknown key \"" + k + "\".");
            e.down = j.value("down", false);
        } else if (j.contains("animation") &&
                   (j["animation"] == "play" || j["animation"] == "pause")) {
            e.animation = j["animation"].get<std::string>();
            if (j.contains("time")) {
                if (!j["time"].is_number() || !(j["time"].get<double>() >= 0.0))
                    throw std::invalid_argument(where + "\"time\" must be a number >= 0.");
                e.time = j["time"].get<double>();
            }
        } else if (j.contains("click") && j["click"].is_string()) {
            e.click = j["click"].get<std::string>();
            e.at = j.value("at", 0.5f);
            if (!(e.at >= 0.0f && e.at <= 1.0f))
                throw std::invalid_argument(where + "\"at\" must be in [0, 1].");
        } else if (j.contains("window") && (j["window"] == "iconify" || j["window"] == "restore" ||
                                            j["window"] == "close")) {
            e.window = j["window"].get<std::string>();
        } else {
            throw std::invalid_argument(where +
                                        "an event needs one of \"set\", \"mouse\", \"save\", "
                                        "\"wait\", \"scene\", \"resize\", \"window\", \"camera\", "
                                        "\"key\", \"animation\" or \"click\".");
        }
        events.push_back(std::move(e));
    }
    return events;
}

}  // namespace shadowlab::viewer
