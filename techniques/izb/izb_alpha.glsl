// izb.alpha = exact (IZB_ALPHA=1, a variant of each traversal shader, used only for scenes with
// alpha-tested meshes): a sample the triangle's shadow volume holds is shadowed only where its
// shadow ray crosses the triangle at an opaque point (framework/shadow/alpha.h's rule at the
// intersection, the point Embree's filter judges). The geometry stage passes the triangle's
// UVs and material (izb_alpha_geom.glsl).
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
layout(location = 5) flat in vec2 inUv0;
layout(location = 6) flat in vec2 inUv1;
layout(location = 7) flat in vec2 inUv2;
layout(location = 8) flat in uint inMaterial;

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
#endif
#endif
