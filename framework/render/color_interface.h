// The base-colour textures on the GPU, one source for GLSL (gbuffer.frag's COLOR_TEXTURE
// variant) and C++ (gpu_color.h): per scene material a ColorMaterial (std430, 32 bytes); the
// textures' texels one 32-bit word each (RGBA8, sRGB-encoded, R in the low byte); per vertex of
// the scene's vertex buffer its UV (zero where its mesh has none). Used for the lit image only.
// Writing rules: sampling.h's (an include guard; members a macro both languages expand).
#ifndef SHADOWLAB_RENDER_COLOR_INTERFACE_H
#define SHADOWLAB_RENDER_COLOR_INTERFACE_H

#define COLOR_MATERIAL_MEMBERS                                          \
    uint texelWord; /* its texture's first texel in the texel buffer */ \
    uint textured;  /* 0: the base-colour factor alone */               \
    uint width;                                                         \
    uint height;                                                        \
    uint wrapU; /* alpha.h's kAlphaWrap* */                             \
    uint wrapV;                                                         \
    uint pad0;                                                          \
    uint pad1;

#ifdef __cplusplus
#include <cstdint>

namespace shadowlab::render {
struct ColorMaterial {
    using uint = uint32_t;
    COLOR_MATERIAL_MEMBERS
};
static_assert(sizeof(ColorMaterial) == 32, "std430 layout of ColorMaterial");
}  // namespace shadowlab::render
#else
struct ColorMaterial {
    COLOR_MATERIAL_MEMBERS
};
#endif

#endif
