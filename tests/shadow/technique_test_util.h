#pragma once
// Shared by the technique tests (IZB, shadow maps, cascades): the default scene at a test
// resolution, generated views, and one frame of a technique.

#include "apps/shadowlab/default_scene.h"
#include "framework/render/gpu_scene.h"
#include "framework/scene/framing.h"
#include "framework/scene/procedural.h"
#include "framework/shadow/frame_runner.h"
#include "framework/shadow/registry.h"

namespace shadowlab::test {

// The default scene, its GPU copy and a frame runner at a test-sized resolution.
struct Fixture {
    explicit Fixture(gpu::Device& device, uint32_t w = 320, uint32_t h = 180)
        : width(w),
          height(h),
          gpuScene(device, scene),
          runner(device, gpuScene, w, h),
          camera(scene::frameCamera(scene, float(w) / float(h))) {}
    render::FrameView view(const view::Light& light) const {
        return render::FrameView::make(camera, light, scene.origin, width, height);
    }
    scene::Scene scene = app::makeDefaultScene();
    uint32_t width, height;
    render::GpuScene gpuScene;
    shadow::FrameRunner runner;
    view::Camera camera;
};

inline metrics::ImageF visibilityOf(gpu::Device& device, shadow::FrameRunner& runner,
                                    const render::FrameView& view, const std::string& technique,
                                    const std::vector<std::string>& sets) {
    shadow::ParamSet p = shadow::Registry::instance().defaults(technique);
    for (const auto& s : sets) p.assign(s);
    auto t = shadow::Registry::instance().get(technique).create(device, p);
    shadow::FrameOutputs out;
    out.visibility = true;
    return runner.run(view, t.get(), out).visibility;
}

inline view::Light sun(glm::vec3 dir) {
    view::Light l;
    l.direction = glm::normalize(dir);
    return l;
}

// A spot light over the default scene, its cone covering the boxes.
inline view::Light defaultSceneSpot() {
    view::Light spot;
    spot.type = view::LightType::Spot;
    spot.position = {6.0, 14.0, 5.0};
    spot.direction = glm::normalize(glm::vec3(-6.0f, -14.0f, -5.0f));
    spot.coneAngle = 0.7f;
    return spot;
}

// A generated scene (procedural.h) framed at a test resolution, lit by one sun.
struct GeneratedView {
    GeneratedView(gpu::Device& device, const char* type, uint32_t seed, size_t triangles,
                  glm::vec3 sunDirection, uint32_t w, uint32_t h)
        : scene(generate(type, seed, triangles)),
          gpuScene(device, scene),
          runner(device, gpuScene, w, h),
          view(render::FrameView::make(scene::frameCamera(scene, float(w) / float(h)),
                                       sun(sunDirection), scene.origin, w, h)) {}
    static scene::Scene generate(const char* type, uint32_t seed, size_t triangles) {
        scene::ProceduralParams params;
        params.seed = seed;
        params.triangleBudget = triangles;
        return scene::makeProcedural(type, params);
    }
    scene::Scene scene;
    render::GpuScene gpuScene;
    shadow::FrameRunner runner;
    render::FrameView view;
};

}  // namespace shadowlab::test
