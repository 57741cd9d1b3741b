// izb.alpha, in variants of each traversal fragment shader used only for scenes with
// alpha-tested meshes (framework/shadow/alpha.h's rule; the geometry stage passes the triangle's
// UVs and material, izb_alpha_geom.glsl):
// - exact (IZB_ALPHA=1): a sample the triangle's shadow volume holds is shadowed only where its
//   shadow ray crosses the triangle at an opaque point (the point Embree's filter judges);
// - fragment (IZB_ALPHA=2): the paper's cheap mode, one lookup per light-space fragment.
#ifndef IZB_ALPHA
#define IZB_ALPHA 0
#endif
#if IZB_ALPHA
#include "framework/render/alpha_interface.h"
layout(std430, set = 0, binding = 11) readonly buffer AlphaMaterials {
    AlphaMaterial alphaMaterials[];
};
layout(std430, set = 0, binding = 12) readonly buffer AlphaTexels { uint alphaTexels[]; };
#define ALPHA_UV_ONLY
#include "framework/render/alpha_fetch.glsl"
#ifdef IZB_COMPUTE
vec2 inUv0, inUv1, inUv2;  // the triangle's, set by izb_traverse.comp
uint inMaterial;
#else
layout(location = 5) flat in vec2 inUv0;
layout(location = 6) flat in vec2 inUv1;
layout(location = 7) flat in vec2 inUv2;
layout(location = 8) flat in uint inMaterial;
#endif

#if IZB_ALPHA == 2
// izb.alpha = fragment: is the triangle opaque at the light-space texel's centre? The UV there
// is interpolated as a rasteriser interpolates attributes (extrapolated for a texel the triangle
// only partly covers), and a transparent fragment is dropped before its list is walked: every
// sample in the texel takes the texel's alpha, so holes are aliased at the grid's resolution.
// fragCoord: the texel's centre in texels (a fragment's gl_FragCoord.xy).
bool izbAlphaFragmentOpaque(vec2 fragCoord) {
    AlphaMaterial m = alphaMaterials[inMaterial];
    if (m.textured == 0u) return alphaOpaque(m.baseAlpha, m.cutoff);
    vec2 ndc = fragCoord / float(pc.size.x) * 2.0 - 1.0;
    vec4 c0 = xform.viewProj * vec4(inV0, 1.0);
    vec4 c1 = xform.viewProj * vec4(inV1, 1.0);
    vec4 c2 = xform.viewProj * vec4(inV2, 1.0);
    // Homogeneous barycentrics: b0 c0 + b1 c1 + b2 c2 projects to ndc where b is orthogonal to
    // both rows below; b sums to 1. Valid for a spot light's triangle straddling its plane.
    vec3 rx = vec3(c0.x, c1.x, c2.x) - ndc.x * vec3(c0.w, c1.w, c2.w);
    vec3 ry = vec3(c0.y, c1.y, c2.y) - ndc.y * vec3(c0.w, c1.w, c2.w);
    vec3 b = cross(rx, ry);
    float sum = b.x + b.y + b.z;
    // Zero only for a triangle edge-on to the light, which makeShadowVolume already dropped.
    if (sum == 0.0) return true;
    b /= sum;
    return alphaOpaqueUv(inMaterial, b.x * inUv0 + b.y * inUv1 + b.z * inUv2);
}
#else
// The UV where the ray from o towards the light crosses the triangle's plane (any point of the
// ray gives the same crossing).
vec2 izbCrossingUv(ShadowVolume sv, vec3 o) {
    vec3 dir = toLightFrom(xform, o);
    vec3 q = o + dir * (dot(sv.n, inV0 - o) / dot(sv.n, dir));
    vec3 b = alphaBarycentrics(q, inV0, inV1, inV2);
    return b.x * inUv0 + b.y * inUv1 + b.z * inUv2;
}

// Is the triangle opaque where the ray from o crosses it? (o inside the shadow volume.)
bool izbAlphaOpaque(ShadowVolume sv, vec3 o) {
    AlphaMaterial m = alphaMaterials[inMaterial];
    if (m.textured == 0u) return alphaOpaque(m.baseAlpha, m.cutoff);
    return alphaOpaqueUv(inMaterial, izbCrossingUv(sv, o));
}

#ifdef IZB_ALPHA_FOOTPRINT
// 32 spp: the samples of `hit` (held by the shadow volume) whose rays cross the triangle where
// it is opaque. Under a sun the crossing is an affine function of the footprint coordinates (a
// parallel projection between two planes), so three crossings give every sample's UV; a spot
// light's rays diverge, and each sample gets its own crossing.
uint izbAlphaMask(ShadowVolume sv, IzbFootprint f, uint hit) {
    AlphaMaterial m = alphaMaterials[inMaterial];
    if (m.textured == 0u) return alphaOpaque(m.baseAlpha, m.cutoff) ? hit : 0u;
    vec3 base = f.origin + f.geoNormal * f.epsilon;
    vec2 uv0 = vec2(0.0), du = vec2(0.0), dv = vec2(0.0);
    if (!sv.isSpot) {
        uv0 = izbCrossingUv(sv, base);
        du = izbCrossingUv(sv, base + f.axisU) - uv0;
        dv = izbCrossingUv(sv, base + f.axisV) - uv0;
    }
    uint kept = 0u;
    for (uint rest = hit; rest != 0u; rest &= rest - 1u) {
        int k = findLSB(rest);
        vec2 s = samplePoint(k);
        vec2 uv = sv.isSpot ? izbCrossingUv(sv, base + s.x * f.axisU + s.y * f.axisV)
                            : uv0 + s.x * du + s.y * dv;
        if (alphaOpaqueUv(inMaterial, uv)) kept |= 1u << uint(k);
    }
    return kept;
}
#endif  // IZB_ALPHA_FOOTPRINT
#endif  // IZB_ALPHA == 2
#endif  // IZB_ALPHA
