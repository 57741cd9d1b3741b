#pragma once
// Mouse/keyboard camera controllers as pure maths: the viewer feeds them input deltas it read from
// GLFW, tests feed them numbers. Each produces a Camera; lens settings (fovY, near, far) come from
// a template camera passed in, so the controllers only own position and orientation.
//
// Angles: yaw about world +Y, pitch = elevation above the horizontal plane, both radians.
// yaw = pitch = 0 looks down world -Z (the default Camera); positive yaw turns right (towards +X),
// positive pitch looks up. Mouse deltas are in pixels with +x right and +y DOWN (window
// coordinates, as GLFW reports them).

#include <glm/glm.hpp>

#include "framework/view/camera.h"

namespace shadowlab::view {

// Pitch is kept this far (radians) from straight up/down so forward never meets world up.
inline constexpr float kPitchLimit = 1.5533430f;  // 89 degrees

// Unit view direction for the angle convention above.
glm::vec3 directionFromYawPitch(float yaw, float pitch);

// Orbits `target` at `distance`, looking at it. Drag semantics are "grab the scene": dragging right
// turns the scene right, dragging down tilts its top towards the viewer.
class OrbitController {
  public:
    OrbitController() = default;
    OrbitController(const glm::dvec3& target, double distance, float yaw, float pitch);

    // Mouse drag, pixels. yaw += dx * rotateSpeed, pitch -= dy * rotateSpeed (then clamped).
    void rotate(float dx, float dy);
    // Scroll steps (+ = towards the target): distance *= exp(-steps * zoomSpeed), clamped to
    // [minDistance, maxDistance].
    void zoom(float steps);
    // Mouse drag, pixels: moves the target in the view plane so the scene follows the cursor;
    // scaled by distance so the speed feels the same at any zoom.
    void pan(float dx, float dy);

    const glm::dvec3& target() const { return m_target; }
    double distance() const { return m_distance; }
    float yaw() const { return m_yaw; }
    float pitch() const { return m_pitch; }

    // Camera with the template's lens and this controller's position/orientation.
    Camera camera(const Camera& lens = Camera{}) const;

    float rotateSpeed = 0.005f;  // radians per pixel
    float zoomSpeed = 0.1f;      // log-distance per scroll step
    float panSpeed = 0.0015f;    // fraction of distance per pixel
    double minDistance = 1e-3;   // world units
    double maxDistance = 1e7;    // world units

  private:
    glm::dvec3 m_target{0.0, 0.0, 0.0};
    double m_distance = 6.0;
    float m_yaw = 0.0f;
    float m_pitch = 0.0f;
};

// Keyboard axes for one frame, each in [-1, 1] (e.g. W/S, D/A, E/Q); values outside are clamped.
struct FlyInput {
    float forward = 0.0f;     // along the view direction
    float right = 0.0f;       // along the camera's right, horizontal
    float up = 0.0f;          // along world +Y
    float speedScale = 1.0f;  // e.g. 4 while Shift is held
};

// Free-flying camera: mouse look plus WASD movement integrated in double precision so it stays
// smooth far from the origin.
class FlyController {
  public:
    FlyController() = default;
    FlyController(const glm::dvec3& position, float yaw, float pitch);

    // Mouse motion, pixels: yaw += dx * lookSpeed, pitch -= dy * lookSpeed (then clamped).
    void look(float dx, float dy);
    // Moves by moveSpeed * speedScale * dt along the input axes (normalised so diagonal movement
    // is not faster). dt in seconds; negative or non-finite dt does nothing.
    void move(const FlyInput& input, float dt);

    const glm::dvec3& position() const { return m_position; }
    float yaw() const { return m_yaw; }
    float pitch() const { return m_pitch; }

    Camera camera(const Camera& lens = Camera{}) const;

    float lookSpeed = 0.003f;  // radians per pixel
    double moveSpeed = 5.0;    // world units per second

  private:
    glm::dvec3 m_position{0.0, 2.0, 6.0};
    float m_yaw = 0.0f;
    float m_pitch = 0.0f;
};

}  // namespace shadowlab::view
