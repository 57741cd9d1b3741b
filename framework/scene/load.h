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

// What a load decodes beyond the geometry and the alpha textures that alpha tests need.
struct LoadOptions {
    // Base-colour textures (glTF baseColorTexture) for the lit image, each resized to at most
    // this many texels on its longer side (then all of them together to kColorTextureBudget);
    // 0: none are decoded (what the shadow techniques and their tests need).
    uint32_t colorTextureSide = 0;
};

// The most bytes all of a scene's base-colour textures take together: the larger ones are
// halved until they fit. Half of lavapipe's 128 MiB per storage binding, which holds them.
constexpr size_t kColorTextureBudget = size_t(64) << 20;

// The texture side a render of `imageSide` pixels (its longer side) needs: the power of two at
// or above it, in [64, 2048] (a texture seen across the whole image shows no more texels).
uint32_t colorTextureSideFor(uint32_t imageSide);

// Dispatches on the extension (case-insensitive): .gltf/.glb (glTF 2.0), .obj (Wavefront),
// .json (scene description, see scene_file.h). Throws SceneError for anything it refuses.
Scene loadScene(const std::filesystem::path& file, const LoadOptions& options = {});

// Whether `file` names a model format by its extension (.gltf, .glb, .obj, any case): what a
// bare model given as the scene is, as opposed to a scene description (.json).
bool isModelFile(const std::filesystem::path& file);

// A single model file (.gltf/.glb/.obj) with a placement; what scene files use for `models`.
Scene loadModel(const std::filesystem::path& file, const ModelPlacement& placement = {},
                const LoadOptions& options = {});

// Halves the largest base-colour textures (box filter) until all of them fit in `budget` bytes.
void fitColorTextures(Scene& scene, size_t budget = kColorTextureBudget);

// Appends `part` (meshes, materials, alpha and colour textures, stats) to `scene`, renumbering
// material and texture indices. Both must share the same origin.
void appendScene(Scene& scene, Scene&& part);

}  // namespace shadowlab::scene
