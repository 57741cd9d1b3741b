// The shadow maps' shader interface, one source for GLSL and C++ (shadowmap_apply.comp,
// cascades_apply.comp, moments.comp, moments_blur.comp and the techniques that push them).
// Writing rules: izb_interface.h's (the members a macro both languages expand; an include
// guard, not #pragma once).
#ifndef SHADOWLAB_MAP_INTERFACE_H
#define SHADOWLAB_MAP_INTERFACE_H

// The apply passes (one map, or the cascades' array).
#define SM_APPLY_PUSH_MEMBERS                                                                 \
    uvec4 size;  /* width, height, map resolution, filter (SM_FILTER_*) */                    \
    vec4 params; /* normal offset (texels), kernel n / Poisson radius (texels), plane bias */ \
                 /* on, EVSM / MSM light-bleeding reduction */                                \
    vec4 evsm;   /* EVSM: positive and negative exponents; z: MSM moment bias (unused by */   \
                 /* cascades) */

// EVSM's moments and blur passes.
#define SM_MOMENTS_PUSH_MEMBERS                                                   \
    uvec4 size; /* resolution, blur radius r, blur direction (0 = x, 1 = y), 0 */ \
    vec4 evsm;  /* positive and negative exponents (moments only) */

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace shadowlab::shadowmap {
struct ApplyPush {
    using vec4 = glm::vec4;
    using uvec4 = glm::uvec4;
    SM_APPLY_PUSH_MEMBERS
};
struct MomentsPush {
    using vec4 = glm::vec4;
    using uvec4 = glm::uvec4;
    SM_MOMENTS_PUSH_MEMBERS
};
}  // namespace shadowlab::shadowmap
#endif

#endif
