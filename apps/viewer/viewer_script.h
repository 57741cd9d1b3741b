#pragma once
// Scripted input for tests and demos (`--script FILE`): events applied at given frames, through
// the same paths as the user's input (script_player.h applies them). Mouse events go into
// ImGui's input state, so a scripted drag is handled exactly like a real one; parameter changes
// go through the pane as the panel's widgets do; "save" writes the layout as the button does.
// No window, no GPU here: this file only reads and validates a script.
//
// FORMAT. An array of events, each an object with "frame" (an integer >= 0) and exactly one
// kind, given by its key, with only that kind's own fields:
//
//   [ { "frame": 1, "set": { "pane": 0, "name": "izb.grid", "value": 256 } },
//     { "frame": 2, "mouse": [100, 200], "down": true },      held until the next mouse event
//     { "frame": 5, "mouse": [160, 200], "down": false },     ("down" defaults to false)
//     { "frame": 6, "save": "layout.json" },
//     { "frame": 7, "wait": "reference" },                    waits (up to a minute) until every
//                                                            pane's reference trace finished
//     { "frame": 8, "scene": "assets/scenes/grass.json" },   switches the scene
//     { "frame": 9, "resize": [64, 48] },                    resizes the window, both >= 1
//     { "frame": 10, "window": "iconify" },                  iconify | restore | close
//     { "frame": 11, "camera": "fly" },                      fly | orbit
//     { "frame": 12, "key": "W", "down": true },             a key (a capital letter, or LEFT,
//                                                            RIGHT, UP, DOWN), held until released
//     { "frame": 13, "animation": "play", "time": 2.0 },     play | pause; "time" (optional)
//                                                            jumps to that many seconds, >= 0
//     { "frame": 14, "click": "pane0/shadowmap.resolution", "at": 0.0 } ]
//                            (or "button/screenshot", "button/export")
//                            a real mouse click on that parameter's widget (as drawn in the
//                            frame before), `at` of the way along it (in [0, 1], default 0.5):
//                            pointer moved there at this frame, pressed at the next, released
//                            at the one after
//
// Events of one frame are applied in the file's order.

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace shadowlab::viewer {

// A parameter of a pane, set as the panel's widget would.
struct SetParam {
    size_t pane = 0;    // from 0
    std::string name;   // qualified, "izb.grid"
    std::string value;  // as text: a JSON string as is, anything else as JSON
};

// The pointer, at window pixels, with the left button down or up: held until the next one.
struct Mouse {
    float x = 0, y = 0;
    bool down = false;
};

// Writes the layout, as "save layout" does.
struct Save {
    std::filesystem::path file;
};

// Waits (up to a minute) until no pane's reference trace is running.
struct WaitReference {};

struct SwitchScene {
    std::string path;  // a scene file, a glTF/OBJ model or "default"
};

struct Resize {
    int width = 1, height = 1;  // window pixels, >= 1
};

enum class WindowAction { Iconify, Restore, Close };
struct WindowOp {
    WindowAction action = WindowAction::Restore;
};

enum class CameraMode { Orbit, Fly };
struct SetCamera {
    CameraMode mode = CameraMode::Orbit;
};

// A key pressed (held until released) or released.
struct Key {
    int code = -1;  // a GLFW key code
    bool down = false;
};

enum class Playback { Play, Pause };
struct Animation {
    Playback playback = Playback::Play;
    std::optional<double> time;  // jump to this time first, seconds
};

// A mouse click on a widget the panel drew in the frame before.
struct Click {
    std::string target;  // "pane<k>/<qualified parameter name>" (k from 0) or "button/<name>"
    float at = 0.5f;     // along the widget, 0 = left end, 1 = right end
};

using ScriptAction = std::variant<SetParam, Mouse, Save, WaitReference, SwitchScene, Resize,
                                  WindowOp, SetCamera, Key, Animation, Click>;

struct ScriptEvent {
    int frame = 0;
    ScriptAction action;
};

// Throws std::invalid_argument with one sentence naming the file and the problem: unreadable,
// not JSON, not an array, an event without a frame, with no kind or two, a field its kind does
// not have, or a bad value.
std::vector<ScriptEvent> readScript(const std::filesystem::path& file);

}  // namespace shadowlab::viewer
