#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// EVSM: the depth map's texels as exponentially warped moments (e+, e+^2, e-, e-^2), blurred
// afterwards by evsm_blur.comp, so that the filter is a single bilinear lookup per pixel.
#include "techniques/shadowmap/shadow_filter.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D depthMap;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D moments;

#include "techniques/shadowmap/map_interface.h"
layout(push_constant) uniform Push {
    SM_MOMENTS_PUSH_MEMBERS
} pc;

void main() {
    uvec2 t = gl_GlobalInvocationID.xy;
    if (t.x >= pc.size.x || t.y >= pc.size.x) return;
    vec2 w = smEvsmWarp(texelFetch(depthMap, ivec2(t), 0).r, pc.evsm.xy);
    imageStore(moments, ivec2(t), vec4(w.x, w.x * w.x, w.y, w.y * w.y));
}
