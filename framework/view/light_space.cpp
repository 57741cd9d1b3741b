#include "framework/view/light_space.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "framework/view/view_math.h"

namespace shadowlab::view {

namespace {

constexpr float kHalfPi = 1.57079632679f;

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Reason the light is invalid, or empty when it is valid. One sentence each.
std::string lightProblem(const Light& light) {
    if (light.type != LightType::Directional && light.type != LightType::Spot) {
        return "light type is neither Directional nor Spot.";
    }
    const char* what = light.type == LightType::Spot ? "spot light axis" : "light direction";
    if (!finite(light.direction)) return std::string(what) + " is not finite.";
    if (!(glm::length(light.direction) > 1e-6f)) return std::string(what) + " has zero length.";
    if (!finite(light.color) || light.color.x < 0.0f || light.color.y < 0.0f ||
        light.color.z < 0.0f) {
        return "light colour must be finite and non-negative.";
    }
    if (!std::isfinite(light.intensity) || light.intensity < 0.0f) {
        return "light intensity must be finite and non-negative.";
    }
    if (light.type == LightType::Spot) {
        if (!finite(light.position)) return "spot light position is not finite.";
        if (!(light.coneAngle > 0.0f && light.coneAngle < kHalfPi)) {
            std::ostringstream s;
            s << "spot light cone half-angle must be inside (0, pi/2) radians, got "
              << light.coneAngle << ".";
            return s.str();
        }
    }
    return {};
}

void requireFinite(const Box& box, const char* function) {
    if (!finite(box.min) || !finite(box.max)) {
        throw std::invalid_argument(std::string(function) + ": the bounds box is not finite.");
    }
}

// The closed form of fitToBounds (documented in the header), shared by every fit.
LightSpace fitProjection(const Light& light, const glm::mat4& view, const glm::vec3& viewOrigin,
                         glm::vec3 lo, glm::vec3 hi) {
    if (!finite(lo) || !finite(hi) || lo.x > hi.x || lo.y > hi.y || lo.z > hi.z) {
        lo = hi = glm::vec3(0.0f);
    }
    const glm::vec3 magnitude = glm::max(glm::vec3(1.0f), glm::max(glm::abs(lo), glm::abs(hi)));
    const glm::vec3 ext = glm::max(hi - lo, kMinExtent * magnitude);
    const glm::vec3 c = 0.5f * (lo + hi);
    lo = c - 0.5f * ext;
    hi = c + 0.5f * ext;
    float nearDist = -hi.z;
    float farDist = -lo.z;

    LightSpace ls;
    ls.view = view;
    if (light.type == LightType::Directional) {
        ls.orthographic = true;
        ls.lightDirOrPos = lightDirection(light);
        ls.proj = orthoVulkan(lo.x, hi.x, lo.y, hi.y, nearDist, farDist);
    } else {
        ls.orthographic = false;
        ls.lightDirOrPos = viewOrigin;
        nearDist = std::max({nearDist, kSpotNearRatio * farDist, kSpotMinNear});
        farDist = std::max(farDist, kSpotMinDepthRatio * nearDist);
        ls.proj = perspectiveVulkan(2.0f * light.coneAngle, 1.0f, nearDist, farDist);
    }
    ls.nearDepth = nearDist;
    ls.farDepth = farDist;
    ls.viewProj = ls.proj * ls.view;
    return ls;
}

glm::vec3 spotOrigin(const Light& light, const glm::dvec3& cameraPosition) {
    return glm::vec3(light.position - cameraPosition);  // difference in double, then float
}

}  // namespace

bool isValid(const Light& light) {
    return lightProblem(light).empty();
}

void validateLight(const Light& light) {
    const std::string problem = lightProblem(light);
    if (!problem.empty()) throw std::invalid_argument("invalid light: " + problem);
}

glm::vec3 lightDirection(const Light& light) {
    return glm::normalize(light.direction);
}

glm::mat4 lightView(const Light& light, const glm::dvec3& cameraPosition) {
    validateLight(light);
    const glm::mat4 rotation = viewMatrixFromFrame(frameFromDirection(lightDirection(light)));
    if (light.type == LightType::Directional) return rotation;
    glm::mat4 translation(1.0f);
    translation[3] = glm::vec4(-spotOrigin(light, cameraPosition), 1.0f);
    return rotation * translation;
}

LightSpace fitToBounds(const Light& light, const glm::dvec3& cameraPosition,
                       const glm::vec3& lightSpaceMin, const glm::vec3& lightSpaceMax) {
    const glm::mat4 view = lightView(light, cameraPosition);
    return fitProjection(light, view, spotOrigin(light, cameraPosition), lightSpaceMin,
                         lightSpaceMax);
}

Box lightSpaceBounds(const glm::mat4& view, const Box& cameraRelativeBounds) {
    Box out;
    if (cameraRelativeBounds.empty()) return out;
    for (int i = 0; i < 8; ++i) {
        out.extend(glm::vec3(view * glm::vec4(cameraRelativeBounds.corner(i), 1.0f)));
    }
    return out;
}

LightSpace fitDirectional(const Light& light, const Box& cameraRelativeBounds) {
    validateLight(light);
    if (light.type != LightType::Directional) {
        throw std::invalid_argument("fitDirectional: the light is not a directional light.");
    }
    requireFinite(cameraRelativeBounds, "fitDirectional");
    const glm::mat4 view = lightView(light, glm::dvec3(0.0));
    const Box ls = lightSpaceBounds(view, cameraRelativeBounds);
    return fitProjection(light, view, glm::vec3(0.0f), ls.min, ls.max);
}

LightSpace fitSpot(const Light& light, const glm::dvec3& cameraPosition,
                   const Box& cameraRelativeBounds) {
    validateLight(light);
    if (light.type != LightType::Spot) {
        throw std::invalid_argument("fitSpot: the light is not a spot light.");
    }
    requireFinite(cameraRelativeBounds, "fitSpot");
    const glm::mat4 view = lightView(light, cameraPosition);
    const Box ls = lightSpaceBounds(view, cameraRelativeBounds);
    return fitProjection(light, view, spotOrigin(light, cameraPosition), ls.min, ls.max);
}

LightSpace fitLight(const Light& light, const glm::dvec3& cameraPosition,
                    const Box& cameraRelativeBounds) {
    return light.type == LightType::Spot ? fitSpot(light, cameraPosition, cameraRelativeBounds)
                                         : fitDirectional(light, cameraRelativeBounds);
}

void snapToTexels(LightSpace& lightSpace, uint32_t resolution,
                  const glm::dvec3& cameraWorldPosition) {
    if (!lightSpace.orthographic || resolution < 2) return;
    const glm::mat4& p = lightSpace.proj;
    // Recover the ortho rectangle from orthoVulkan's closed form (double for the snapping maths).
    const double width = 2.0 / p[0][0];
    const double height = -2.0 / p[1][1];
    const double cx = -p[3][0] * width * 0.5;
    const double cy = p[3][1] * height * 0.5;
    if (!std::isfinite(width) || !std::isfinite(height) || width <= 0.0 || height <= 0.0) return;

    // Grow by one texel so a shift of up to one texel still covers the original rectangle.
    const double res = static_cast<double>(resolution);
    const double grownW = width * res / (res - 1.0);
    const double grownH = height * res / (res - 1.0);
    const double texelW = grownW / res;
    const double texelH = grownH / res;

    // The camera's position in world light space: light-view coordinates of camera-relative
    // points plus this offset are world light-space coordinates (the view is a pure rotation).
    const glm::dvec3 camLight = glm::dmat3(glm::mat3(lightSpace.view)) * cameraWorldPosition;
    const double worldLeft = cx - 0.5 * width + camLight.x;
    const double worldBottom = cy - 0.5 * height + camLight.y;
    const double left = std::floor(worldLeft / texelW) * texelW - camLight.x;
    const double bottom = std::floor(worldBottom / texelH) * texelH - camLight.y;

    lightSpace.proj = orthoVulkan(static_cast<float>(left), static_cast<float>(left + grownW),
                                  static_cast<float>(bottom), static_cast<float>(bottom + grownH),
                                  lightSpace.nearDepth, lightSpace.farDepth);
    lightSpace.viewProj = lightSpace.proj * lightSpace.view;
}

}  // namespace shadowlab::view
