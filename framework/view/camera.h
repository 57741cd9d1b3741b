#pragma once
// Camera model shared by every pass. Pure maths: no GPU, no windowing.

#include <glm/glm.hpp>

namespace shadowlab::view {

struct Camera {
    glm::dvec3 position{0.0, 2.0, 6.0};  // world units, double: scenes may sit far from the origin
    glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit
    glm::vec3 up{0.0f, 1.0f, 0.0f};        // approximately orthogonal to forward
    float fovY = 0.8f;                     // radians, vertical
    float nearPlane = 0.05f;
    float farPlane = 500.0f;

    // Camera-relative view matrix: the camera sits at the origin, so world positions must be
    // given relative to `position` (see toCameraRelative). This keeps fp32 precise far away.
    glm::mat4 viewRotation() const;
    // Reversed-Z is not used: depth 0 = near, 1 = far (Vulkan clip space).
    glm::mat4 projection(float aspect) const;
    glm::vec3 toCameraRelative(const glm::dvec3& world) const;

    bool operator==(const Camera&) const = default;
};

}  // namespace shadowlab::view
