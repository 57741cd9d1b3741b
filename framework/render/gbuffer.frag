#version 450
#extension GL_GOOGLE_include_directive : require
// G-buffer fragment stage. The geometric normal is computed exactly from the triangle's three
// vertices (fetched by gl_PrimitiveID), not from screen-space derivatives, because shadow
// techniques build planes and footprints from it. Normals face the viewer (two-sided surfaces).
#include "gbuffer_common.glsl"

layout(std430, set = 0, binding = 0) readonly buffer Vertices { float vertexData[]; };
layout(std430, set = 0, binding = 1) readonly buffer Indices { uint indexData[]; };

layout(location = 0) in vec3 inRelative;
layout(location = 1) in vec3 inNormal;

layout(location = 0) out vec4 outPosition;   // xyz camera-relative, w linear view depth (0 = empty)
layout(location = 1) out vec4 outNormal;     // xyz shading normal
layout(location = 2) out vec4 outGeoNormal;  // xyz geometric normal
layout(location = 3) out vec4 outAlbedo;

vec3 fetch(uint k) {
    uint v = uint(int(indexData[pc.firstIndex + 3u * uint(gl_PrimitiveID) + k]) + pc.vertexOffset);
    return vec3(vertexData[6u * v], vertexData[6u * v + 1u], vertexData[6u * v + 2u]);
}

void main() {
    vec3 a = fetch(0u), b = fetch(1u), c = fetch(2u);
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
    outAlbedo = vec4(pc.baseColor.rgb, 1.0);
}
