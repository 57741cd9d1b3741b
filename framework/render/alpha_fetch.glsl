// The alpha test in a shader: framework/shadow/alpha.h's rule on the GPU scene's alpha data
// (alpha_interface.h). The including shader declares, before including this file:
//   AlphaMaterial alphaMaterials[]  (per scene material), uint alphaTexels[] (packed bytes),
//   float alphaUvs[] (two per vertex), uint indexData[] (the scene's indices).
#include "framework/render/alpha_interface.h"
#include "framework/shadow/alpha.h"

float alphaTexel(AlphaMaterial m, int x, int y) {
    uint byteIndex = 4u * m.texelWord + uint(y) * m.width + uint(x);
    return float((alphaTexels[byteIndex >> 2u] >> (8u * (byteIndex & 3u))) & 255u);
}

vec2 alphaUv(uint vertex) { return vec2(alphaUvs[2u * vertex], alphaUvs[2u * vertex + 1u]); }

// Is the point with barycentrics `bary` on the triangle with global vertex indices v opaque?
bool alphaOpaqueAt(uint material, uvec3 v, vec3 bary) {
    AlphaMaterial m = alphaMaterials[material];
    float alpha = m.baseAlpha;
    if (m.textured != 0u) {
        vec2 uv = bary.x * alphaUv(v.x) + bary.y * alphaUv(v.y) + bary.z * alphaUv(v.z);
        vec2 weight;
        ivec4 c = alphaBilinearTexels(uv, int(m.width), int(m.height), m.wrapU, m.wrapV, weight);
        alpha *= alphaBilinear(alphaTexel(m, c.x, c.y), alphaTexel(m, c.z, c.y),
                               alphaTexel(m, c.x, c.w), alphaTexel(m, c.z, c.w), weight);
    }
    return alphaOpaque(alpha, m.cutoff);
}
