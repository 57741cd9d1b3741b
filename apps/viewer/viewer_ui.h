#pragma once
// The viewer's state and its ImGui interface: the control panel (layout, light, one section per
// pane with its technique, what it shows, its parameters and its timing table), the pane labels,
// and the mouse and keyboard camera.

#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "apps/shadowlab/scene_setup.h"
#include "apps/viewer/layout.h"
#include "apps/viewer/pane.h"
#include "apps/viewer/param_panel.h"
#include "apps/viewer/viewer_config.h"
#include "framework/render/gpu_scene.h"
#include "framework/view/camera_controls.h"

namespace shadowlab::viewer {

struct ViewerState {
    gpu::Device* device = nullptr;
    ViewerConfig config;
    std::filesystem::path configPath;
    std::unique_ptr<app::SceneSetup> setup;
    std::unique_ptr<scene::Scene> baseScene;  // the scene at t = 0, when an object moves
    std::unique_ptr<render::GpuScene> gpuScene;
    view::Camera lens;  // fov and clip planes
    view::OrbitController orbit;
    bool fly = false;  // fly (WASD + mouse look) instead of orbit
    view::FlyController flyCam;
    view::Light light;         // the scene's first light, as edited in the panel (spot controls)
    bool playing = false;      // the scene's animation (camera path, light rotation)
    double animationTime = 0;  // seconds
    std::vector<std::unique_ptr<Pane>> panes;
    bool dragging = false;       // the camera is being dragged (panes render at half size)
    bool draggingSplit = false;  // the split line is
    std::string status;          // the last save, or an error
    std::filesystem::path exportDir = ".";    // screenshots and EXR exports from the panel
    std::filesystem::path screenshotRequest;  // set by the panel: written after the next frame
    char scenePath[512] = {};                 // the scene picker's text field
    // Last frame's parameter widgets, "pane<k>/<qualified name>" (k from 0): scripted clicks.
    std::map<std::string, WidgetRect> widgetRects;
};

// Replaces the scene (a scene file, a glTF/OBJ model, or "default"); the panes keep their
// techniques, parameters and what they show. Throws with one sentence (the old scene stays).
void switchScene(ViewerState& state, const std::string& path);

// Adds a pane per config on the current scene (techniques, parameters, what they show).
void makePanes(ViewerState& state, const std::vector<PaneConfig>& panes);
bool hasMovingObject(const scene::Scene& scene);

// Writes every pane's visibility as <dir>/pane<k>_visibility.exr (channel "visibility").
void exportVisibility(const ViewerState& state, const std::filesystem::path& dir);

// An orbit around the scene's centre, placed where `camera` is.
view::OrbitController orbitFor(const view::Camera& camera, const scene::Scene& scene);

// Mouse (left drag: orbit, right drag: pan, wheel: zoom, drag on the split line: move it) and
// keys (GLFW key codes, as ImGui 1.86's GLFW backend reports them: W/S zoom, A/D and arrows
// orbit), where ImGui does not want them. Invalidates the panes
// when the camera moves.
void handleInput(ViewerState& state, int width);
void drawPanel(ViewerState& state, int width, int height);
void drawPaneLabels(const ViewerState& state, const std::vector<Rect>& rects);

// This frame's camera and light: orbit or fly, the panel's sun or the (edited) scene light, the
// scene's animation at animationTime.
view::Camera currentCamera(const ViewerState& state);
view::Light currentLight(const ViewerState& state);
// Switches between orbit and fly; each starts where the other left the camera.
void setFly(ViewerState& state, bool fly);
// Plays or pauses the animation; paused, the camera stays where its path took it.
void setPlaying(ViewerState& state, bool playing);
// Advances the animation by dt seconds when playing (the panes re-render).
void advance(ViewerState& state, float dt);

// The state as a config (what "save layout" writes).
ViewerConfig currentConfig(const ViewerState& state);

}  // namespace shadowlab::viewer
