#include "framework/view/view_math.h"

#include <algorithm>
#include <cmath>

namespace shadowlab::view {

namespace {

// Projection inputs are sanitised rather than rejected: a bad slider value in the viewer must not
// produce NaN matrices. The limits are far outside any useful setting.
constexpr float kMinFovY = 1e-4f;                // radians
constexpr float kMaxFovY = 3.14159265f - 1e-3f;  // just under pi
constexpr float kDefaultFovY = 0.8f;             // radians, used for a NaN input
constexpr float kMinNear = 1e-6f;                // view units
constexpr float kMinDepthRatio = 1.0f + 1e-5f;   // far >= near * ratio keeps far - near > 0
// |cross(forward, up)| below this (sine of the angle between unit vectors) counts as parallel.
constexpr float kParallelSine = 1e-4f;

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Unit vector, or `fallback` when v is zero, tiny or non-finite.
glm::vec3 normalizedOr(const glm::vec3& v, const glm::vec3& fallback) {
    if (!finite(v)) return fallback;
    const float len = glm::length(v);
    if (!(len > 1e-20f) || !std::isfinite(len)) return fallback;
    return v / len;
}

}  // namespace

void orthonormalBasis(const glm::vec3& n, glm::vec3& b1, glm::vec3& b2) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    b1 = glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
    b2 = glm::vec3(b, sign + n.y * n.y * a, -n.y);
}

ViewFrame cameraFrame(const glm::vec3& forward, const glm::vec3& up) {
    ViewFrame frame;
    frame.forward = normalizedOr(forward, glm::vec3(0.0f, 0.0f, -1.0f));
    const glm::vec3 f = frame.forward;

    glm::vec3 right = glm::cross(f, normalizedOr(up, glm::vec3(0.0f)));
    if (!(glm::length(right) > kParallelSine)) {
        // Up hint unusable: world +Y unless looking (nearly) vertically.
        const glm::vec3 worldUp = std::abs(f.y) < 0.999f
                                      ? glm::vec3(0.0f, 1.0f, 0.0f)
                                      : glm::vec3(0.0f, 0.0f, f.y > 0.0f ? 1.0f : -1.0f);
        right = glm::cross(f, worldUp);
    }
    frame.right = glm::normalize(right);
    frame.up = glm::cross(frame.right, f);  // unit: right and f are orthonormal
    return frame;
}

ViewFrame frameFromDirection(const glm::vec3& forward) {
    ViewFrame frame;
    frame.forward = normalizedOr(forward, glm::vec3(0.0f, 0.0f, -1.0f));
    // View +Z is -forward; (right, up, -forward) must be right-handed, which is exactly what
    // orthonormalBasis guarantees for n = -forward.
    orthonormalBasis(-frame.forward, frame.right, frame.up);
    return frame;
}

glm::mat4 viewMatrixFromFrame(const ViewFrame& frame) {
    glm::mat4 m(1.0f);
    // glm is column-major: m[col][row]. Row 0 = right, row 1 = up, row 2 = -forward.
    for (int i = 0; i < 3; ++i) {
        m[i][0] = frame.right[i];
        m[i][1] = frame.up[i];
        m[i][2] = -frame.forward[i];
    }
    return m;
}

glm::mat4 perspectiveVulkan(float fovY, float aspect, float nearPlane, float farPlane) {
    if (!std::isfinite(fovY)) fovY = kDefaultFovY;
    fovY = std::clamp(fovY, kMinFovY, kMaxFovY);
    if (!std::isfinite(aspect) || aspect <= 0.0f) aspect = 1.0f;
    if (!std::isfinite(nearPlane) || nearPlane < kMinNear) nearPlane = kMinNear;
    if (!std::isfinite(farPlane) || farPlane < nearPlane * kMinDepthRatio) {
        farPlane = nearPlane * kMinDepthRatio;
    }
    //   x_ndc = f/aspect * x / -z,   y_ndc = -f * y / -z,
    //   depth = (far * z + near * far) / (-z * (near - far))  -> 0 at z = -near, 1 at z = -far.
    const float f = 1.0f / std::tan(0.5f * fovY);
    glm::mat4 m(0.0f);
    m[0][0] = f / aspect;
    m[1][1] = -f;
    m[2][2] = farPlane / (nearPlane - farPlane);
    m[2][3] = -1.0f;
    m[3][2] = nearPlane * farPlane / (nearPlane - farPlane);
    return m;
}

glm::mat4 orthoVulkan(float left, float right, float bottom, float top, float nearDist,
                      float farDist) {
    // x_ndc = (2x - (r + l)) / (r - l); y_ndc = -(2y - (t + b)) / (t - b);
    // depth = (-z - n) / (f - n).
    glm::mat4 m(1.0f);
    m[0][0] = 2.0f / (right - left);
    m[1][1] = -2.0f / (top - bottom);
    m[2][2] = -1.0f / (farDist - nearDist);
    m[3][0] = -(right + left) / (right - left);
    m[3][1] = (top + bottom) / (top - bottom);
    m[3][2] = -nearDist / (farDist - nearDist);
    return m;
}

}  // namespace shadowlab::view
