// The alpha-test rule shared by GLSL (#include "framework/shadow/alpha.h") and C++, so that the
// G-buffer, the shadow maps, the IZB and the Embree reference cut the same holes in an
// alpha-tested (MASK) occluder:
//   alpha = the material's base-colour factor alpha x its texture's alpha at the point's UV,
//   the point is opaque where alpha >= cutoff (glTF 2.0, "alphaCutoff").
// The UV is interpolated with the point's barycentrics on its triangle (alphaBarycentrics), not
// the rasteriser's attribute interpolation, so a ray hit and a fragment at the same point agree.
// The texture is sampled at level 0, bilinearly between texel centres, with the material's wrap
// modes per axis; texels are bytes (alpha / 255), packed four to a 32-bit word on the GPU.
// Each side fetches its own four texels (alphaBilinearTexels) and blends them (alphaBilinear).
//
// Writing rules: sampling.h's (both languages must accept every line; see its header).
#ifndef SHADOWLAB_SHADOW_ALPHA_H
#define SHADOWLAB_SHADOW_ALPHA_H

#ifdef __cplusplus
#include <cstdint>

#include <glm/glm.hpp>
#ifndef SL_INLINE
#define SL_INLINE inline
#define SL_CONST inline constexpr
#define SL_OUT(T) T&
#define SL_INOUT(T) T&
#endif
namespace shadowlab::shadow {
using uint = uint32_t;
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using ivec2 = glm::ivec2;
using ivec4 = glm::ivec4;
using glm::clamp;
using glm::dot;
using glm::floor;
using glm::mix;
#else
#ifndef SL_INLINE
#define SL_INLINE
#define SL_CONST const
#define SL_OUT(T) out T
#define SL_INOUT(T) inout T
#endif
#endif

// This file is among the sources hashed into the reference cache's key at build time
// (kTracerSourceHash): an edit here makes every cached reference image stale.

// Wrap modes (scene::AlphaWrap has the same values).
SL_CONST uint kAlphaWrapRepeat = 0u;
SL_CONST uint kAlphaWrapClamp = 1u;
SL_CONST uint kAlphaWrapMirror = 2u;

// Barycentrics (weights of a, b, c) of p's projection onto the plane of triangle abc, from the
// edges' Gram matrix: p need not lie exactly on the plane (a G-buffer position is interpolated,
// a ray hit rounded). A degenerate triangle (never drawn: the loaders drop them) gives a's.
SL_INLINE vec3 alphaBarycentrics(vec3 p, vec3 a, vec3 b, vec3 c) {
    vec3 e0 = b - a;
    vec3 e1 = c - a;
    vec3 d = p - a;
    float d00 = dot(e0, e0);
    float d01 = dot(e0, e1);
    float d11 = dot(e1, e1);
    float d20 = dot(d, e0);
    float d21 = dot(d, e1);
    float den = d00 * d11 - d01 * d01;
    if (!(den > 0.0f)) return vec3(1.0f, 0.0f, 0.0f);
    float v = (d11 * d20 - d01 * d21) / den;
    float w = (d00 * d21 - d01 * d20) / den;
    return vec3(1.0f - v - w, v, w);
}

// i modulo period, in [0, period), for negative i too (GLSL leaves % of a negative undefined).
// |i| <= 2^24 (alphaBilinearTexels clamps), so the float quotient is within one of the exact one.
SL_INLINE int alphaModulo(int i, int period) {
    int m = i - period * int(floor(float(i) / float(period)));
    if (m < 0) m += period;
    if (m >= period) m -= period;
    return m;
}

// Texel index i wrapped into [0, n) (n >= 1).
SL_INLINE int alphaWrapTexel(int i, int n, uint mode) {
    if (mode == kAlphaWrapClamp) return clamp(i, 0, n - 1);
    if (mode == kAlphaWrapMirror) {
        int m = alphaModulo(i, 2 * n);
        return m < n ? m : 2 * n - 1 - m;
    }
    return alphaModulo(i, n);
}

// The four texels (x0, y0, x1, y1, wrapped) around uv on a width x height texture and the
// blend weights towards x1 and y1. Texel (x, y) covers [x, x + 1) / width in u; v runs down the
// image rows (glTF: v = 0 at the top row).
SL_INLINE ivec4 alphaBilinearTexels(vec2 uv, int width, int height, uint wrapU, uint wrapV,
                                    SL_OUT(vec2) weight) {
    // Clamped so that the texel indices stay exact ints (a UV of 2^24 / width is 2^24 repeats).
    float x = clamp(uv.x * float(width) - 0.5f, -16777216.0f, 16777216.0f);
    float y = clamp(uv.y * float(height) - 0.5f, -16777216.0f, 16777216.0f);
    float fx = floor(x);
    float fy = floor(y);
    weight = vec2(x - fx, y - fy);
    int x0 = int(fx);
    int y0 = int(fy);
    return ivec4(alphaWrapTexel(x0, width, wrapU), alphaWrapTexel(y0, height, wrapV),
                 alphaWrapTexel(x0 + 1, width, wrapU), alphaWrapTexel(y0 + 1, height, wrapV));
}

// Texel bytes t00 = (x0, y0), t10 = (x1, y0), t01 = (x0, y1), t11 = (x1, y1), as 0..255.
SL_INLINE float alphaBilinear(float t00, float t10, float t01, float t11, vec2 weight) {
    float top = mix(t00, t10, weight.x);
    float bottom = mix(t01, t11, weight.x);
    return mix(top, bottom, weight.y) * (1.0f / 255.0f);
}

// Opaque where alpha >= cutoff (glTF: "rendered fully opaque ... greater than or equal").
SL_INLINE bool alphaOpaque(float alpha, float cutoff) {
    return alpha >= cutoff;
}

#ifdef __cplusplus
}  // namespace shadowlab::shadow
#endif

#endif
