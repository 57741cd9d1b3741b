#version 450
// Light-space depth raster (shadow map): positions only. The pipeline has no fragment stage, so
// the rasteriser writes the interpolated clip depth directly.

layout(push_constant) uniform Push {  // mirrors LightDepthPush in light_depth_pass.cpp
    mat4 viewProj;     // camera-relative world -> light clip space
    vec4 sceneOffset;  // scene-local -> camera-relative, formed in double on the CPU
} pc;

layout(location = 0) in vec3 inPosition;

void main() {
    gl_Position = pc.viewProj * vec4(inPosition + pc.sceneOffset.xyz, 1.0);
}
