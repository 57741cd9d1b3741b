// Shadow-map filters (GLSL only; the includer enables GL_EXT_control_flow_attributes), shared by techniques/shadowmap and techniques/cascades. Each
// returns the lit fraction of the receiver at map coordinates `uv` (0..1) and light depth `z`;
// `grad` is the receiver plane's depth change per texel (receiver-plane depth bias: every tap
// compares against the receiver's own depth under that tap, not the centre's; zero disables
// it). A tap outside the map is lit: fitted maps hold every receiver with a margin, so only
// receivers outside the light's reach land there.
#ifndef SHADOWLAB_SHADOWMAP_FILTER_GLSL
#define SHADOWLAB_SHADOWMAP_FILTER_GLSL

// The map types and lookups. One map by default; an includer with an array of maps (cascades)
// defines all four first, e.g. SM_MAP sampler2DArray with a layer in a global variable.
#ifndef SM_MAP
#define SM_MAP sampler2D
#define SM_FETCH(map, t) texelFetch(map, t, 0).r
#define SM_COMPARE_MAP sampler2DShadow
#define SM_COMPARE(map, uv, z) texture(map, vec3(uv, z))
#endif

// Filters (ShadowMapFilter in shadowmap_technique.cpp).
#define SM_FILTER_HARD 0
#define SM_FILTER_PCF2X2 1
#define SM_FILTER_PCF 2
#define SM_FILTER_POISSON 3
#define SM_FILTER_EVSM 4
#define SM_FILTER_MSM 5

#include "techniques/shadowmap/msm.h"

// ---- The receiver: where it lands in the map, and its biases' units -----------------------

// Map texel coordinates (uv * res) and depth of the camera-relative point q under viewProj.
vec3 smLightTexel(mat4 viewProj, int res, vec3 q) {
    vec4 c = viewProj * vec4(q, 1.0);
    vec3 ndc = c.xyz / c.w;
    return vec3((ndc.xy * 0.5 + 0.5) * float(res), ndc.z);
}

// World size of one texel at q: the clip-space x step of a texel over the row's length (for a
// perspective light, at q's distance).
float smWorldTexel(mat4 viewProj, int res, vec3 q) {
    vec4 c = viewProj * vec4(q, 1.0);
    vec3 row = vec3(viewProj[0][0], viewProj[1][0], viewProj[2][0]);
    return 2.0 * abs(c.w) / (float(res) * max(length(row), 1e-30));
}

// Receiver-plane depth bias: the depth change per texel along the receiver's plane (through q,
// normal n), from two tangent steps of about one texel: exact for an orthographic light, first
// order for a spot. Bounded: near grazing incidence the slope grows without limit, and a bias
// larger than a few texels' worth of depth only moves shadows.
vec2 smPlaneSlope(mat4 viewProj, int res, vec3 q, vec3 n, float step) {
    vec3 t1 = normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 t2 = cross(n, t1);
    vec3 c0 = smLightTexel(viewProj, res, q);
    vec3 c1 = smLightTexel(viewProj, res, q + step * t1);
    vec3 c2 = smLightTexel(viewProj, res, q + step * t2);
    vec2 a = c1.xy - c0.xy, b = c2.xy - c0.xy;
    float dz1 = c1.z - c0.z, dz2 = c2.z - c0.z;
    float det = a.x * b.y - a.y * b.x;
    if (!(abs(det) > 1e-12)) return vec2(0.0);  // edge-on to the light
    vec2 g = vec2(b.y * dz1 - a.y * dz2, a.x * dz2 - b.x * dz1) / det;
    float limit = 0.05;
    return length(g) > limit ? g * (limit / length(g)) : g;
}

// ---- Filters -------------------------------------------------------------------------------

// One nearest-texel compare at texel t (integer coordinates) against depth zRef: 1 = lit.
float smTap(SM_MAP map, ivec2 t, int res, float zRef) {
    if (any(lessThan(t, ivec2(0))) || any(greaterThanEqual(t, ivec2(res)))) return 1.0;
    return zRef <= SM_FETCH(map, t) ? 1.0 : 0.0;
}

// The receiver's depth at the centre of texel t, from its depth z at uv and the plane slope.
float smPlaneDepth(vec2 uv, float z, vec2 grad, ivec2 t, int res) {
    return z + dot(grad, vec2(t) + 0.5 - uv * float(res));
}

float smHard(SM_MAP map, vec2 uv, float z, vec2 grad, int res) {
    ivec2 t = ivec2(floor(uv * float(res)));
    return smTap(map, t, res, smPlaneDepth(uv, z, grad, t, res));
}

// Hardware 2x2 comparison PCF (the sampler compares with LESS_OR_EQUAL and filters bilinearly;
// no per-tap plane depth).
float smPcf2x2(SM_COMPARE_MAP map, vec2 uv, float z) {
    return SM_COMPARE(map, uv, z);
}

