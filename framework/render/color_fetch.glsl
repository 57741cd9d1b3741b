// The base-colour texture in a shader: color_interface.h's data, sampled bilinearly between
// texel centres with the material's wrap modes (alpha.h's addressing), in linear light (each
// texel decoded from sRGB before the blend). The including shader declares, before including
// this file: ColorMaterial colorMaterials[], uint colorTexels[], vec2 colorUvs[] (per vertex).
#include "framework/render/color_interface.h"
#include "framework/shadow/alpha.h"

vec3 colorLinear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

vec3 colorTexel(ColorMaterial m, int x, int y) {
    uint word = colorTexels[m.texelWord + uint(y) * m.width + uint(x)];
    return colorLinear(unpackUnorm4x8(word).rgb);
}

// The linear base-colour texture value of `material` at the point with barycentrics `bary` on
// the triangle with global vertex indices v; white for a material without a texture.
vec3 baseColorTextureAt(uint material, uvec3 v, vec3 bary) {
    ColorMaterial m = colorMaterials[material];
    if (m.textured == 0u) return vec3(1.0);
    vec2 uv = bary.x * colorUvs[v.x] + bary.y * colorUvs[v.y] + bary.z * colorUvs[v.z];
    vec2 weight;
    ivec4 c = alphaBilinearTexels(uv, int(m.width), int(m.height), m.wrapU, m.wrapV, weight);
    vec3 top = mix(colorTexel(m, c.x, c.y), colorTexel(m, c.z, c.y), weight.x);
    vec3 bottom = mix(colorTexel(m, c.x, c.w), colorTexel(m, c.z, c.w), weight.x);
    return mix(top, bottom, weight.y);
}
