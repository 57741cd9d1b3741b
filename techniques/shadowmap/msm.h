// Moment shadow maps (Peters and Klein, "Moment Shadow Mapping", I3D 2015), shared by GLSL
// (shadow_filter.glsl, moments.comp) and C++ (tests/shadowmap/msm_test.cpp):
//   1. a depth's four moments (z, z^2, z^3, z^4) in the paper's optimised 64-bit quantisation:
//      an affine map onto [0, 1]^4 that spreads the moments' values over the 16-bit range
//      (the paper's section 4.3; stored in RGBA16_UNORM and filtered there: the map is affine,
//      so filtering commutes with it), and its inverse;
//   2. Hamburger 4MSM: the shadow intensity's lower bound from the three-point canonical
//      representation through the receiver's depth, after biasing the moments towards those of
//      a wide distribution (the moment bias, which keeps the Hankel matrix positive definite
//      after quantisation and blur).
// Depths are the light's NDC depth in [0, 1]. Writing rules: sampling.h's (MSM_INLINE for its
// SL_INLINE, `f` suffixes, an include guard).
#ifndef SHADOWLAB_SHADOWMAP_MSM_H
#define SHADOWLAB_SHADOWMAP_MSM_H

#ifdef __cplusplus
#include <glm/glm.hpp>
#define MSM_INLINE inline
namespace shadowlab::shadowmap {
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using glm::clamp;
using glm::dot;
using glm::max;
using glm::sqrt;
#else
#define MSM_INLINE
#endif

// The quantisation: quantised = msmQuantiseMatrix() * (z, z^2, z^3, z^4) + (msmOffset(), 0,
// 0, 0). Column i holds what moment i adds to each quantised channel.
MSM_INLINE mat4 msmQuantiseMatrix() {
    return mat4(vec4(-2.07224649f, 13.7948857237f, 0.105877704f, 9.7924062118f),
                vec4(32.23703778f, -59.4683975703f, -1.9077466311f, -33.7652110555f),
                vec4(-68.571074599f, 82.0359750338f, 9.3496555107f, 47.9456096605f),
                vec4(39.3703274134f, -35.364903257f, -6.6543490743f, -23.9728048165f));
}

// Its inverse (computed in exact arithmetic from the matrix above, to 10 digits; the test
// checks the round trip).
MSM_INLINE mat4 msmDequantiseMatrix() {
    return mat4(vec4(0.2227744146f, 0.1549679261f, 0.1451988946f, 0.1631274430f),
                vec4(0.0771972861f, 0.1394629427f, 0.2120202157f, 0.2591432266f),
                vec4(0.7926986637f, 0.7963415838f, 0.7258694464f, 0.6539092497f),
                vec4(0.0319417555f, -0.1722823173f, -0.2758014811f, -0.3376131734f));
}

// Shifts the first channel so that every depth in [0, 1] quantises inside [0, 1].
MSM_INLINE float msmOffset() {
    return 0.035955884801f;
}

// The quantised moments of depth z, in [0, 1] (clamped against rounding).
MSM_INLINE vec4 msmQuantise(float z) {
    float z2 = z * z;
    vec4 q = msmQuantiseMatrix() * vec4(z, z2, z2 * z, z2 * z2);
    q.x += msmOffset();
    return clamp(q, vec4(0.0f), vec4(1.0f));
}

// The moments (z, z^2, z^3, z^4), filtered, back from their quantised form.
MSM_INLINE vec4 msmDequantise(vec4 q) {
    q.x -= msmOffset();
    return msmDequantiseMatrix() * q;
}

// Hamburger 4MSM: the fraction of the filter region lit at depth z (1 - the shadow intensity's
// lower bound), from moments b = (E z, E z^2, E z^3, E z^4) and the moment bias alpha.
MSM_INLINE float msmLit(vec4 b, float z, float alpha) {
    b = b * (1.0f - alpha) + vec4(0.5f) * alpha;
    // Solve the Hankel system [1 b1 b2; b1 b2 b3; b2 b3 b4] c = (1, z, z^2) by Cholesky.
    float l21 = b.x;
    float d22 = b.y - b.x * b.x;
    float l32d22 = b.z - b.x * b.y;
    if (!(d22 > 0.0f)) return z <= b.x ? 1.0f : 0.0f;  // a single depth, unbiased
    float l32 = l32d22 / d22;
    float d33 = b.w - b.y * b.y - l32d22 * l32;
    if (!(d33 > 0.0f)) d33 = 1e-12f;
    // Forward substitution (L y = rhs), scaling (D), back substitution (L^T c = y / D).
    float y2 = z - l21;
    float y3 = z * z - b.y - l32 * y2;
    float c3 = y3 / d33;
    float c2 = y2 / d22 - l32 * c3;
    float c1 = 1.0f - l21 * c2 - b.y * c3;
    // The other two support points: the roots of c3 x^2 + c2 x + c1.
    float p = c2 / c3, q = c1 / c3;
    float disc = max(p * p * 0.25f - q, 0.0f);
    float r = sqrt(disc);
    float z2 = -0.5f * p - r, z3 = -0.5f * p + r;
    float shadow;
    if (z <= z2) {
        shadow = 0.0f;
    } else if (z <= z3) {
        shadow = (z * z3 - b.x * (z + z3) + b.y) / ((z3 - z2) * (z - z2));
    } else {
        shadow = 1.0f - (z2 * z3 - b.x * (z2 + z3) + b.y) / ((z - z2) * (z - z3));
    }
    return 1.0f - clamp(shadow, 0.0f, 1.0f);
}

#ifdef __cplusplus
}  // namespace shadowlab::shadowmap
#endif
#undef MSM_INLINE

#endif
