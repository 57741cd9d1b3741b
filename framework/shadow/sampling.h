// Shadow sampling rules shared by GLSL (#include "framework/shadow/sampling.h" with
// GL_GOOGLE_include_directive, GLSL 450) and C++ (GLM mirrors the GLSL types), so that the GPU
// techniques and the Embree reference (techniques/reference) shade exactly the same samples:
//   1. the self-shadowing epsilon and the shadow-ray origin,
//   2. the facing / spot-cone rules that shadow a sample by definition,
//   3. the pixel footprint on the sample's tangent plane (the paper's uQuad), clipped at creases,
//      and where its samples' shadow rays start,
//   4. the 32-sample pattern on that footprint.
// Everything is camera-relative (see framework/render/frame_view.h): the camera is at the origin.
//
// Writing rules for this file (both languages must accept every line): float literals carry an
// `f` suffix (GLSL 4.50 accepts it, and C++ then never mixes double into glm), functions are
// SL_INLINE, out-parameters are SL_OUT(type) (SL_INOUT when read: a GLSL `out` starts undefined),
// constants SL_CONST, no C++-only or GLSL-only built-ins outside the #ifdef blocks. An include
// guard instead of #pragma once: glslang's preprocessor does not know the pragma.
#ifndef SHADOWLAB_SHADOW_SAMPLING_H
#define SHADOWLAB_SHADOW_SAMPLING_H

