#pragma once
// What every command renders: a scene (a file, or the built-in default when the path is
// empty or "default"), its camera (the file's, or one framing the scene) and its first light
// (or the default sun), validated.

#include <filesystem>

#include "framework/scene/scene.h"
#include "framework/view/camera.h"
#include "framework/view/light.h"

namespace shadowlab::app {

struct SceneSetup {
    scene::Scene scene;
    view::Camera camera;
    view::Light light;
};

// Throws with one sentence naming the file and the problem.
SceneSetup loadSceneSetup(const std::filesystem::path& path, float aspect);

}  // namespace shadowlab::app
