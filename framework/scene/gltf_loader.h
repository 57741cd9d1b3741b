#pragma once
// glTF 2.0 (.gltf / .glb) to the flat world-space scene model.

#include <filesystem>

#include "framework/scene/load.h"

namespace shadowlab::scene {

// Flattens every mesh instance of the default scene (scene 0 if none is marked default; all
// root nodes if the file has no scenes) to world-space triangle lists, one Mesh per
// (node, primitive). Triangle strips and fans become lists; points and lines are skipped and
// counted. Bad triangles are dropped (not yet spatially sorted: loadModel does that).
Scene loadGltf(const std::filesystem::path& file, const ModelPlacement& placement = {},
               const LoadOptions& options = {});

}  // namespace shadowlab::scene