// n x n PCF, n >= 2: a box of n - 1 texels per axis centred on uv, each texel compare weighted
// by its overlap with the box (n = 2 is bilinear PCF), so the result moves continuously with
// uv. The box spans at most n texels per axis.
float smOverlap(float a, float b, float t) {
    return max(0.0, min(b, t + 0.5) - max(a, t - 0.5));
}

float smPcf(SM_MAP map, vec2 uv, float z, vec2 grad, int res, int n) {
    vec2 lo = uv * float(res) - 0.5 - 0.5 * float(n - 1);  // texel-centre coordinates
    vec2 hi = lo + float(n - 1);
    ivec2 first = ivec2(floor(lo + 0.5));
    float sum = 0.0, weight = 0.0;
    for (int j = 0; j < n; ++j) {
        float wy = smOverlap(lo.y, hi.y, float(first.y + j));
        for (int i = 0; i < n; ++i) {
            float w = wy * smOverlap(lo.x, hi.x, float(first.x + i));
            if (w <= 0.0) continue;
            ivec2 t = first + ivec2(i, j);
            sum += w * smTap(map, t, res, smPlaneDepth(uv, z, grad, t, res));
            weight += w;
        }
    }
    return weight > 0.0 ? sum / weight : 1.0;
}

// 16-tap Poisson disc of `radius` texels, rotated per pixel by `angle` (interleaved gradient
// noise), which turns banding into noise.
const vec2 kSmPoisson[16] = vec2[](
    vec2(-0.94201624, -0.39906216), vec2(0.94558609, -0.76890725), vec2(-0.09418410, -0.92938870),
    vec2(0.34495938, 0.29387760), vec2(-0.91588581, 0.45771432), vec2(-0.81544232, -0.87912464),
    vec2(-0.38277543, 0.27676845), vec2(0.97484398, 0.75648379), vec2(0.44323325, -0.97511554),
    vec2(0.53742981, -0.47373420), vec2(-0.26496911, -0.41893023), vec2(0.79197514, 0.19090188),
    vec2(-0.24188840, 0.99706507), vec2(-0.81409955, 0.91437590), vec2(0.19984126, 0.78641367),
    vec2(0.14383161, -0.14100790));

float smPoisson(SM_MAP map, vec2 uv, float z, vec2 grad, int res, float radius, float angle) {
    float c = cos(angle), s = sin(angle);
    mat2 rot = mat2(c, s, -s, c);
    float sum = 0.0;
    // Unrolled: a variable index into the constant table is a per-lane gather on lavapipe.
    [[unroll]] for (int k = 0; k < 16; ++k) {
        vec2 q = uv * float(res) + radius * (rot * kSmPoisson[k]);
        ivec2 t = ivec2(floor(q));
        sum += smTap(map, t, res, z + dot(grad, q - uv * float(res)));
    }
    return sum / 16.0;
}

// Interleaved gradient noise (Jimenez 2014) in [0, 2 pi): a per-pixel rotation.
float smRotation(uvec2 px) {
    return 6.2831853 * fract(52.9829189 * fract(dot(vec2(px), vec2(0.06711056, 0.00583715))));
}

// EVSM (4 moments, exponential warp): the warped depths of a receiver at depth z in [0, 1].
vec2 smEvsmWarp(float z, vec2 exponents) {
    float w = 2.0 * z - 1.0;
    return vec2(exp(exponents.x * w), -exp(-exponents.y * w));
}

float smChebyshev(vec2 moments, float t, float minVariance) {
    if (t <= moments.x) return 1.0;
    float variance = max(moments.y - moments.x * moments.x, minVariance);
    float d = t - moments.x;
    return variance / (variance + d * d);
}

// moments: the blurred (e+, e+^2, e-, e-^2); bleed: light-bleeding reduction in [0, 1).
float smEvsm(vec4 moments, float z, vec2 exponents, float bleed) {
    vec2 w = smEvsmWarp(z, exponents);
    // Minimum variances scaled to each warp's derivative (MJP's Shadows sample does the same).
    vec2 dw = exponents * abs(w) * 1e-4;
    float p = smChebyshev(moments.xy, w.x, dw.x * dw.x);
    float n = smChebyshev(moments.zw, w.y, dw.y * dw.y);
    float lit = min(p, n);
    return clamp((lit - bleed) / (1.0 - bleed), 0.0, 1.0);
}

// MSM: q the blurred quantised moments (msm.h), alpha the moment bias, bleed as EVSM's.
float smMsm(vec4 q, float z, float alpha, float bleed) {
    float lit = msmLit(msmDequantise(q), z, alpha);
    return clamp((lit - bleed) / (1.0 - bleed), 0.0, 1.0);
}

#endif
