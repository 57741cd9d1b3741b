#include "apps/viewer/viewer_state.h"

#include <cmath>

#include "framework/metrics/image_io.h"
#include "framework/scene/animation.h"
#include "framework/shadow/registry.h"

namespace shadowlab::viewer {

namespace {

// The scene a layout's panes are made on: `setup` uploaded, and its t = 0 copy when an object
// moves. The view starts at the scene's own camera and light.
void placeScene(ViewerState& s, std::unique_ptr<app::SceneSetup> setup, const std::string& path) {
    s.scene.gpuScene = std::make_unique<render::GpuScene>(*s.scene.device, setup->scene);
    s.scene.setup = std::move(setup);
    s.scene.path = path;
    s.scene.baseScene = hasMovingObject(s.scene.setup->scene)
                            ? std::make_unique<scene::Scene>(s.scene.setup->scene)
                            : nullptr;
    s.nav.lens = s.scene.setup->camera;
    s.nav.orbit = orbitFor(s.nav.lens, s.scene.setup->scene);
    s.nav.sceneLight = s.scene.setup->light;
    s.nav.fly = false;
    s.nav.animationTime = 0.0;
}

// The layout's panes, each as "save layout" would write it.
std::vector<PaneConfig> paneConfigs(const PaneSet& panes) {
    std::vector<PaneConfig> out;
    for (size_t i = 0; i < panes.shown(); ++i) {
        Pane& pane = *panes.all[i];
        PaneConfig p;
        p.technique = pane.technique();
        p.show = pane.show;
        if (p.technique != shadow::kUnshadowed) {
            const shadow::ParamSet& params = pane.params();
            for (const shadow::ParamDecl& d : params.decls())
                p.sets.emplace_back(p.technique + "." + d.name, d.valueText(params.value(d.name)));
        }
        out.push_back(std::move(p));
    }
    return out;
}

}  // namespace

void initState(ViewerState& s, gpu::Device& device, const ViewerConfig& config) {
    s.scene.device = &device;
    s.scene.ground = config.ground;
    s.width = config.width;
    s.height = config.height;
    placeScene(s,
               std::make_unique<app::SceneSetup>(
                   app::loadSceneSetup(config.scene, float(config.width) / float(config.height),
                                       {config.ground, std::max(config.width, config.height)})),
               config.scene);
    if (config.camera) {
        s.nav.lens = *config.camera;
        s.nav.orbit = orbitFor(s.nav.lens, s.scene.setup->scene);
    }
    s.nav.lightFromScene = config.lightFromScene;
    s.nav.sunAzimuthDeg = config.lightAzimuthDeg;
    s.nav.sunElevationDeg = config.lightElevationDeg;
    s.panes.layout = config.layout;
    s.panes.split = config.split;
    s.ui.overlays = config.overlays;
    makePanes(s.panes, s.scene, config.panes);
}

void switchScene(ViewerState& s, const std::string& path) {
    auto setup = std::make_unique<app::SceneSetup>(
        app::loadSceneSetup(path, float(std::max(1u, s.width)) / float(std::max(1u, s.height)),
                            {s.scene.ground, std::max(s.width, s.height)}));
    // Panes first (their runners and reference jobs use the scene), then the scene itself.
    const std::vector<PaneConfig> panes = paneConfigs(s.panes);
    s.panes.all.clear();
    placeScene(s, std::move(setup), path);
    makePanes(s.panes, s.scene, panes);
}

void makePanes(PaneSet& panes, const SceneState& scene, const std::vector<PaneConfig>& configs) {
    for (const PaneConfig& pc : configs) {
        auto pane = std::make_unique<Pane>(*scene.device, *scene.gpuScene, scene.setup->scene,
                                           pc.technique);
        for (const auto& [name, value] : pc.sets) pane->params().set(name, value);
        pane->show = pc.show;
        panes.all.push_back(std::move(pane));
    }
}

bool hasMovingObject(const scene::Scene& scene) {
    return scene.animation && scene.animation->movingMesh >= 0;
}

void exportVisibility(const PaneSet& panes, const std::filesystem::path& dir) {
    for (size_t i = 0; i < panes.all.size(); ++i) {
        const metrics::ImageF& v = panes.all[i]->visibility();
        if (v.empty()) continue;
        metrics::writeExr(dir / ("pane" + std::to_string(i + 1) + "_visibility.exr"), v,
                          {"visibility"});
    }
}

view::OrbitController orbitFor(const view::Camera& camera, const scene::Scene& scene) {
    const scene::Bounds b = scene.bounds();
    const glm::dvec3 centre = glm::dvec3(b.min + b.max) * 0.5 + scene.origin;
    // The pivot is the point of the camera's own view axis at the centre's depth: the camera
    // keeps its direction (a framed model stays where its framing put it, model_stage.h).
    const glm::dvec3 dir = glm::normalize(glm::dvec3(camera.forward));
    const double distance = std::max(1e-3, glm::dot(centre - camera.position, dir));
    const float yaw = float(std::atan2(dir.x, -dir.z));
    const float pitch = float(std::asin(std::clamp(dir.y, -1.0, 1.0)));
    view::OrbitController orbit(camera.position + dir * distance, distance, yaw, pitch);
    orbit.maxDistance = std::max(orbit.maxDistance, distance * 100.0);
    return orbit;
}

view::Camera currentCamera(const Navigation& nav, const scene::Scene& scene) {
    const auto& anim = scene.animation;
    if (nav.playing && anim && !anim->cameraPath.empty())
        return scene::cameraAt(*anim, nav.animationTime);
    return nav.fly ? nav.flyCam.camera(nav.lens) : nav.orbit.camera(nav.lens);
}

view::Light currentLight(const Navigation& nav, const scene::Scene& scene) {
    view::Light l = nav.sceneLight;
    if (!nav.lightFromScene) {
        l = view::Light{};
        const float az = glm::radians(nav.sunAzimuthDeg);
        const float el = glm::radians(nav.sunElevationDeg);
        l.direction = glm::normalize(
            glm::vec3(std::cos(az) * std::cos(el), -std::sin(el), std::sin(az) * std::cos(el)));
    }
    const auto& anim = scene.animation;
    return anim ? scene::lightAt(*anim, l, nav.animationTime) : l;
}

void setFly(ViewerState& s, bool fly) {
    Navigation& nav = s.nav;
    if (fly == nav.fly) return;
    const scene::Scene& scene = s.scene.setup->scene;
    const view::Camera c = currentCamera(nav, scene);
    nav.fly = fly;
    if (fly) {
        nav.flyCam = view::FlyController(c.position, std::atan2(c.forward.x, -c.forward.z),
                                         std::asin(std::clamp(c.forward.y, -1.0f, 1.0f)));
        // A quarter of the scene per second, whatever its units.
        nav.flyCam.moveSpeed = 0.25 * std::max(1e-6, double(glm::length(scene.bounds().extent())));
    } else {
        nav.orbit = orbitFor(c, scene);
    }
    s.panes.invalidate();
}

void setPlaying(ViewerState& s, bool playing) {
    Navigation& nav = s.nav;
    const scene::Scene& scene = s.scene.setup->scene;
    const auto& anim = scene.animation;
    // Paused, the camera stays where the path took it (and can be moved from there).
    if (nav.playing && !playing && anim && !anim->cameraPath.empty()) {
        nav.orbit = orbitFor(scene::cameraAt(*anim, nav.animationTime), scene);
        nav.fly = false;
    }
    nav.playing = playing;
    s.panes.invalidate();
}

void advance(ViewerState& s, float dt) {
    if (!s.nav.playing || !s.scene.setup->scene.animation || !(dt > 0.0f)) return;
    s.nav.animationTime += double(dt);
    s.panes.invalidate();
    if (!s.scene.baseScene) return;
    // The moving object: a displaced copy of the scene, uploaded again. Its caster clusters,
    // bounds and BVH all follow, so every technique and the reference see the same geometry.
    // The panes are made again on it and keep what they recorded over the animation.
    const std::vector<PaneConfig> panes = paneConfigs(s.panes);
    std::vector<PaneRecord> records;
    for (size_t i = 0; i < panes.size(); ++i) records.push_back(s.panes.all[i]->takeRecord());
    s.panes.all.clear();
    s.scene.setup->scene = scene::animatedScene(*s.scene.baseScene, s.nav.animationTime);
    s.scene.gpuScene = std::make_unique<render::GpuScene>(*s.scene.device, s.scene.setup->scene);
    makePanes(s.panes, s.scene, panes);
    for (size_t i = 0; i < records.size(); ++i)
        s.panes.all[i]->restoreRecord(std::move(records[i]));
}

ViewerConfig currentConfig(const ViewerState& s) {
    ViewerConfig c;
    c.scene = s.scene.path;
    c.ground = s.scene.ground;
    c.camera = currentCamera(s.nav, s.scene.setup->scene);
    c.lightAzimuthDeg = s.nav.sunAzimuthDeg;
    c.lightElevationDeg = s.nav.sunElevationDeg;
    c.lightFromScene = s.nav.lightFromScene;
    c.layout = s.panes.layout;
    c.split = s.panes.split;
    c.panes = paneConfigs(s.panes);
    c.overlays = s.ui.overlays;
    c.width = s.width;
    c.height = s.height;
    return c;
}

}  // namespace shadowlab::viewer
