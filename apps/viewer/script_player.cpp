#include "apps/viewer/script_player.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <variant>

namespace shadowlab::viewer {

// One overload per alternative of ScriptAction, and no catch-all: std::visit refuses to compile
// while a kind has none.
struct ScriptPlayer::Apply {
    ScriptPlayer& player;
    ViewerState& state;
    GLFWwindow* window;
    int frame;

    void operator()(const SetParam& e) const {
        if (e.pane >= state.panes.all.size())
            throw std::invalid_argument("the script sets pane " + std::to_string(e.pane) +
                                        ", which the layout does not have");
        Pane& pane = *state.panes.all[e.pane];
        pane.params().set(e.name, e.value);
        pane.changed();
    }
    void operator()(const Mouse& e) const { player.m_mouse = Pointer{e.x, e.y, e.down}; }
    void operator()(const Save& e) const { writeViewerConfig(e.file, currentConfig(state)); }
    void operator()(const WaitReference&) const {
        const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(1);
        for (const auto& p : state.panes.all)
            while (p->referenceRunning() && std::chrono::steady_clock::now() < until)
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    void operator()(const SwitchScene& e) const { switchScene(state, e.path); }
    void operator()(const Resize& e) const { glfwSetWindowSize(window, e.width, e.height); }
    void operator()(const WindowOp& e) const {
        switch (e.action) {
            case WindowAction::Iconify:
                glfwIconifyWindow(window);
                break;
            case WindowAction::Restore:
                glfwRestoreWindow(window);
                break;
            case WindowAction::Close:
                glfwSetWindowShouldClose(window, GLFW_TRUE);
                break;
        }
    }
    void operator()(const SetCamera& e) const { setFly(state, e.mode == CameraMode::Fly); }
    void operator()(const Key& e) const {
        if (e.down) {
            player.m_keys.insert(e.code);
        } else {
            player.m_keys.erase(e.code);
            ImGui::GetIO().KeysDown[e.code] = false;
        }
    }
    void operator()(const Animation& e) const {
        // Jump there: the next advance() applies it to the moving object too.
        if (e.time) state.nav.animationTime = std::max(0.0, *e.time - 1e-3);
        setPlaying(state, e.playback == Playback::Play);
    }
    void operator()(const Click& e) const {
        auto it = state.ui.widgetRects.find(e.target);
        if (it == state.ui.widgetRects.end())
            throw std::invalid_argument("the script clicks '" + e.target +
                                        "', which the panel did not draw");
        const WidgetRect& r = it->second;
        // Inside the widget by a pixel at either end, on its middle line.
        const float x = r.x0 + 1.0f + e.at * std::max(0.0f, r.x1 - r.x0 - 2.0f);
        const float y = 0.5f * (r.y0 + r.y1);
        player.m_clicks[frame] = {x, y, false};
        player.m_clicks[frame + 1] = {x, y, true};
        player.m_clicks[frame + 2] = {x, y, false};
    }
};

void ScriptPlayer::play(int frame, ViewerState& state, GLFWwindow* window) {
    const Apply apply{*this, state, window, frame};
    for (const ScriptEvent& e : m_events)
        if (e.frame == frame) std::visit(apply, e.action);
    if (auto c = m_clicks.find(frame); c != m_clicks.end()) m_mouse = c->second;
    ImGuiIO& io = ImGui::GetIO();
    if (m_mouse) {
        io.MousePos = ImVec2(m_mouse->x, m_mouse->y);
        io.MouseDown[0] = m_mouse->down;
    }
    for (int k : m_keys) io.KeysDown[k] = true;  // held keys, as the backend's callback sets them
}

}  // namespace shadowlab::viewer
