#include "framework/scene/animation.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace shadowlab::scene {

view::Camera cameraAt(const Animation& a, double t) {
    if (a.cameraPath.empty()) throw std::invalid_argument("cameraAt: the camera path is empty");
    const auto& path = a.cameraPath;
    const double n = double(path.size());
    const double u = std::fmod(std::fmod(t, n) + n, n);  // in [0, n), negative t too
    const size_t i = size_t(u) % path.size(), j = (i + 1) % path.size();
    const float f = float(u - std::floor(u));
    view::Camera c = path[i];
    c.position = path[i].position + (path[j].position - path[i].position) * double(f);
    c.forward = glm::normalize(path[i].forward + (path[j].forward - path[i].forward) * f);
    c.up = glm::normalize(path[i].up + (path[j].up - path[i].up) * f);
    return c;
}

view::Light lightAt(const Animation& a, const view::Light& light, double t) {
    const double angle = double(a.lightRotationSpeed) * t;
    if (angle == 0.0) return light;
    const double c = std::cos(angle), s = std::sin(angle);
    // Right-handed rotation about +Y: x' = c x + s z, z' = -s x + c z.
    const auto turn = [&](const glm::dvec3& v) {
        return glm::dvec3(c * v.x + s * v.z, v.y, -s * v.x + c * v.z);
    };
    view::Light out = light;
    out.direction = glm::normalize(glm::vec3(turn(glm::dvec3(light.direction))));
    out.position = turn(light.position);
    return out;
}

glm::vec3 movingOffset(const Animation& a, double t) {
    if (a.movingMesh < 0) return glm::vec3(0.0f);
    const double k = (2.0 / std::numbers::pi) * (1.0 - std::cos(std::numbers::pi * t / 2.0));
    return a.movingAxis * float(k);
}

Scene animatedScene(const Scene& base, double t) {
    Scene out = base;
    if (!base.animation || base.animation->movingMesh < 0) return out;
    const Animation& a = *base.animation;
    const glm::vec3 d = movingOffset(a, t);
    const int last = a.movingMesh + std::max(1, a.movingMeshCount);
    for (int m = a.movingMesh; m < last && m < int(out.meshes.size()); ++m)
        for (glm::vec3& p : out.meshes[size_t(m)].positions) p += d;
    return out;
}

}  // namespace shadowlab::scene
