#version 450
#extension GL_GOOGLE_include_directive : require
// G-buffer fragment stage. The geometric normal is computed exactly from the triangle's three
// vertices (fetched by gl_PrimitiveID), not from screen-space derivatives, because shadow
// techniques build planes and footprints from it. Normals face the viewer (two-sided surfaces).
// Compiled twice: plain, and with ALPHA_TEST for the draws of alpha-tested meshes, which discard
// the fragments alpha.h's rule makes transparent (at the fragment's own point on the triangle),
// and with COLOR_TEXTURE (either way) for scenes with base-colour textures, whose albedo is the
// base-colour factor times the texture at the fragment's point (color_fetch.glsl).
#include "gbuffer_common.glsl"

layout(std430, set = 0, binding = 0) readonly buffer Vertices { float vertexData[]; };
layout(std430, set = 0, binding = 1) readonly buffer Indices { uint indexData[]; };
#ifdef ALPHA_TEST
#include "framework/render/alpha_interface.h"
layout(std430, set = 0, binding = 2) readonly buffer AlphaMaterials {
    AlphaMaterial alphaMaterials[];
};
layout(std430, set = 0, binding = 3) readonly buffer AlphaTexels { uint alphaTexels[]; };
layout(std430, set = 0, binding = 4) readonly buffer AlphaVertices { AlphaVertex alphaVertices[]; };
#include "framework/render/alpha_fetch.glsl"
#endif
#ifdef COLOR_TEXTURE
#include "framework/render/color_interface.h"
layout(std430, set = 0, binding = 5) readonly buffer ColorMaterials {
    ColorMaterial colorMaterials[];
};
layout(std430, set = 0, binding = 6) readonly buffer ColorTexels { uint colorTexels[]; };
layout(std430, set = 0, binding = 7) readonly buffer ColorUvs { vec2 colorUvs[]; };
#include "framework/render/color_fetch.glsl"
#endif

layout(location = 0) in vec3 inRelative;
layout(location = 1) in vec3 inNormal;

layout(location = 0) out vec4 outPosition;   // xyz camera-relative, w linear view depth (0 = empty)
layout(location = 1) out vec4 outNormal;     // xyz shading normal
layout(location = 2) out vec4 outGeoNormal;  // xyz geometric normal
layout(location = 3) out vec4 outAlbedo;

uint vertexOf(uint k) {
    return uint(int(indexData[pc.firstIndex + 3u * uint(gl_PrimitiveID) + k]) + pc.vertexOffset);
}

vec3 fetch(uint v) { return vec3(vertexData[6u * v], vertexData[6u * v + 1u], vertexData[6u * v + 2u]); }

void main() {
    uvec3 v = uvec3(vertexOf(0u), vertexOf(1u), vertexOf(2u));
    vec3 a = fetch(v.x), b = fetch(v.y), c = fetch(v.z);
#if defined(ALPHA_TEST) || defined(COLOR_TEXTURE)
    // The fragment's point in the scene's local coordinates, where the vertices are.
    vec3 bary = alphaBarycentrics(inRelative - pc.sceneOffset.xyz, a, b, c);
#endif
#ifdef ALPHA_TEST
    if (!alphaOpaqueAt(v, bary)) discard;
#endif
    // Local coordinates: edges are formed before the camera offset is added, so they keep
    // full precision far from the camera.
    vec3 ng = normalize(cross(b - a, c - a));
    if (dot(ng, inRelative) > 0.0) ng = -ng;
    vec3 n = normalize(inNormal);
    if (any(isnan(n))) n = ng;
    if (dot(n, ng) < 0.0) n = -n;
    outPosition = vec4(inRelative, dot(inRelative, pc.forward.xyz));
    outNormal = vec4(n, 0.0);
    outGeoNormal = vec4(ng, 0.0);
#ifdef COLOR_TEXTURE
    outAlbedo = vec4(pc.baseColor.rgb * baseColorTextureAt(pc.material, v, bary), 1.0);
#else
    outAlbedo = vec4(pc.baseColor.rgb, 1.0);
#endif
}
