#pragma once
// Light view/projection for shadow techniques, in camera-relative coordinates like everything
// else on the GPU: a world point p enters as p - camera.position (see Camera::toCameraRelative).
//
// Light view space follows the camera convention (view_math.h): right-handed, the light looks
// down -Z, so a point's distance along the light direction is d = -z_view. Projections map to
// Vulkan clip space: NDC x,y in [-1,1] (y flipped like the camera), depth 0 = near, 1 = far.
//
// - Directional light: the light view is a pure rotation (its origin is the camera), the
//   projection orthographic and fitted to a box of interest.
// - Spot light: the view is translated to the light's camera-relative position, the projection is
//   a perspective with the cone as field of view (2 * coneAngle, square), near/far fitted.

#include <cstdint>

#include <glm/glm.hpp>

#include "framework/view/light.h"

namespace shadowlab::view {

// Axis-aligned box; empty when any min component exceeds max (the default).
struct Box {
    glm::vec3 min{1e30f};
    glm::vec3 max{-1e30f};

    bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    // Corner i (0..7): bit 0 selects max.x, bit 1 max.y, bit 2 max.z.
    glm::vec3 corner(int i) const {
        return {(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
    }
};

// Constants of fitToBounds' closed form (a GLSL port must use the same values).
// Zero-size guard, relative to the coordinates' magnitude (~80 float ulps): a single point or a
// flat box still gives a finite, invertible projection.
inline constexpr float kMinExtent = 1e-5f;
// Spot near plane: at least this fraction of far (caps far/near at 1000 for depth precision) and
// at least kSpotMinNear world units (a perspective needs near > 0).
inline constexpr float kSpotNearRatio = 1e-3f;
inline constexpr float kSpotMinNear = 1e-4f;
// far >= near * this, so a flat box still gives a finite perspective depth mapping.
inline constexpr float kSpotMinDepthRatio = 1.001f;

struct LightSpace {
    glm::mat4 view{1.0f};      // camera-relative world -> light view space
    glm::mat4 proj{1.0f};      // light view -> Vulkan clip space
    glm::mat4 viewProj{1.0f};  // proj * view: what shaders use
    // Directional: unit direction the light travels (camera-relative == world for directions).
    // Spot: camera-relative light position.
    glm::vec3 lightDirOrPos{0.0f, -1.0f, 0.0f};
    bool orthographic = true;
    // Light-view distances d = -z_view mapped to depth 0 and 1 (world units). For a directional
    // light they may be negative (the box may lie behind the camera-relative origin).
    float nearDepth = 0.0f;
    float farDepth = 1.0f;
};

// True when the light is usable: finite non-zero direction, finite colour and intensity >= 0, and
// for a spot light a finite position and a cone half-angle strictly inside (0, pi/2).
bool isValid(const Light& light);
// Throws std::invalid_argument with a one-sentence reason when !isValid(light).
void validateLight(const Light& light);

// Unit direction of the light (normalised copy of light.direction; no validation).
glm::vec3 lightDirection(const Light& light);

// Camera-relative world -> light view. Directional: rotation only (independent of the camera
// position). Spot: rotation * translate(-(light.position - cameraPosition)), the subtraction done
// in double. The roll about the light axis comes from the Duff et al. orthonormal basis, so it is
// stable for any direction, including straight down/up and along every axis. Validates the light.
glm::mat4 lightView(const Light& light, const glm::dvec3& cameraPosition);

// The crop projection from light-view-space bounds of the points that must be covered: the CPU
// twin of the GPU bounds reduction, whose GLSL port must match it line for line. Closed form:
//   lo, hi = the bounds; an empty (lo > hi in any axis) or non-finite box becomes lo = hi = 0.
//   ext    = max(hi - lo, kMinExtent * max(1, max(|lo|, |hi|)))   per axis (zero-size guard)
//   c      = (lo + hi) / 2; lo = c - ext / 2; hi = c + ext / 2
//   near   = -hi.z, far = -lo.z                                  (distances along the light)
//   Directional: proj = orthoVulkan(lo.x, hi.x, lo.y, hi.y, near, far).
//   Spot: near = max(near, kSpotNearRatio * far, kSpotMinNear); far = max(far, kSpotMinDepthRatio *
//   near);
//         proj = perspectiveVulkan(2 * coneAngle, 1, near, far)  (x, y bounds unused: the cone
//         is the field of view).
// No margin is added: the result encloses the bounds exactly up to float rounding. The view is
// lightView(light, cameraPosition); cameraPosition only matters for spot lights.
LightSpace fitToBounds(const Light& light, const glm::dvec3& cameraPosition,
                       const glm::vec3& lightSpaceMin, const glm::vec3& lightSpaceMax);

// Light-view-space bounds of a camera-relative box (its 8 corners through `view`).
Box lightSpaceBounds(const glm::mat4& view, const Box& cameraRelativeBounds);

// Directional light fitted to a camera-relative box: orthographic, tightly enclosing the 8
// corners, depth 0..1 over the box's extent along the light. Throws std::invalid_argument for an
// invalid or non-directional light or a non-finite box; an empty box gives a tiny valid volume.
LightSpace fitDirectional(const Light& light, const Box& cameraRelativeBounds);

// Spot light: perspective with the cone as field of view, near/far fitted to the box's extent
// along the light (near clamped positive, see fitToBounds). Throws like fitDirectional.
LightSpace fitSpot(const Light& light, const glm::dvec3& cameraPosition,
                   const Box& cameraRelativeBounds);

// Dispatches on light.type.
LightSpace fitLight(const Light& light, const glm::dvec3& cameraPosition,
                    const Box& cameraRelativeBounds);

// Texel snapping for stable (cascaded) orthographic shadow maps: shifts the projection by less
// than one texel so texel boundaries sit at fixed world positions while the camera moves. Pass
// the camera's world position: the grid is aligned in world light space, computed in double, so
// it stays stable far from the origin; with the default (origin) it aligns in camera-relative
// space, which is stable only while the camera does not move. Only translation is snapped: for
// full stability the ortho extent must also be constant between frames (e.g. fit a bounding
// sphere). The extent grows by at most one texel per axis so the fitted box stays covered.
// Does nothing for perspective light spaces. resolution = shadow map width = height, texels.
void snapToTexels(LightSpace& lightSpace, uint32_t resolution,
                  const glm::dvec3& cameraWorldPosition = glm::dvec3(0.0));

}  // namespace shadowlab::view