#ifdef __cplusplus
#include <glm/glm.hpp>
#define SL_INLINE inline
#define SL_CONST inline constexpr
#define SL_OUT(T) T&
#define SL_INOUT(T) T&
namespace shadowlab::shadow {
// GLSL spellings of the GLM types and functions used below.
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
using glm::abs;
using glm::clamp;
using glm::cos;
using glm::dot;
using glm::floor;
using glm::length;
using glm::max;
using glm::min;
using glm::normalize;
#else
#define SL_INLINE
#define SL_CONST const
#define SL_OUT(T) out T
#define SL_INOUT(T) inout T
#endif

// This file is among the sources hashed into the reference cache's key at build time
// (kTracerSourceHash, techniques/reference/reference_cache.h): any edit here makes every cached
// reference image stale, with no version number to bump.

// ---- 1. Self-shadowing epsilon -------------------------------------------------------------
// A receiver sample lies on its own triangle; its shadow ray starts at p + ng * eps (ng the unit
// geometric normal, which faces the light whenever a ray is traced) with tmin = 0. The error eps
// must exceed scales with the magnitude of the coordinates, never a fixed constant:
//  - G-buffer positions are fp32, interpolated from camera-relative vertices: ~1e-6 relative
//    error of |p| (a few ulps of 2^-24 each for the offset, the interpolation and the store);
//  - the reference converts them to the scene's local coordinates (p - sceneOffset, fp32) and
//    Embree intersects there: ~1e-7 of the local magnitude, bounded by the scene radius R
//    (EmbreeScene::radius(): the farthest bounds corner from the local origin).
// kRelativeEpsilon = 1e-4 is 100x the first error and, with kMinScale = 1e-2, eps >= 1e-6 R is
// 10x the second (1e-7 R). It stays far below a pixel: at 1080p a pixel spans ~7e-4 rad, so eps
// is ~1/7 of the pixel's width at the sample's distance. What it costs: light leaks into
// concave corners over a distance ~eps / tan(light elevation), i.e. sub-pixel.
SL_CONST float kRelativeEpsilon = 1e-4f;
SL_CONST float kMinScale = 1e-2f;

// With another relative epsilon (izb.epsilon): a technique run that way no longer judges
// samples exactly as the reference does, which is the point of exposing it.
SL_INLINE float selfShadowEpsilonWith(vec3 cameraRelativePos, float sceneRadius, float relative) {
    return relative * max(length(cameraRelativePos), kMinScale * sceneRadius);
}

SL_INLINE float selfShadowEpsilon(vec3 cameraRelativePos, float sceneRadius) {
    return selfShadowEpsilonWith(cameraRelativePos, sceneRadius, kRelativeEpsilon);
}

// Origin of the shadow ray of a sample at p with unit geometric normal ng (tmin = 0).
SL_INLINE vec3 shadowRayOrigin(vec3 p, vec3 ng, float eps) {
    return p + ng * eps;
}

// ---- 2. Facing rule and spot cone ----------------------------------------------------------
// A sample whose geometric normal does not face the light is shadowed by definition (no ray is
// traced); IZB's N.L culling uses exactly this rule. N.L = 0 exactly counts as shadowed.
// toLight: -light.direction for a directional light, normalize(lightPos - p) for a spot.
SL_INLINE bool facesLight(vec3 ng, vec3 toLight) {
    return dot(ng, toLight) > 0.0f;
}

// Spot cone: a sample is outside (hence shadowed) when the angle between the light's axis and
// the direction from the light to the sample exceeds coneAngle (half-angle, radians).
SL_INLINE bool insideSpotCone(vec3 toLight, vec3 axis, float coneAngle) {
    return dot(-toLight, axis) >= cos(coneAngle);
}

// Both rules: false means shadowed without tracing. axis/coneAngle are ignored unless isSpot.
SL_INLINE bool mayBeLit(vec3 ng, vec3 toLight, bool isSpot, vec3 axis, float coneAngle) {
    return facesLight(ng, toLight) && (!isSpot || insideSpotCone(toLight, axis, coneAngle));
}

// ---- 3. Pixel footprint on the tangent plane (uQuad) ----------------------------------------
// Unit camera-relative direction through the pixel-space point `pixel` (corners of pixel (x, y)
// are (x, y), (x + 1, y), (x, y + 1), ...) of an image of `size` pixels: NDC = pixel / size * 2 - 1
// at depth 1 (the far plane), Vulkan clip conventions (y down, depth 0..1) as in FrameView.
SL_INLINE vec3 pixelCornerDirection(mat4 invViewProj, vec2 pixel, vec2 size) {
    vec2 ndc = pixel / size * 2.0f - 1.0f;
    vec4 h = invViewProj * vec4(ndc.x, ndc.y, 1.0f, 1.0f);
    return normalize(vec3(h.x, h.y, h.z) / h.w);
}

// Grazing-angle clamp: each footprint axis is at most this many times the pixel's width at the
// sample's distance, i.e. the footprint is exact down to N.V = 1/8 (83 degrees) and stops
// growing beyond, so it stays finite at N.V = 0 (the paper elongates it along the view
// direction as N.V -> 0; the clamp bounds that).
SL_CONST float kMaxFootprintStretch = 8.0f;

// One footprint axis: the un-projected pixel edge `a` (perpendicular-ish to the view ray, length
// = the pixel's width at distance |p|) slid along the unit view ray v into the plane of unit
// normal ng: axis = a - v * dot(a, ng) / vn with vn = dot(v, ng). Written as w / vn with
// w = a * vn - v * dot(a, ng), which is finite for every vn and lies in the plane (dot(w, ng) = 0),
// so the clamp keeps the in-plane direction even at vn = 0.
SL_INLINE vec3 footprintAxis(vec3 a, vec3 v, vec3 ng, float vn) {
    vec3 w = a * vn - v * dot(a, ng);
    float wl = length(w);
    if (!(wl > 0.0f)) return vec3(0.0f);
    float len = min(wl / max(abs(vn), 1e-20f), kMaxFootprintStretch * length(a));
    return w * ((vn < 0.0f ? -1.0f : 1.0f) * len / wl);
}

// Footprint of the pixel whose G-buffer sample is p (camera-relative) with geometric normal ng
// (need not be exactly unit: fp16 G-buffer normals are normalised here). d00, d10, d01: unit
// corner directions (x, y), (x + 1, y), (x, y + 1) from pixelCornerDirection. Result: the
// parallelogram origin + u * axisU + v * axisV, u, v in [0, 1].
// Construction: the corner rays intersected with the plane (p, ng), linearised about p (the
// differential footprint: exact to first order in the pixel's angular size, ~1e-3 relative at
// 1080p, and continuous between pixels, where exact corner intersections break down once a
// corner ray runs parallel to the plane), clamped by kMaxFootprintStretch, and centred on p:
// the footprint's centre (u, v) = (0.5, 0.5) is exactly the G-buffer sample.
SL_INLINE void pixelFootprint(vec3 p, vec3 ng, vec3 d00, vec3 d10, vec3 d01, SL_OUT(vec3) origin,
                              SL_OUT(vec3) axisU, SL_OUT(vec3) axisV) {
    float dist = length(p);
    vec3 v = p / max(dist, 1e-30f);
    vec3 n = normalize(ng);
    float vn = dot(v, n);
    axisU = footprintAxis((d10 - d00) * dist, v, n, vn);
    axisV = footprintAxis((d01 - d00) * dist, v, n, vn);
    origin = p - 0.5f * axisU - 0.5f * axisV;
}

// ---- 3b. Clipping the footprint at creases --------------------------------------------------
// Where two visible surfaces meet inside a pixel (a box standing on the ground, seen from the
// camera), the tangent plane of the pixel's sample continues behind the other surface: the
// unclipped footprint puts samples under the box, which are shadowed, while the primary rays
// through that part of the pixel see the box's lit side. So each half of the footprint (from
// its centre p towards the -u, +u, -v, +v pixel edge) is cut where the plane meets the plane of
// the neighbouring pixel's sample across that edge, when the part beyond lies behind it as
// seen from the camera (a concave crease). Convex edges and silhouettes (the neighbour's plane
// passes behind p) and coplanar neighbours keep the whole half. The cut is quantised to
// kCreaseSteps levels so that the GPU can store it in one byte per half (4 per pixel) and the
// reference, computing it from the same G-buffer values, lands on the same level; a level
// differs only where rounding puts the cut on a step boundary, which moves samples by 1/64 of
// a half-pixel and so changes bits only where a shadow edge passes there.
SL_CONST int kCreaseSteps = 64;

// A neighbour whose sample lies this close to p's plane (in half-axis lengths) continues it:
// nothing is cut, whatever its normal. Deciding this from the positions alone lets the GPU
// skip the neighbour's normal for most pixels.
SL_CONST float kCoplanarTolerance = 1e-2f;

SL_INLINE bool neighbourOnPlane(vec3 p, vec3 n, vec3 halfAxis, vec3 q) {
    return abs(dot(q - p, n)) <= kCoplanarTolerance * length(halfAxis);
}

// The kept fraction of the half-axis `halfAxis` (from p to the footprint's edge), as a level in
// [1, kCreaseSteps] (kCreaseSteps = all kept). n: p's unit geometric normal; q, nq: the
// neighbour's camera-relative sample and geometric normal (the camera is at the origin).
// hasNeighbour false: the image border or an empty pixel, nothing to clip against.
SL_INLINE int creaseLevel(vec3 p, vec3 n, vec3 halfAxis, bool hasNeighbour, vec3 q, vec3 nq) {
    if (!hasNeighbour || neighbourOnPlane(p, n, halfAxis, q)) return kCreaseSteps;
    vec3 m = normalize(nq);
    float camSide = -dot(q, m);      // the camera's side of the neighbour's plane
    float atP = dot(p - q, m);       // p's side: the same as the camera's at a concave crease
    float slope = dot(halfAxis, m);  // change along the half-axis, per unit of it
    // Nearly parallel planes cross far away or not at all, and the ratio below is ill-defined.
    if (!(abs(slope) > 1e-3f * length(halfAxis))) return kCreaseSteps;
    if (!(camSide * atP > 0.0f)) return kCreaseSteps;  // p behind it: a convex edge
    float t = -atP / slope;                            // the crossing, in units of the half-axis
    if (!(t > 0.0f && t < 1.0f)) return kCreaseSteps;
    return int(clamp(floor(t * float(kCreaseSteps)), 1.0f, float(kCreaseSteps)));
}

// Shrinks the footprint (origin, axisU, axisV from pixelFootprint, centred on p) to the kept
// part of each half: levels = (-u, +u, -v, +v) from creaseLevel. The 32 samples then cover the
// clipped parallelogram. All levels at kCreaseSteps leave the footprint bit-for-bit unchanged.
SL_INLINE void clipFootprint(vec3 p, ivec4 levels, SL_OUT(vec3) origin, SL_INOUT(vec3) axisU,
                             SL_INOUT(vec3) axisV) {
    float s = 0.5f / float(kCreaseSteps);
    float uLo = s * float(levels.x), uHi = s * float(levels.y);
    float vLo = s * float(levels.z), vHi = s * float(levels.w);
    vec3 u = axisU, v = axisV;
    origin = p - uLo * u - vLo * v;
    axisU = (uLo + uHi) * u;
    axisV = (vLo + vHi) * v;
}

// ---- 3c. Where a footprint sample's shadow ray starts ------------------------------------------
// The footprint is a first-order model of the surface over the pixel. On surfaces with relief
// below the pixel's size (roof tiles, a scanned bunny, bark) the tangent plane dips under the
// neighbouring relief, and its samples would be shadowed by the very surface they stand for:
// measured against 32 primary rays, that made 32 spp worse than 1 spp on the bunny (16x) and
// Sponza's roofs (1.9x). So the shadow rays of footprint samples ignore occluders closer than
// kFootprintRayStart pixel diagonals (at the sample's distance, unstretched): occlusion at a
// smaller scale is below what the footprint resolves. What it costs: a thin occluder touching
// the receiver (a sheet, a leaf; not a closed mesh, whose far side still blocks) leaks light
// within that distance of the contact. The 1-spp sample keeps tmin = 0.
SL_CONST float kFootprintRayStart = 1.0f;

// The distance along a footprint sample's shadow ray at which it starts (the ray's tmin), for
// the pixel of sample p with corner directions d00, d10, d01 (pixelFootprint's).
SL_INLINE float footprintRayStart(vec3 p, vec3 d00, vec3 d10, vec3 d01) {
    return kFootprintRayStart * length(p) * length((d10 - d00) + (d01 - d00));
}

// Spot light at lightPos: the rays start this fraction of the way from their origin to the
// light (one fraction per pixel, from its centre sample, so that the start point stays affine
// in the footprint coordinates), at most half the way.
SL_INLINE float spotRayStartFraction(vec3 p, vec3 lightPos, float start) {
    return min(start / max(length(lightPos - p), 1e-30f), 0.5f);
}

// ---- 4. The 32-sample pattern ---------------------------------------------------------------
// Halton points (base 2, base 3), indices 1..32 (index 0 would be the corner (0, 0)), all in
// (0, 1)^2, as x0, y0, x1, y1, ... Bit k of a 32-bit visibility mask is sample k; 1 = shadowed.
SL_CONST int kSampleCount = 32;
#define SL_HALTON_2_3_32                                                                           \
    0.5f, 0.333333333f, 0.25f, 0.666666667f, 0.75f, 0.111111111f, 0.125f, 0.444444444f, 0.625f,    \
        0.777777778f, 0.375f, 0.222222222f, 0.875f, 0.555555556f, 0.0625f, 0.888888889f, 0.5625f,  \
        0.037037037f, 0.3125f, 0.37037037f, 0.8125f, 0.703703704f, 0.1875f, 0.148148148f, 0.6875f, \
        0.481481481f, 0.4375f, 0.814814815f, 0.9375f, 0.259259259f, 0.03125f, 0.592592593f,        \
        0.53125f, 0.925925926f, 0.28125f, 0.0740740741f, 0.78125f, 0.407407407f, 0.15625f,         \
        0.740740741f, 0.65625f, 0.185185185f, 0.40625f, 0.518518519f, 0.90625f, 0.851851852f,      \
        0.09375f, 0.296296296f, 0.59375f, 0.62962963f, 0.34375f, 0.962962963f, 0.84375f,           \
        0.012345679f, 0.21875f, 0.345679012f, 0.71875f, 0.679012346f, 0.46875f, 0.12345679f,       \
        0.96875f, 0.456790123f, 0.015625f, 0.790123457f
#ifdef __cplusplus
inline constexpr float kSamplePoints[64] = {SL_HALTON_2_3_32};
#else
const float kSamplePoints[64] = float[](SL_HALTON_2_3_32);
#endif

// Sample k in [0, 32) in footprint coordinates (u, v).
SL_INLINE vec2 samplePoint(int k) {
    return vec2(kSamplePoints[2 * k], kSamplePoints[2 * k + 1]);
}

// Sample k's camera-relative position on the footprint.
SL_INLINE vec3 footprintSample(vec3 origin, vec3 axisU, vec3 axisV, int k) {
    vec2 s = samplePoint(k);
    return origin + s.x * axisU + s.y * axisV;
}

#ifdef __cplusplus
}  // namespace shadowlab::shadow
#endif

#endif  // SHADOWLAB_SHADOW_SAMPLING_H
