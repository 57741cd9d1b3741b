#pragma once
// The alpha test on the host: framework/shadow/alpha.h's rule over a Scene's data, for the
// Embree reference's filter functions and the tests' closed forms. Evaluates exactly what the
// GPU passes evaluate: the same functions, on the same bytes.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "framework/scene/scene.h"

namespace shadowlab::scene {

// alpha.h's bilinear level-0 lookup of `texture` at uv (0..1; texture must not be empty).
float textureAlpha(const AlphaTexture& texture, glm::vec2 uv, AlphaWrap wrapU, AlphaWrap wrapV);

// One alpha-tested mesh. It holds pointers into the Scene (or copies the caller keeps alive).
struct AlphaSurface {
    const std::vector<uint32_t>* indices = nullptr;
    const std::vector<glm::vec2>* uvs = nullptr;  // null: no texture (alpha = baseAlpha)
    const AlphaTexture* texture = nullptr;        // null: no texture, or it could not be read
    float baseAlpha = 1.0f;
    float cutoff = 0.5f;
    AlphaWrap wrapU = AlphaWrap::Repeat, wrapV = AlphaWrap::Repeat;

    // Alpha at barycentrics (weights of the triangle's vertices 0, 1, 2).
    float alpha(uint32_t triangle, glm::vec3 barycentrics) const;
    bool opaque(uint32_t triangle, glm::vec3 barycentrics) const;
    // Every point has the same answer (no texture): alpha = baseAlpha.
    bool uniform() const { return texture == nullptr; }
};

// The mesh's alpha test, or none when its material is not alpha-tested (scene::alphaTested).
std::optional<AlphaSurface> alphaSurface(const Scene& scene, const Mesh& mesh);

}  // namespace shadowlab::scene
