#pragma once
// Small hand-built scenes and helpers for the reference tests: analytic occluders over a ground
// plane, receiver grids as hand-built G-buffers, and Embree primary hits.

#include <optional>

#include <glm/glm.hpp>

#include "framework/render/frame_view.h"
#include "framework/scene/scene.h"
#include "techniques/reference/embree_scene.h"
#include "techniques/reference/reference_tracer.h"
#include "tests/render/test_scenes.h"  // addQuad, addBox, addSphere

namespace shadowlab::test {

// A scene with one mesh per call of `add` on an empty scene with a default material.
scene::Scene emptyScene(const char* name);
void addMesh(scene::Scene& s, scene::Mesh mesh);
// Ground quad y = 0 over [-half, half]^2.
scene::Mesh groundMesh(float half);

// A card with a checkerboard alpha (MASK, cutoff 0.5) over the 20 x 20 ground: the card spans
// x, z in [-0.5, 0.5] at y = kCheckerCardHeight, with texture coordinates
// uv = uvScale * (x + 0.5, z + 0.5) + uvOffset on a kCheckerSquares^2 checkerboard of 64^2 texels,
// square (0, 0) opaque. Bilinear filtering between texel centres puts alpha = 0.5 exactly on the
// squares' boundaries (the saddle at their corners crosses 0.5 on the same lines), so at cutoff
// 0.5 the opaque set is the checkerboard itself.
constexpr int kCheckerSquares = 4;
constexpr double kCheckerCardHeight = 1.0;
scene::Scene checkerCardScene(scene::AlphaWrap wrap, double uvScale = 1.0, double uvOffset = 0.0);

// Light travelling along the direction with the given angle from straight down (theta) and
// azimuth phi (radians, about +Y from +X): toLight = (sin t cos p, cos t, sin t sin p).
view::Light sunFrom(float theta, float phi);

// A receiver grid on the plane y = planeY (world): cellsX x cellsZ cells of size `cell`
// starting at (x0, z0), one sample at each cell centre, normal +Y, camera-relative to
// `camera`. Row = z index, column = x index.
reference::HostGBuffer planeGrid(const glm::dvec3& camera, double x0, double z0, double planeY,
                                 uint32_t cellsX, uint32_t cellsZ, double cell);

// A FrameView of the given size with the camera at `eye` looking at `target`.
render::FrameView lookAtView(const scene::Scene& s, const glm::dvec3& eye, const glm::dvec3& target,
                             const view::Light& light, uint32_t w, uint32_t h);

// Embree's primary hit through the pixel-space point `pixel` (the tracer's own convention),
// as a camera-relative position and a geometric normal facing the camera.
struct PrimaryHit {
    glm::vec3 position;
    glm::vec3 normal;
};
std::optional<PrimaryHit> primaryHit(const reference::EmbreeScene& scene,
                                     const render::FrameView& view, glm::vec2 pixel);

}  // namespace shadowlab::test
