// The alpha-tested materials on the GPU, one source for GLSL (alpha_fetch.glsl) and C++
// (gpu_alpha.h): per scene material an AlphaMaterial (std430, 32 bytes); the textures' bytes
// packed four to a word (byte k of word w is texel byte 4w + k, each texture starting on a word);
// per vertex of the scene's vertex buffer its UV (two floats; zero where the mesh has none).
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

#ifdef __cplusplus
#include <cstdint>

namespace shadowlab::render {
struct AlphaMaterial {
    using uint = uint32_t;
    ALPHA_MATERIAL_MEMBERS
};
static_assert(sizeof(AlphaMaterial) == 32, "std430 layout of AlphaMaterial");
}  // namespace shadowlab::render
#else
struct AlphaMaterial {
    ALPHA_MATERIAL_MEMBERS
};
#endif

#endif
