#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// The depth map's texels as moments, blurred afterwards by moments_blur.comp, so that the
// filter is a single bilinear lookup per pixel. SM_MOMENTS (CMake variants): 0 EVSM, the
// exponentially warped moments (e+, e+^2, e-, e-^2) in RGBA32F; 1 MSM, the four power moments
// in msm.h's optimised quantisation, stored in RGBA16_UNORM (64 bits per texel).
#include "techniques/shadowmap/shadow_filter.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D depthMap;
#if SM_MOMENTS == 1
layout(set = 0, binding = 1, rgba16) uniform writeonly image2D moments;
#else
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D moments;
#endif

#include "techniques/shadowmap/map_interface.h"
layout(push_constant) uniform Push {
    SM_MOMENTS_PUSH_MEMBERS
} pc;

void main() {
    uvec2 t = gl_GlobalInvocationID.xy;
    if (t.x >= pc.size.x || t.y >= pc.size.x) return;
    float z = texelFetch(depthMap, ivec2(t), 0).r;
#if SM_MOMENTS == 1
    imageStore(moments, ivec2(t), msmQuantise(z));
#else
    vec2 w = smEvsmWarp(z, pc.evsm.xy);
    imageStore(moments, ivec2(t), vec4(w.x, w.x * w.x, w.y, w.y * w.y));
#endif
}
