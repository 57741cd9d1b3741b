// The alpha-tested materials on the GPU, one source for GLSL (alpha_fetch.glsl) and C++
// (gpu_alpha.h): per scene material an AlphaMaterial (std430, 32 bytes); the textures' bytes
// packed four to a word (byte k of word w is texel byte 4w + k, each texture starting on a word);
// per vertex of the scene's vertex buffer an AlphaVertex: its UV (zero where the mesh has none)
// and its mesh's material, so passes that draw clusters of many meshes at once (caster culling's
// indirect draws) still know each triangle's material.
// Writing rules: sampling.h's (an include guard; members a macro both languages expand).
#ifndef SHADOWLAB_RENDER_ALPHA_INTERFACE_H
#define SHADOWLAB_RENDER_ALPHA_INTERFACE_H

#define ALPHA_MATERIAL_MEMBERS                                           \
    float baseAlpha; /* base-colour factor alpha */                      \
    float cutoff;    /* opaque where alpha >= cutoff (alpha.h) */        \
    uint texelWord;  /* first word of its texture in the texel buffer */ \
    uint textured;   /* 0: alpha = baseAlpha everywhere */               \
    uint width;                                                          \
    uint height;                                                         \
    uint wrapU; /* alpha.h's kAlphaWrap* */                              \
    uint wrapV;

#define ALPHA_VERTEX_MEMBERS                                     \
    vec2 uv;                                                     \
    uint material; /* the scene material of the vertex's mesh */ \
    uint pad;

#ifdef __cplusplus
#include <cstdint>

#include <glm/glm.hpp>

namespace shadowlab::render {
struct AlphaMaterial {
    using uint = uint32_t;
    ALPHA_MATERIAL_MEMBERS
};
struct AlphaVertex {
    using uint = uint32_t;
    using vec2 = glm::vec2;
    ALPHA_VERTEX_MEMBERS
};
static_assert(sizeof(AlphaMaterial) == 32, "std430 layout of AlphaMaterial");
static_assert(sizeof(AlphaVertex) == 16, "std430 layout of AlphaVertex");
}  // namespace shadowlab::render
#else
struct AlphaMaterial {
    ALPHA_MATERIAL_MEMBERS
};
struct AlphaVertex {
    ALPHA_VERTEX_MEMBERS
};
#endif

#endif
