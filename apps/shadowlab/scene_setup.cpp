#include "apps/shadowlab/scene_setup.h"

#include "apps/shadowlab/default_scene.h"
#include "framework/scene/framing.h"
#include "framework/scene/load.h"
#include "framework/view/light_space.h"

namespace shadowlab::app {

SceneSetup loadSceneSetup(const std::filesystem::path& path, float aspect) {
    SceneSetup s;
    s.scene = path.empty() || path == "default" ? makeDefaultScene() : scene::loadScene(path);
    s.camera = s.scene.camera ? *s.scene.camera : scene::frameCamera(s.scene, aspect);
    s.light = s.scene.lights.empty() ? scene::defaultSun(s.scene) : s.scene.lights.front();
    view::validateLight(s.light);
    return s;
}

}  // namespace shadowlab::app
