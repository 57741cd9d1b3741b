#include "framework/view/camera_controls.h"

#include <algorithm>
#include <cmath>

namespace shadowlab::view {

namespace {

constexpr double kTwoPi = 6.283185307179586;

float clampPitch(float pitch) {
    return std::isfinite(pitch) ? std::clamp(pitch, -kPitchLimit, kPitchLimit) : 0.0f;
}

// Keeps yaw in [-pi, pi) so it never loses precision after many turns.
float wrapYaw(float yaw) {
    if (!std::isfinite(yaw)) return 0.0f;
    const double wrapped = yaw - kTwoPi * std::floor((yaw + kTwoPi / 2) / kTwoPi);
    return static_cast<float>(wrapped);
}

bool finite(float v) {
    return std::isfinite(v);
}

// Camera orientation for (yaw, pitch): up is the world-up component orthogonal to forward, which
// is well defined because pitch stays within kPitchLimit.
Camera makeCamera(const Camera& lens, const glm::dvec3& position, float yaw, float pitch) {
    Camera cam = lens;
    cam.position = position;
    cam.forward = directionFromYawPitch(yaw, pitch);
    const glm::vec3 right = glm::normalize(glm::cross(cam.forward, glm::vec3(0.0f, 1.0f, 0.0f)));
    cam.up = glm::cross(right, cam.forward);
    return cam;
}

}  // namespace

glm::vec3 directionFromYawPitch(float yaw, float pitch) {
    const float cp = std::cos(pitch);
    return glm::vec3(std::sin(yaw) * cp, std::sin(pitch), -std::cos(yaw) * cp);
}

// ---------------------------------------------------------------------------------------------
// OrbitController

OrbitController::OrbitController(const glm::dvec3& target, double distance, float yaw, float pitch)
    : m_target(target),
      m_distance(std::clamp(distance, minDistance, maxDistance)),
      m_yaw(wrapYaw(yaw)),
      m_pitch(clampPitch(pitch)) {}

void OrbitController::rotate(float dx, float dy) {
    if (!finite(dx) || !finite(dy)) return;
    m_yaw = wrapYaw(m_yaw + dx * rotateSpeed);
    m_pitch = clampPitch(m_pitch - dy * rotateSpeed);
}

void OrbitController::zoom(float steps) {
    if (!finite(steps)) return;
    m_distance = std::clamp(m_distance * std::exp(-static_cast<double>(steps) * zoomSpeed),
                            minDistance, maxDistance);
}

void OrbitController::pan(float dx, float dy) {
    if (!finite(dx) || !finite(dy)) return;
    const Camera cam = camera();
    const glm::dvec3 right(glm::cross(cam.forward, cam.up));
    const glm::dvec3 up(cam.up);
    const double scale = panSpeed * m_distance;
    // Scene follows the cursor: dragging right moves the target (what we look at) left.
    m_target += (-right * static_cast<double>(dx) + up * static_cast<double>(dy)) * scale;
}

Camera OrbitController::camera(const Camera& lens) const {
    const glm::dvec3 forward(directionFromYawPitch(m_yaw, m_pitch));
    return makeCamera(lens, m_target - forward * m_distance, m_yaw, m_pitch);
}

// ---------------------------------------------------------------------------------------------
// FlyController

FlyController::FlyController(const glm::dvec3& position, float yaw, float pitch)
    : m_position(position), m_yaw(wrapYaw(yaw)), m_pitch(clampPitch(pitch)) {}

void FlyController::look(float dx, float dy) {
    if (!finite(dx) || !finite(dy)) return;
    m_yaw = wrapYaw(m_yaw + dx * lookSpeed);
    m_pitch = clampPitch(m_pitch - dy * lookSpeed);
}

void FlyController::move(const FlyInput& input, float dt) {
    if (!finite(dt) || dt <= 0.0f) return;
    const auto axis = [](float v) { return finite(v) ? std::clamp(v, -1.0f, 1.0f) : 0.0f; };
    const glm::dvec3 forward(directionFromYawPitch(m_yaw, m_pitch));
    // Horizontal right vector: strafing never changes height.
    const glm::dvec3 right(std::cos(m_yaw), 0.0, std::sin(m_yaw));
    const glm::dvec3 worldUp(0.0, 1.0, 0.0);
    glm::dvec3 dir = forward * static_cast<double>(axis(input.forward)) +
                     right * static_cast<double>(axis(input.right)) +
                     worldUp * static_cast<double>(axis(input.up));
    const double len = glm::length(dir);
    if (len < 1e-9) return;
    if (len > 1.0) dir /= len;  // diagonal input is not faster; analogue input < 1 stays slower
    const double scale = finite(input.speedScale) ? std::max(0.0f, input.speedScale) : 1.0;
    m_position += dir * (moveSpeed * scale * static_cast<double>(dt));
}

Camera FlyController::camera(const Camera& lens) const {
    return makeCamera(lens, m_position, m_yaw, m_pitch);
}

}  // namespace shadowlab::view
