#pragma once
// The viewer's state, in parts with one job each: the scene on the device, the view the panes
// share (camera, light, animation), the panes and their arrangement, and what the interface
// keeps between frames. ViewerState holds them all; the functions below change the scene and
// the view as the panel, the mouse and the script do, and write the state back as a layout.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "apps/shadowlab/scene_setup.h"
#include "apps/viewer/pane.h"
#include "apps/viewer/param_panel.h"
#include "apps/viewer/viewer_config.h"
#include "framework/render/gpu_scene.h"
#include "framework/view/camera_controls.h"

namespace shadowlab::viewer {

// The scene every pane renders, on the host and on the device.
struct SceneState {
    gpu::Device* device = nullptr;
    std::string path = "default";  // as a layout names it: a file or "default"
    scene::GroundChoice ground = scene::GroundChoice::SceneDefault;  // the layout's "ground"
    std::unique_ptr<app::SceneSetup> setup;   // the scene (at the animation's time), camera, light
    std::unique_ptr<scene::Scene> baseScene;  // the scene at t = 0, when an object moves
    std::unique_ptr<render::GpuScene> gpuScene;  // setup's scene, uploaded
};

// The view the panes share: the camera (orbit or fly, and the lens), the light and the clock
// of the scene's animation.
struct Navigation {
    view::Camera lens;  // fov and clip planes
    view::OrbitController orbit;
    bool fly = false;  // fly (WASD + mouse look) instead of orbit
    view::FlyController flyCam;
    bool lightFromScene = true;  // the scene's first light, else the sun below
    float sunAzimuthDeg = 0, sunElevationDeg = 45;
    view::Light sceneLight;    // the scene's first light, as edited in the panel (spot controls)
    bool playing = false;      // the scene's animation (camera path, light rotation)
    double animationTime = 0;  // seconds
};

// The panes and how the window shows them.
struct PaneSet {
    Layout layout = Layout::Two;
    float split = 0.5f;  // Two: the split line's x as a fraction of the pane area
    // At least paneCount(layout); a smaller layout keeps the others for when it grows again.
    std::vector<std::unique_ptr<Pane>> all;
    size_t shown() const { return std::min(paneCount(layout), all.size()); }
    // The view changed: every pane renders again.
    void invalidate() {
        for (auto& p : all) p->invalidate();
    }
};

// What the interface keeps between frames.
struct Interaction {
    bool dragging = false;             // the camera is being dragged (panes render at half size)
    bool draggingSplit = false;        // the split line is
    std::string status;                // the last save, or an error
    std::filesystem::path configPath;  // where "save layout" writes
    std::filesystem::path exportDir = ".";    // screenshots and EXR exports from the panel
    std::filesystem::path screenshotRequest;  // set by the panel: written after the next frame
    char scenePath[512] = {};                 // the scene picker's text field
    bool overlays = true;                     // the panes' overlays and colour bars
    // Last frame's widgets, "pane<k>/<qualified name>" (k from 0) and "button/<name>": the
    // script clicks them (viewer_script.h).
    std::map<std::string, WidgetRect> widgetRects;
};

struct ViewerState {
    SceneState scene;
    Navigation nav;
    PaneSet panes;
    Interaction ui;
    // The window size the layout asked for: saved as is, and the aspect of a loaded scene's
    // own camera.
    uint32_t width = 1280, height = 720;
};

// The state for a layout: its scene, camera, light and panes (the interface part is left as
// it is). Throws with one sentence when the scene does not load.
void initState(ViewerState& state, gpu::Device& device, const ViewerConfig& config);

// Replaces the scene (a scene file, a glTF/OBJ model, or "default"); the panes keep their
// techniques, parameters and what they show. Throws with one sentence (the old scene stays).
void switchScene(ViewerState& state, const std::string& path);

// Adds a pane per config on the scene (techniques, parameters, what they show).
void makePanes(PaneSet& panes, const SceneState& scene, const std::vector<PaneConfig>& configs);
bool hasMovingObject(const scene::Scene& scene);

// Writes every pane's visibility as <dir>/pane<k>_visibility.exr (k from 1, channel
// "visibility").
void exportVisibility(const PaneSet& panes, const std::filesystem::path& dir);

// An orbit placed where `camera` is, looking where it looks, about the point of its view axis
// at the depth of the scene's centre.
view::OrbitController orbitFor(const view::Camera& camera, const scene::Scene& scene);

// This frame's camera and light: orbit or fly, the sun or the (edited) scene light, the
// scene's animation at nav.animationTime.
view::Camera currentCamera(const Navigation& nav, const scene::Scene& scene);
view::Light currentLight(const Navigation& nav, const scene::Scene& scene);
// Switches between orbit and fly; each starts where the other left the camera.
void setFly(ViewerState& state, bool fly);
// Plays or pauses the animation; paused, the camera stays where its path took it.
void setPlaying(ViewerState& state, bool playing);
// Advances the animation by dt seconds when playing (the panes re-render).
void advance(ViewerState& state, float dt);

// The state as a layout (what "save layout" writes): the shown panes, the live camera.
ViewerConfig currentConfig(const ViewerState& state);

}  // namespace shadowlab::viewer
