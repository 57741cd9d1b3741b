#version 450
#extension GL_GOOGLE_include_directive : require
#include "izb_common.glsl"
layout(location = 0) in vec3 inPosition;
layout(location = 0) out vec3 outRelative;
layout(location = 1) flat out uint outLayer;
#ifndef IZB_ALPHA
#define IZB_ALPHA 0
#endif
#if IZB_ALPHA
// izb.alpha = exact: the vertex's UV and material (izb_alpha_geom.glsl).
#include "framework/render/alpha_interface.h"
layout(std430, set = 0, binding = 13) readonly buffer AlphaVertices { AlphaVertex alphaVertices[]; };
layout(location = 2) out vec2 outUv;
layout(location = 3) flat out uint outMaterial;
#endif
void main() {
#if IZB_ALPHA
    outUv = alphaVertices[gl_VertexIndex].uv;  // gl_VertexIndex includes the draw's vertexOffset
    outMaterial = alphaVertices[gl_VertexIndex].material;
#endif
    outRelative = inPosition + pc.sceneOffset.xyz;  // camera-relative, as the G-buffer
    gl_Position = vec4(0.0);                         // placed by the geometry stage
    // One instance per layer (grid): the draws of all layers are one instanced draw.
    outLayer = uint(gl_InstanceIndex);
}
