#pragma once
// Per-frame camera data shared by every pass. Everything on the GPU is camera-relative:
// a vertex at local position p (relative to Scene::origin) is at p + sceneOffset relative to
// the camera, where sceneOffset = origin - camera.position is formed in double precision.

#include <cstdint>

#include <glm/glm.hpp>

#include "framework/view/camera.h"
#include "framework/view/light.h"

namespace shadowlab::render {

struct FrameView {
    view::Camera camera;
    view::Light light;
    uint32_t width = 0;
    uint32_t height = 0;
    glm::mat4 viewRotation{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 viewProj{1.0f};  // camera-relative world -> clip
    glm::vec3 sceneOffset{0.0f};

    static FrameView make(const view::Camera& camera, const view::Light& light,
                          const glm::dvec3& origin, uint32_t width, uint32_t height) {
        FrameView v;
        v.camera = camera;
        v.light = light;
        v.width = width;
        v.height = height;
        v.viewRotation = camera.viewRotation();
        v.projection = camera.projection(float(width) / float(height));
        v.viewProj = v.projection * v.viewRotation;
        v.sceneOffset = glm::vec3(origin - camera.position);
        return v;
    }
};

}  // namespace shadowlab::render
