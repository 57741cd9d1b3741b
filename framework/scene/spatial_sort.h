#pragma once
// Triangle reordering for locality: rasterisers (lavapipe in particular, ~2x) and BVH builders
// are faster when neighbouring triangles in the index buffer are neighbours in space.

#include "framework/scene/scene.h"

namespace shadowlab::scene {

// Reorders the triangles of `mesh` by the 63-bit Morton code (21 bits per axis) of their
// centroids within the mesh bounds, then reorders and compacts the vertices in first-use order
// (meshopt_optimizeVertexFetchRemap), dropping vertices no triangle references. The set of
// triangles (as vertex-position triples, winding preserved) is unchanged.
void spatialSort(Mesh& mesh);

// Morton code of a point with coordinates in [0, 1]^3 (clamped), 21 bits per axis.
uint64_t morton3(const glm::vec3& unit);

}  // namespace shadowlab::scene
