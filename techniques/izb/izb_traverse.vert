#version 450
#extension GL_GOOGLE_include_directive : require
#include "izb_common.glsl"
layout(location = 0) in vec3 inPosition;
layout(location = 0) out vec3 outRelative;
layout(location = 1) flat out uint outLayer;
void main() {
    outRelative = inPosition + pc.sceneOffset.xyz;  // camera-relative, as the G-buffer
    gl_Position = vec4(0.0);                         // placed by the geometry stage
    // One instance per layer (grid): the draws of all layers are one instanced draw.
    outLayer = uint(gl_InstanceIndex);
}
