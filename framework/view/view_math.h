#pragma once
// Small building blocks shared by the camera and the light-space fitting: robust orthonormal
// frames and Vulkan clip-space projections written out by hand (no GLM_FORCE_* defines needed,
// so including code's glm configuration does not matter).
//
// Conventions (all matrices column-major, glm style, applied as M * v):
// - View space is right-handed, the eye looks down -Z, +Y is up, +X is right.
// - Clip space is Vulkan's: NDC x in [-1,1] left to right, NDC y in [-1,1] TOP to bottom (the
//   projections flip y), depth in [0,1] with 0 = near, 1 = far (no reversed Z).
// - The y flip plus Vulkan's y-down framebuffer keeps counter-clockwise triangles (as seen in
//   view space) front-facing with VK_FRONT_FACE_COUNTER_CLOCKWISE, as in OpenGL.

#include <glm/glm.hpp>

namespace shadowlab::view {

// Orthonormal, right-handed: cross(right, up) == -forward.
struct ViewFrame {
    glm::vec3 right{1.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};
};

// Branchless orthonormal basis around unit `n` (Duff et al. 2017, "Building an Orthonormal Basis,
// Revisited"): returns b1, b2 with (b1, b2, n) orthonormal and right-handed (cross(b1, b2) == n).
// Continuous except at the n.z sign flip and exact for n along any axis; no look-at singularity.
void orthonormalBasis(const glm::vec3& n, glm::vec3& b1, glm::vec3& b2);

// Look along `forward` with `up` as a hint. Never returns NaN: a zero or non-finite forward
// becomes -Z; an up that is zero, non-finite or (nearly) parallel to forward is replaced by world
// +Y, or by -Z / +Z when looking straight down / up (so the screen's top keeps pointing where a
// camera tilted from the default orientation would point).
ViewFrame cameraFrame(const glm::vec3& forward, const glm::vec3& up);

// Frame whose forward is exactly `forward` (normalised) and whose roll is set by
// orthonormalBasis: used for lights, which have no up vector. Forward must be finite, non-zero.
ViewFrame frameFromDirection(const glm::vec3& forward);

// World (camera-relative) -> view rotation: rows are right, up, -forward.
glm::mat4 viewMatrixFromFrame(const ViewFrame& frame);

// Symmetric perspective, Vulkan clip space (see top). fovY in radians (vertical), aspect = w/h.
// Inputs are sanitised, never rejected: fovY clamped to (1e-4, pi - 1e-3), non-positive aspect
// -> 1, near clamped to >= 1e-6, far raised to > near; the result is always finite.
glm::mat4 perspectiveVulkan(float fovY, float aspect, float nearPlane, float farPlane);

// Orthographic, Vulkan clip space: view-space x in [left,right] -> [-1,1], y in [bottom,top] ->
// NDC [1,-1] (flipped like the perspective), distance d = -z in [nearDist,farDist] -> depth
// [0,1]. Distances may be negative (an ortho volume can reach behind the origin). Zero-size
// ranges are the caller's job (see fitToBounds); this is the raw closed form.
glm::mat4 orthoVulkan(float left, float right, float bottom, float top, float nearDist,
                      float farDist);

}  // namespace shadowlab::view
