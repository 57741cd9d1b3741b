// The alpha test in a shader: framework/shadow/alpha.h's rule on the GPU scene's alpha data
// (alpha_interface.h). The including shader declares, before including this file:
//   AlphaMaterial alphaMaterials[] (per scene material), uint alphaTexels[] (packed bytes) and,
//   unless ALPHA_UV_ONLY is defined, AlphaVertex alphaVertices[] (per vertex).
#include "framework/render/alpha_interface.h"
#include "framework/shadow/alpha.h"

float alphaTexel(AlphaMaterial m, int x, int y) {
    uint byteIndex = 4u * m.texelWord + uint(y) * m.width + uint(x);
    return float((alphaTexels[byteIndex >> 2u] >> (8u * (byteIndex & 3u))) & 255u);
}

// Is material `material` opaque at texture coordinate uv?
bool alphaOpaqueUv(uint material, vec2 uv) {
    AlphaMaterial m = alphaMaterials[material];
    float alpha = m.baseAlpha;
    if (m.textured != 0u) {
        vec2 weight;
        ivec4 c = alphaBilinearTexels(uv, int(m.width), int(m.height), m.wrapU, m.wrapV, weight);
        alpha *= alphaBilinear(alphaTexel(m, c.x, c.y), alphaTexel(m, c.z, c.y),
                               alphaTexel(m, c.x, c.w), alphaTexel(m, c.z, c.w), weight);
    }
    return alphaOpaque(alpha, m.cutoff);
}

#ifndef ALPHA_UV_ONLY
// Is the point with barycentrics `bary` on the triangle with global vertex indices v opaque?
bool alphaOpaqueAt(uvec3 v, vec3 bary) {
    vec2 uv = bary.x * alphaVertices[v.x].uv + bary.y * alphaVertices[v.y].uv +
              bary.z * alphaVertices[v.z].uv;
    return alphaOpaqueUv(alphaVertices[v.x].material, uv);
}
#endif
