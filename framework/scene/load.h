#pragma once
// Scene loading entry points. Every loader validates its input (see scene_error.h) and returns
// meshes in world space (relative to Scene::origin), cleaned (mesh_validation.h) and spatially
// sorted (spatial_sort.h).

#include <filesystem>

#include <glm/glm.hpp>

#include "framework/scene/scene.h"

namespace shadowlab::scene {

// Where a model is placed: world = transform * model position; stored = world - origin
// (computed in double, so a model far from the world origin keeps fp32 precision).
struct ModelPlacement {
    glm::dmat4 transform{1.0};
    glm::dvec3 origin{0.0};
};

// Dispatches on the extension (case-insensitive): .gltf/.glb (glTF 2.0), .obj (Wavefront),
// .json (scene description, see scene_file.h). Throws SceneError for anything it refuses.
Scene loadScene(const std::filesystem::path& file);

// Whether `file` names a model format by its extension (.gltf, .glb, .obj, any case): what a
// bare model given as the scene is, as opposed to a scene description (.json).
bool isModelFile(const std::filesystem::path& file);

// A single model file (.gltf/.glb/.obj) with a placement; what scene files use for `models`.
Scene loadModel(const std::filesystem::path& file, const ModelPlacement& placement = {});

// Appends `part` (meshes, materials, alpha textures, stats) to `scene`, renumbering material
// and texture indices. Both must share the same origin.
void appendScene(Scene& scene, Scene&& part);

}  // namespace shadowlab::scene
