#version 450
#extension GL_GOOGLE_include_directive : require
// Light-space depth raster (shadow map): positions only. The pipeline has no fragment stage, so
// the rasteriser writes the interpolated clip depth directly.

#include "framework/render/render_interface.h"
layout(push_constant) uniform Push {
    LIGHT_DEPTH_PUSH_MEMBERS
} pc;

layout(location = 0) in vec3 inPosition;

void main() {
    gl_Position = pc.viewProj * vec4(inPosition + pc.sceneOffset.xyz, 1.0);
}
