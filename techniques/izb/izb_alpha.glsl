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

// Is the triangle opaque where the ray from o towards the light crosses its plane? (o inside
// the shadow volume, so the ray does cross it.) Any point of the ray gives the same crossing.
bool izbAlphaOpaque(ShadowVolume sv, vec3 o) {
    if (alphaMaterials[inMaterial].textured == 0u) {
        AlphaMaterial m = alphaMaterials[inMaterial];
        return alphaOpaque(m.baseAlpha, m.cutoff);
    }
    vec3 dir = toLightFrom(xform, o);
    vec3 q = o + dir * (dot(sv.n, inV0 - o) / dot(sv.n, dir));
    vec3 b = alphaBarycentrics(q, inV0, inV1, inV2);
    return alphaOpaqueUv(inMaterial, b.x * inUv0 + b.y * inUv1 + b.z * inUv2);
}
#endif
