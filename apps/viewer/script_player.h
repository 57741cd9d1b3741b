#pragma once
// Plays a script (viewer_script.h) into a running viewer, frame by frame, through the same
// paths as the user's input: the mouse and keys go into ImGui's input state (set after the
// backend's NewFrame read the window's, so a scripted drag is handled exactly like a real one),
// parameters through the pane, the window through GLFW. Each event kind is applied by its own
// overload (std::visit): a kind added to ScriptAction without one does not compile.

#include <map>
#include <optional>
#include <set>
#include <vector>

#include "apps/viewer/viewer_script.h"
#include "apps/viewer/viewer_state.h"

struct GLFWwindow;

namespace shadowlab::viewer {

class ScriptPlayer {
  public:
    explicit ScriptPlayer(std::vector<ScriptEvent> events) : m_events(std::move(events)) {}

    // Applies the events of `frame` in the script's order, then puts the input the script
    // holds (its mouse, held keys, a click in progress) into ImGui's input state. Throws
    // std::invalid_argument with one sentence for an event the viewer cannot apply (a pane
    // the layout does not have, a widget the panel did not draw).
    void play(int frame, ViewerState& state, GLFWwindow* window);

    // Whether the script has moved the pointer (from then on it owns it).
    bool holdsMouse() const { return m_mouse.has_value(); }

  private:
    struct Pointer {
        float x = 0, y = 0;  // window pixels
        bool down = false;   // the left button
    };
    struct Apply;  // the visitor: one overload per event kind

    std::vector<ScriptEvent> m_events;
    std::optional<Pointer> m_mouse;   // held until the next mouse event
    std::set<int> m_keys;             // GLFW key codes held down
    std::map<int, Pointer> m_clicks;  // by frame: a click's move, press and release
};

}  // namespace shadowlab::viewer
