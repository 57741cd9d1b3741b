#include "apps/shadowlab/scene_setup.h"

#include <stdexcept>

#include "apps/shadowlab/default_scene.h"
#include "framework/scene/framing.h"
#include "framework/scene/load.h"
#include "framework/view/light_space.h"

namespace shadowlab::app {

SceneSetup loadSceneSetup(const std::filesystem::path& path, float aspect,
                          const SceneSetupOptions& options) {
    SceneSetup s;
    const bool builtIn = path.empty() || path == "default";
    scene::LoadOptions load;
    if (options.imageSide > 0)
        load.colorTextureSide = scene::colorTextureSideFor(options.imageSide);
    s.scene = builtIn ? makeDefaultScene() : scene::loadScene(path, load);
    const bool model = !builtIn && scene::isModelFile(path);
    if (model) scene::stageModel(s.scene, aspect, options.ground);
    s.camera = s.scene.camera ? *s.scene.camera : scene::frameCamera(s.scene, aspect);
    s.light = s.scene.lights.empty() ? scene::defaultSun(s.scene) : s.scene.lights.front();
    const bool ground = options.ground == scene::GroundChoice::On ||
                        (options.ground == scene::GroundChoice::SceneDefault && s.scene.ground);
    if (!model && ground) {
        // After the framing, which stays on the scene; a framed camera's clip planes then take
        // the ground in (a scene file's own camera is kept as it is).
        scene::addGround(s.scene);
        if (!s.scene.camera) scene::fitClipPlanes(s.camera, s.scene);
    }
    view::validateLight(s.light);
    return s;
}

scene::GroundChoice parseGroundOption(const std::string& option, const std::string& value) {
    if (const std::optional<scene::GroundChoice> g = scene::parseGroundChoice(value)) return *g;
    throw std::invalid_argument(option + " expects on or off, got '" + value + "'");
}

}  // namespace shadowlab::app
