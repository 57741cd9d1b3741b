// The render passes' push constants, one source for GLSL and C++ (shade.comp, caster_cull.comp,
// light_fit.comp, light_depth*.vert, gbuffer_common.glsl and the passes that push them).
// Writing rules: sampling.h's (both languages must accept every line; an include guard, not
// #pragma once); each block's members are a macro both languages expand.
#ifndef SHADOWLAB_RENDER_INTERFACE_H
#define SHADOWLAB_RENDER_INTERFACE_H

#define SHADE_PUSH_MEMBERS                                                                       \
    vec4 light;    /* xyz: direction of travel (directional) or camera-relative position */     \
                   /* (spot); w: 0 directional, 1 spot */                                       \
    vec4 spotAxis; /* xyz: spot axis; w: cos(cone half-angle) */                                \
    vec4 radiance; /* rgb: colour * intensity */                                                \
    uvec4 size;    /* xy: image size */

#define CULL_PUSH_MEMBERS                                                                        \
    vec4 sceneOffset; /* scene-local -> camera-relative */                                      \
    uvec4 counts;     /* clusters, views, flags (CULL_*), frustum test off (0 / 1) */

#define FIT_PUSH_MEMBERS                                                                         \
    uint resolution;    /* texels per side of the map or grid the fit is for */                 \
    float marginTexels; /* added on every side in x and y */

// light_depth.vert reads viewProj; light_depth_xform.vert the layer's transform instead.
#define LIGHT_DEPTH_PUSH_MEMBERS                                                                 \
    mat4 viewProj;    /* camera-relative world -> light clip space */                           \
    vec4 sceneOffset; /* scene-local -> camera-relative, formed in double on the CPU */         \
    uint layer;       /* light_depth_xform.vert: the layer being rendered, its transform */

#define GBUFFER_PUSH_MEMBERS                                                                     \
    mat4 viewProj;    /* camera-relative world -> clip */                                       \
    vec4 sceneOffset; /* xyz: scene origin - camera position */                                 \
    vec4 forward;     /* xyz: camera forward (unit), for linear view depth */                   \
    vec4 baseColor;   /* rgb: material colour */                                                \
    uint firstIndex;  /* of this draw in the index buffer */                                    \
    int vertexOffset; /* of this draw in the vertex buffer */                                   \
    uint material;    /* gbuffer.frag's alpha variant: the draw's scene material */

#ifdef __cplusplus
#include <cstdint>

#include <glm/glm.hpp>

namespace shadowlab::render {
// The GLSL spellings the members use.
namespace glsl {
using uint = uint32_t;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
}  // namespace glsl
#define SHADOWLAB_GLSL_TYPES                                                                     \
    using uint = glsl::uint;                                                                     \
    using vec4 = glsl::vec4;                                                                     \
    using uvec4 = glsl::uvec4;                                                                   \
    using mat4 = glsl::mat4;
struct ShadePush {
    SHADOWLAB_GLSL_TYPES
    SHADE_PUSH_MEMBERS
};
struct CullPush {
    SHADOWLAB_GLSL_TYPES
    CULL_PUSH_MEMBERS
};
struct FitPush {
    SHADOWLAB_GLSL_TYPES
    FIT_PUSH_MEMBERS
};
struct LightDepthPush {
    SHADOWLAB_GLSL_TYPES
    LIGHT_DEPTH_PUSH_MEMBERS
};
struct GBufferPush {
    SHADOWLAB_GLSL_TYPES
    GBUFFER_PUSH_MEMBERS
};
#undef SHADOWLAB_GLSL_TYPES
static_assert(sizeof(GBufferPush) <= 128 && sizeof(LightDepthPush) <= 128,
              "push constants are limited to 128 bytes");
}  // namespace shadowlab::render
#endif

#endif
