#version 450
#extension GL_GOOGLE_include_directive : require
// G-buffer vertex stage: camera-relative positions (see frame_view.h).
#include "gbuffer_common.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec3 outRelative;
layout(location = 1) out vec3 outNormal;

void main() {
    vec3 p = inPosition + pc.sceneOffset.xyz;
    outRelative = p;
    outNormal = inNormal;
    gl_Position = pc.viewProj * vec4(p, 1.0);
}
