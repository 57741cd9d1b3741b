#pragma once
// Small hand-built scenes with known geometry for GPU tests.

#include "framework/scene/scene.h"

namespace shadowlab::test {

// A 20x20 ground plane at y = 0 (centred on the origin) and a unit box standing on it at
// (0, 0.5, 0); flat-shaded (per-face vertices and normals).
scene::Scene planeAndBox();

// Appends quad a-b-c-d (two triangles, flat normal from its winding) to `mesh`.
void addQuad(scene::Mesh& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d);

// Appends an axis-aligned box with outward normals to `mesh`.
void addBox(scene::Mesh& mesh, glm::vec3 lo, glm::vec3 hi);

}  // namespace shadowlab::test
