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

// Appends a box centred on `centre` with half-axes a, b, c (orthogonal, right-handed: a x b
// along c) and outward normals: a box in any orientation.
void addOrientedBox(scene::Mesh& mesh, glm::dvec3 centre, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c);

// Appends a UV sphere: `segments` around the axis, `rings` from pole to pole, vertices on the
// sphere (so the tessellation lies inside it).
void addSphere(scene::Mesh& mesh, glm::vec3 centre, float radius, int segments, int rings);

}  // namespace shadowlab::test
