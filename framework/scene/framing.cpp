#include "framework/scene/framing.h"

#include <algorithm>
#include <cmath>

namespace shadowlab::scene {

view::Camera frameCamera(const Scene& scene, float aspect) {
    view::Camera cam;
    const Bounds b = scene.bounds();
    if (b.empty()) return cam;
    const double radius = std::max(0.5 * double(glm::length(b.extent())), 1e-6);
    const glm::dvec3 center = scene.origin + glm::dvec3(b.center());
    const glm::dvec3 forward = glm::normalize(glm::dvec3(-1.0, -0.8, -1.0));
    // Fit the bounding sphere into the narrower of the two fields of view.
    const double halfY = 0.5 * double(cam.fovY);
    const double halfX = std::atan(std::tan(halfY) * double(std::max(aspect, 1e-3f)));
    const double distance = radius / std::sin(std::min(halfX, halfY));
    cam.position = center - forward * distance;
    cam.forward = glm::vec3(forward);
    // Up orthogonal to forward, in the plane of forward and world +Y.
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
    cam.up = glm::vec3(glm::cross(right, forward));
    cam.farPlane = float(distance + radius * 1.5);
    // Near: as far as possible for depth precision, but never cutting the bounding sphere.
    cam.nearPlane = float(std::max((distance - radius) * 0.5, cam.farPlane * 1e-5));
    return cam;
}

view::Light defaultSun(const Scene& /*scene*/) {
    view::Light sun;
    sun.type = view::LightType::Directional;
    // About 40 degrees above the horizon: long enough shadows to judge a technique by.
    sun.direction = glm::normalize(glm::vec3(-0.6f, -0.65f, -0.45f));
    sun.color = glm::vec3(1.0f, 0.96f, 0.9f);
    sun.intensity = 3.0f;
    return sun;
}

}  // namespace shadowlab::scene
