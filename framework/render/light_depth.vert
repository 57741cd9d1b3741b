#version 450
#extension GL_GOOGLE_include_directive : require
// Light-space depth raster (shadow map): positions only. The pipeline has no fragment stage, so
// the rasteriser writes the interpolated clip depth directly.

#include "framework/render/render_interface.h"
layout(push_constant) uniform Push {
    LIGHT_DEPTH_PUSH_MEMBERS
} pc;

layout(location = 0) in vec3 inPosition;

#ifdef ALPHA_TEST
// The alpha-tested variant: the vertex's UV and material for light_depth_alpha.frag.
#include "framework/render/alpha_interface.h"
layout(std430, set = 0, binding = 3) readonly buffer AlphaVertices { AlphaVertex alphaVertices[]; };
layout(location = 0) out vec2 outUv;
layout(location = 1) flat out uint outMaterial;
#endif

void main() {
    gl_Position = pc.viewProj * vec4(inPosition + pc.sceneOffset.xyz, 1.0);
#ifdef ALPHA_TEST
    outUv = alphaVertices[gl_VertexIndex].uv;  // gl_VertexIndex includes the draw's vertexOffset
    outMaterial = alphaVertices[gl_VertexIndex].material;
#endif
}
