#pragma once
// Light sources for hard shadows: a directional light (sun) and a spot light.

#include <glm/glm.hpp>

namespace shadowlab::view {

enum class LightType { Directional, Spot };

struct Light {
    LightType type = LightType::Directional;
    // Directional: direction the light travels (from the light towards the scene), unit length.
    // Spot: axis of the cone, unit length.
    glm::vec3 direction{-0.4f, -1.0f, -0.3f};
    glm::dvec3 position{0.0, 10.0, 0.0};  // spot only, world units
    float coneAngle = 0.6f;               // spot only: half-angle in radians, (0, pi/2)
    glm::vec3 color{1.0f, 1.0f, 1.0f};
    float intensity = 3.0f;

    bool operator==(const Light&) const = default;
};

}  // namespace shadowlab::view
