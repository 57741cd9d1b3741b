#pragma once
// Scripted input for tests and demos (`--script FILE`): events applied at given frames, through
// the same paths as the user's input. Mouse events go into ImGui's input state, so a scripted
// drag is handled exactly like a real one; parameter changes go through the pane as the panel's
// widgets do; "save" writes the layout as the button does.
//
//   [ { "frame": 1, "set": { "pane": 0, "name": "izb.grid", "value": 256 } },
//     { "frame": 2, "mouse": [100, 200], "down": true },      held until the next mouse event
//     { "frame": 5, "mouse": [160, 200], "down": false },
//     { "frame": 6, "save": "layout.json" },
//     { "frame": 7, "wait": "reference" },                    waits (up to a minute) until every
//                                                            pane's reference trace finished
//     { "frame": 8, "scene": "assets/scenes/grass.json" },   switches the scene
//     { "frame": 9, "resize": [64, 48] },                    resizes the window
//     { "frame": 10, "window": "iconify" },                  iconify | restore | close
//     { "frame": 11, "camera": "fly" },                      fly | orbit
//     { "frame": 12, "key": "W", "down": true },             a key (a letter, or LEFT, RIGHT,
//                                                            UP, DOWN), held until released
//     { "frame": 13, "animation": "play", "time": 2.0 },     play | pause; "time" (optional)
//                                                            jumps to that many seconds
//     { "frame": 14, "click": "pane0/shadowmap.resolution", "at": 0.0 } ]
//                            (or "button/screenshot", "button/export")
//                            a real mouse click on that parameter's widget (as drawn in the
//                            frame before), `at` of the way along it: pointer moved there at
//                            this frame, pressed at the next, released at the one after

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadowlab::viewer {

struct ScriptEvent {
    int frame = 0;
    // set
    std::optional<size_t> pane;
    std::string name, value;
    // mouse
    std::optional<std::pair<float, float>> mouse;
    bool down = false;
    // save
    std::filesystem::path save;
    // wait
    bool waitReference = false;
    // scene, resize, window
    std::string scene;
    std::optional<std::pair<int, int>> resize;
    std::string window;          // "iconify", "restore" or "close"
    std::string camera;          // "fly" or "orbit"
    int key = -1;                // a GLFW key code
    std::string animation;       // "play" or "pause"
    std::optional<double> time;  // with animation: jump to this time, seconds
    std::string click;           // "pane<k>/<qualified parameter name>"
    float at = 0.5f;             // along the widget, 0 = left end, 1 = right end
};

// Throws std::invalid_argument with one sentence naming the file and the problem.
std::vector<ScriptEvent> readScript(const std::filesystem::path& file);

}  // namespace shadowlab::viewer
