#version 450
#extension GL_GOOGLE_include_directive : require
// Light-space depth raster with the transform read from a LightXform buffer (fitted on the GPU
// the same frame), one transform per layer of the map (cascades): otherwise light_depth.vert.
#include "framework/render/light_xform.glsl"

layout(std430, set = 0, binding = 0) readonly buffer Xforms { LightXform xforms[]; };
layout(push_constant) uniform Push {  // mirrors LightDepthPush in light_depth_pass.cpp
    mat4 unused;       // the push-constant transform of light_depth.vert, not read here
    vec4 sceneOffset;  // scene-local -> camera-relative, formed in double on the CPU
    uint layer;        // the layer being rendered: its transform
} pc;

layout(location = 0) in vec3 inPosition;

void main() {
    gl_Position = xforms[pc.layer].viewProj * vec4(inPosition + pc.sceneOffset.xyz, 1.0);
}
