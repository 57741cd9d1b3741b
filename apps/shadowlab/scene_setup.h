#pragma once
// What every command renders: a scene (a file, or the built-in default when the path is
// empty or "default"), its camera (the file's, or one framing the scene) and its first light
// (or the default sun), validated. A bare model (.gltf, .glb, .obj) gets the stage of
// framework/scene/model_stage.h: a ground plane, a tight camera and a side sun.

#include <filesystem>

#include "framework/scene/model_stage.h"
#include "framework/scene/scene.h"
#include "framework/view/camera.h"
#include "framework/view/light.h"

namespace shadowlab::app {

struct SceneSetup {
    scene::Scene scene;
    view::Camera camera;
    view::Light light;
};

struct SceneSetupOptions {
    // --ground: SceneDefault is on for a bare model, a scene file's "ground" key, off for the
    // built-in scene (which has a ground of its own).
    scene::GroundChoice ground = scene::GroundChoice::SceneDefault;
    // The longer side of the images the scene is rendered at, for its base-colour textures
    // (scene::colorTextureSideFor); 0: they are left out (nothing shows the lit image).
    uint32_t imageSide = 0;
};

// Throws with one sentence naming the file and the problem.
SceneSetup loadSceneSetup(const std::filesystem::path& path, float aspect,
                          const SceneSetupOptions& options = {});

// "--ground VALUE" as the commands take it: on/off (or another boolean spelling); throws
// std::invalid_argument with one sentence otherwise.
scene::GroundChoice parseGroundOption(const std::string& option, const std::string& value);

}  // namespace shadowlab::app
