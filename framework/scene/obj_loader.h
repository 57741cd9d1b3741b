#pragma once
// Wavefront OBJ to the flat world-space scene model (via tinyobjloader).

#include <filesystem>

#include "framework/scene/load.h"

namespace shadowlab::scene {

// Positions, and normals where every corner of a (shape, material) group has one (otherwise
// generated); polygons triangulated as fans. One Mesh per (shape, material); .mtl diffuse
// colour and dissolve become the material's baseColor / baseAlpha. Not yet spatially sorted.
Scene loadObj(const std::filesystem::path& file, const ModelPlacement& placement = {});

}  // namespace shadowlab::scene
