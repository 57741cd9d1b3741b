#pragma once
// Small hand-built scenes with known geometry for GPU tests.

#include "framework/scene/scene.h"

namespace shadowlab::test {

// A 20x20 ground plane at y = 0 (centred on the origin) and a unit box standing on it at
// (0, 0.5, 0); flat-shaded (per-face vertices and normals).
scene::Scene planeAndBox();

// Appends an axis-aligned box with outward normals to `mesh`.
void addTestBox(scene::Mesh& mesh, const glm::vec3& lo, const glm::vec3& hi);

}  // namespace shadowlab::test
