#include "apps/viewer/viewer_app.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <string>

#include "apps/viewer/composition.h"
#include "apps/viewer/layout.h"
#include "apps/viewer/pane_overlay.h"
#include "apps/viewer/presenter.h"
#include "apps/viewer/script_player.h"
#include "apps/viewer/swapchain.h"
#include "apps/viewer/viewer_state.h"
#include "apps/viewer/viewer_ui.h"
#include "apps/viewer/window.h"
#include "framework/gpu/device.h"

namespace shadowlab::viewer {

namespace {

// Animation time per frame of a --frames run, seconds (about a lavapipe frame of a small view).
constexpr float kFixedFrameStep = 0.1f;

gpu::DeviceOptions deviceOptions(const ViewerOptions& options) {
    gpu::DeviceOptions o;
    o.validation = options.validation;
    o.deviceName = options.deviceName;
    o.instanceExtensions = surfaceExtensions();
    return o;
}

// The frames of one run: input, the panel, the panes, composition and presentation.
class FrameLoop {
  public:
    FrameLoop(const ViewerOptions& options, GLFWwindow* window, Swapchain& swapchain,
              Presenter& presenter, ViewerState& state)
        : m_options(options),
          m_window(window),
          m_swapchain(swapchain),
          m_presenter(presenter),
          m_state(state),
          m_script(options.script) {}

    // One frame; returns false when the run is over (after --frames frames).
    bool step();

  private:
    bool nextFrame();
    void beginGuiFrame();
    void upload(const Composition& composed, int w, int h);
    std::filesystem::path dueScreenshot();
    void writeScreenshot(const std::filesystem::path& path, bool quietly);

    const ViewerOptions& m_options;
    GLFWwindow* m_window;
    Swapchain& m_swapchain;
    Presenter& m_presenter;
    ViewerState& m_state;
    ScriptPlayer m_script;
    std::string m_lastComposeKey;
    int m_frame = 0;
};

// Counts a frame (a script's frames count without --frames too); returns false when that was
// the last of --frames.
bool FrameLoop::nextFrame() {
    ++m_frame;
    return m_options.frames <= 0 || m_frame < m_options.frames;
}

// ImGui's new frame with this frame's scripted input. A run of N frames (tests, screenshots)
// ignores the real pointer: where Xvfb put it must not show up as hover highlights or tooltips.
void FrameLoop::beginGuiFrame() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    m_script.play(m_frame, m_state, m_window);
    if (m_options.frames > 0 && !m_script.holdsMouse()) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
        for (bool& down : io.MouseDown) down = false;
    }
}

bool FrameLoop::step() {
    glfwPollEvents();
    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(m_window, &fbw, &fbh);
    if (fbw <= 0 || fbh <= 0) {  // minimised: nothing to draw into, frames still count
        glfwWaitEventsTimeout(0.05);
        m_script.play(m_frame, m_state, m_window);
        return nextFrame();
    }
    if (uint32_t(fbw) != m_swapchain.extent().width ||
        uint32_t(fbh) != m_swapchain.extent().height) {
        m_swapchain.recreate(uint32_t(fbw), uint32_t(fbh));
        ImGui_ImplVulkan_SetMinImageCount(std::max(2u, m_swapchain.imageCount()));
    }
    const int w = int(m_swapchain.extent().width), h = int(m_swapchain.extent().height);
    beginGuiFrame();
    ImGui::NewFrame();
    handleInput(m_state, w);
    drawPanel(m_state, w, h);
    // A run of --frames N advances a fixed step a frame, not the wall-clock frame time, so its
    // screenshot is the same on a loaded machine (under load the tests saw other scene states).
    advance(m_state, m_options.frames > 0 ? kFixedFrameStep : ImGui::GetIO().DeltaTime);
    const Composition composed = renderPanes(m_state, w, h);
    drawPaneOverlays(m_state.panes, composed.rects, {.overlays = m_state.ui.overlays});
    ImGui::Render();
    upload(composed, w, h);
    const std::filesystem::path shot = dueScreenshot();
    const Presenter::Outcome outcome =
        m_presenter.present(m_swapchain, ImGui::GetDrawData(), !shot.empty());
    if (outcome != Presenter::Outcome::Presented)
        m_swapchain.recreate(uint32_t(fbw), uint32_t(fbh));
    if (outcome == Presenter::Outcome::Skipped) return true;  // nothing shown: not a frame
    if (!shot.empty()) writeScreenshot(shot, /*quietly=*/m_options.frames == 0);
    return nextFrame();
}

// The composed window, uploaded when it changed.
void FrameLoop::upload(const Composition& composed, int w, int h) {
    if (composed.key == m_lastComposeKey && m_presenter.uploaded(uint32_t(w), uint32_t(h))) return;
    m_presenter.upload(compose(composed.images, composed.rects, w, h, m_swapchain.bgra()),
                       uint32_t(w), uint32_t(h));
    m_lastComposeKey = composed.key;
}

// Where this frame's screenshot goes (empty: none): the last frame of --frames, or the
// panel's button.
std::filesystem::path FrameLoop::dueScreenshot() {
    std::filesystem::path shot;
    if (m_options.frames > 0 && m_frame + 1 == m_options.frames) shot = m_options.screenshot;
    if (!m_state.ui.screenshotRequest.empty()) shot = m_state.ui.screenshotRequest;
    m_state.ui.screenshotRequest.clear();
    return shot;
}

// The presented image to `path`; `quietly`: a failure goes to the status line (the panel's
// button), else it throws (a test's screenshot must not fail quietly).
void FrameLoop::writeScreenshot(const std::filesystem::path& path, bool quietly) {
    try {
        m_presenter.writeScreenshot(path);
        m_state.ui.status = "wrote " + path.string();
    } catch (const std::exception& e) {
        if (!quietly) throw;
        m_state.ui.status = e.what();
    }
}

}  // namespace

uint32_t runViewer(const ViewerOptions& options) {
    const ViewerConfig& config = options.config;
    Window window(int(config.width), int(config.height));
    gpu::Device device(deviceOptions(options));
    Surface surface(device, window);
    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(window.handle(), &fbw, &fbh);
    // The swapchain (and ImGui, which holds the device) go before the surface and the device.
    Swapchain swapchain(device, surface.handle());
    swapchain.recreate(uint32_t(std::max(fbw, 1)), uint32_t(std::max(fbh, 1)));
    Gui gui(device, window, swapchain);

    ViewerState state;
    initState(state, device, config);
    state.ui.configPath = options.configPath;
    state.ui.exportDir = options.exportDir;
    Presenter presenter(device);
    FrameLoop loop(options, window.handle(), swapchain, presenter, state);
    while (!glfwWindowShouldClose(window.handle()) && loop.step()) {
    }
    return device.validationErrors();
}

}  // namespace shadowlab::viewer
