#pragma once
// The viewer's saved layout: which scene, camera and light, how the window is split into panes
// and what each pane shows. Read with `shadowlab-viewer --config FILE`, written by the "save
// layout" button. No GPU, no window: the viewer applies a ViewerConfig, this file only reads,
// validates and writes it.
//
// FORMAT. Every key is optional; unknown keys at any level are errors naming the key and the
// file. Angles are in degrees.
//
//   {
//     "scene": "default",                a scene file path (as on the command line: relative to
//                                        the working directory) or "default", the built-in one
//     "ground": true,                    a ground plane under the scene, as --ground on|off
//                                        (default: on for a bare model, else the scene file's;
//                                        written only when given)
//     "camera": CAMERA,                  default: the scene's camera, else its framing
//     "light": "scene"                   the scene's first light (the default), or a sun:
//           or { "azimuth": 0,           degrees about +Y from +X, finite
//                "elevation": 45,        degrees above the horizon, in [-90, 90]
//                "fromScene": false },   true keeps the angles (for the UI's toggle) but uses the
//                                        scene's light; written only when true
//     "layout": "two",                   one | two (a split line) | grid (2x2)
//     "split": 0.5,                      two: the split line's x as a fraction of the width,
//                                        in [0.05, 0.95]
//     "panes": [                         at most paneCount(layout); pane k starts as
//                                        defaultPane(k) and each key given replaces its
//       { "technique": "izb",            a registered technique, or "none" (no shadows)
//         "set": { "izb.grid": 1024 },   parameter values: qualified or local names; numbers,
//                                        booleans or strings ("auto"), validated against the
//                                        technique's declarations; as --set takes them
//                                        (true/1/yes/on, "izb.spp": 32)
//         "show": "lit" }                lit | visibility | error (against the reference) |
//     ],                                 flicker (against a reference of every frame) |
//                                        debug:<name> (a debug image the technique declares
//                                        and draws with the pane's "set")
//     "window": [1280, 720],             window size in pixels, each in 1..16384
//     "overlays": true                   each pane's overlay and colour bar (false: the bare
//   }                                    images, for figures)
//
//   CAMERA: as in scene files (framework/scene/scene_file.h):
//     { "position": [x, y, z],           (required)
//       "target": [x, y, z]  or  "forward": [x, y, z],   (one of them required)
//       "up": [0, 1, 0],                 made orthogonal to forward; not parallel to it
//       "fovY": 45,                      degrees, in (0, 180)
//       "near": 0.05, "far": 500 }       0 < near < far
//
// toJson writes "forward" (never "target") and every key, so that reading a written file gives
// back the same ViewerConfig exactly (floats are written with enough digits, and a forward/up
// that is already unit and orthogonal is kept bit for bit rather than renormalised). "set" keeps
// its values as the canonical text of ParamDecl::valueText, in name order (JSON objects are
// unordered).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/scene/model_stage.h"
#include "framework/view/camera.h"

namespace shadowlab::viewer {

enum class Layout { One, Two, Grid };  // one pane; two panes with a split line; 2x2

size_t paneCount(Layout l);      // 1, 2, 4
const char* toString(Layout l);  // "one", "two", "grid" (the file's names)

struct PaneConfig {
    // A registered technique (shadow::Registry) or shadow::kUnshadowed; a pane read from a
    // file or made without one is defaultPane(k), never this empty name.
    std::string technique;
    std::vector<std::pair<std::string, std::string>> sets;  // qualified "izb.grid" -> "1024"
    std::string show = "lit";  // "lit", "visibility", "error", "flicker" or "debug:<name>"

    bool operator==(const PaneConfig&) const = default;
};

struct ViewerConfig {
    std::string scene = "default";       // scene file path or "default"
    std::optional<view::Camera> camera;  // absent: the scene's camera / framing
    scene::GroundChoice ground = scene::GroundChoice::SceneDefault;  // as app::SceneSetupOptions
    float lightAzimuthDeg = 0, lightElevationDeg = 45;
    bool lightFromScene = true;  // true: the scene's first light; else the azimuth/elevation sun
    Layout layout = Layout::Two;
    float split = 0.5f;                   // Two: the split line's x as a fraction of the width
    std::vector<PaneConfig> panes;        // paneCount(layout) after readViewerConfig
    uint32_t width = 1280, height = 720;  // window size
    bool overlays = true;  // each pane's overlay and colour bar (off: the bare images)

    // Field by field; cameras compare every member exactly (view::Camera has no operator==).
    bool operator==(const ViewerConfig& o) const;
};

// Pane k where nobody named a technique: entry k (modulo their count) of the built-in panes,
// assets/viewer/default_panes.json, embedded at build time.
PaneConfig defaultPane(size_t index);

// Throws std::invalid_argument with one sentence naming the file and the problem: unreadable,
// not JSON, unknown key, bad value, unknown technique, invalid parameter value (with its range),
// more panes than the layout has.
ViewerConfig readViewerConfig(const std::filesystem::path& file);
// The same from parsed JSON; `source` names the file in messages.
ViewerConfig parseViewerConfig(const nlohmann::json& j, const std::string& source);

nlohmann::json toJson(const ViewerConfig& c);
// Atomic (metrics::writeTextFileAtomic): a crash mid-save never leaves a torn layout. Throws
// std::runtime_error naming the file.
void writeViewerConfig(const std::filesystem::path& file, const ViewerConfig& c);

}  // namespace shadowlab::viewer
