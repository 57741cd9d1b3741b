#pragma once
// The scene model every pass and technique consumes: world-space triangle lists grouped by
// material, plus the cameras and lights of a scene description. Only what shadows need is kept.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "framework/view/camera.h"
#include "framework/view/light.h"

namespace shadowlab::scene {

// How a material's alpha decides its shadows (framework/shadow/alpha.h has the rule). MASK is
// alpha-tested at its cutoff; BLEND is alpha-tested too, at 0.5 (a translucent surface casts no
// partial shadow in a hard-shadow study; a scene file's `"blend": "opaque"` makes it opaque).
enum class AlphaMode { Opaque, Mask, Blend };

// Texture-coordinate wrapping per axis (glTF sampler wrapS / wrapT; OBJ: repeat). The values
// are alpha.h's kAlphaWrap*.
enum class AlphaWrap : uint32_t { Repeat = 0, Clamp = 1, Mirror = 2 };

struct AlphaTexture {  // base-colour alpha only (level 0), for alpha-tested materials
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> alpha;  // width * height, row-major, row 0 at v = 0
};

// A base-colour texture for the lit image, display-encoded (sRGB) as the file holds it, resized
// on load to what a render needs (LoadOptions::colorTextureSide) and only loaded when asked
// for: the shadow techniques never read it (their alpha tests use AlphaTexture).
struct ColorTexture {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4, row-major, row 0 at v = 0
};

struct Material {
    std::string name;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    float baseAlpha = 1.0f;  // base-colour factor alpha
    int alphaTexture = -1;   // index into Scene::alphaTextures, alpha-tested only
    AlphaWrap wrapU = AlphaWrap::Repeat, wrapV = AlphaWrap::Repeat;  // the texture's sampler
    glm::vec3 baseColor{0.8f};  // linear base-colour factor, for the simple shading pass
    int colorTexture = -1;      // index into Scene::colorTextures (the same texture's RGB)
};

// MASK or BLEND: the material cuts holes in its shadows (at alphaCutoff, 0.5 for BLEND).
inline bool alphaTested(const Material& m) {
    return m.alphaMode != AlphaMode::Opaque;
}
inline float alphaCutoffOf(const Material& m) {
    return m.alphaMode == AlphaMode::Blend ? 0.5f : m.alphaCutoff;
}

// Scene::materials[0]: what meshes without a material use.
inline Material defaultMaterial() {
    Material m;
    m.name = "default";
    return m;
}

// World-space triangles. Positions are double-free fp32 world coordinates; scenes far from the
// origin keep precision through Scene::origin (positions are stored relative to it).
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // per vertex, same size as positions (generated if absent)
    // Per vertex, only for a material with a texture (alpha-tested, or a loaded base colour).
    std::vector<glm::vec2> uvs;
    std::vector<uint32_t> indices;  // triangle list, every index < positions.size()
    uint32_t material = 0;
};

struct Bounds {
    glm::vec3 min{1e30f};
    glm::vec3 max{-1e30f};
    bool empty() const { return min.x > max.x; }
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Bounds& b) {
        if (!b.empty()) {
            extend(b.min);
            extend(b.max);
        }
    }
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
};

// Optional animation from a scene description file. Time t is in seconds.
struct Animation {
    std::vector<view::Camera> cameraPath;  // key frames, one per second, looped
    float lightRotationSpeed = 0.0f;       // radians per second about world +Y
    int movingMesh = -1;                   // mesh index translated along movingAxis
    glm::vec3 movingAxis{0.0f};            // world units per second (sin-modulated, period 4 s)
    int movingMeshCount = 0;  // meshes [movingMesh, movingMesh + count) move together (>= 1 if set)
};

struct LoadStats {
    size_t degenerateDropped = 0;  // zero-area triangles
    size_t nonFiniteDropped = 0;   // triangles with a NaN/Inf vertex
    size_t meshesLoaded = 0;
    size_t materialsLoaded = 0;
    size_t primitivesSkipped = 0;  // glTF points/lines primitives, or primitives without POSITION
    size_t texturesMissing = 0;    // MASK alpha textures that could not be read or decoded
    size_t colorTexturesMissing = 0;  // base-colour textures asked for that could not be read
};

struct Scene {
    std::string name;
    glm::dvec3 origin{0.0};  // world position of the local (0,0,0) that positions are relative to
    std::vector<Mesh> meshes;
    std::vector<Material> materials;  // never empty once loaded: index 0 is a default
    std::vector<AlphaTexture> alphaTextures;
    std::vector<ColorTexture> colorTextures;  // empty unless LoadOptions asked for them
    std::optional<view::Camera> camera;       // none: frame the scene (see frameCamera)
    std::vector<view::Light> lights;          // empty: a default sun is used
    std::optional<Animation> animation;
    // A scene description's "ground": true: a ground plane is added when the scene is set up
    // (apps/shadowlab/scene_setup.h, model_stage.h), unless --ground off.
    bool ground = false;
    LoadStats stats;

    size_t triangleCount() const;
    size_t vertexCount() const;
    Bounds bounds() const;        // in local (origin-relative) coordinates
    bool hasAlphaMasked() const;  // a mesh's material is alpha-tested (MASK or BLEND)
};

}  // namespace shadowlab::scene
