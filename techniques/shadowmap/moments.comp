#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// The depth map's texels as moments, blurred afterwards by moments_blur.comp, so that the
// filter is a single bilinear lookup per pixel (moment_maps.h). Variants (CMake):
// SM_MOMENTS 0 EVSM, the exponentially warped moments (e+, e+^2, e-, e-^2) in RGBA32F; 1 MSM,
// the four power moments in msm.h's optimised quantisation, in RGBA16_UNORM (64 bits per
// texel). SM_MOMENTS_ARRAY 1: array maps, a layer per z (cascades).
#include "techniques/shadowmap/shadow_filter.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
#if SM_MOMENTS_ARRAY
#define SM_MOMENTS_SOURCE sampler2DArray
#define SM_MOMENTS_TARGET image2DArray
#define SM_MOMENTS_AT(t) ivec3(t, gl_GlobalInvocationID.z)
#else
#define SM_MOMENTS_SOURCE sampler2D
#define SM_MOMENTS_TARGET image2D
#define SM_MOMENTS_AT(t) (t)
#endif
layout(set = 0, binding = 0) uniform SM_MOMENTS_SOURCE depthMap;
#if SM_MOMENTS == 1
layout(set = 0, binding = 1, rgba16) uniform writeonly SM_MOMENTS_TARGET moments;
#else
layout(set = 0, binding = 1, rgba32f) uniform writeonly SM_MOMENTS_TARGET moments;
#endif

#include "techniques/shadowmap/map_interface.h"
layout(push_constant) uniform Push {
    SM_MOMENTS_PUSH_MEMBERS
} pc;

void main() {
    ivec2 t = ivec2(gl_GlobalInvocationID.xy);
    if (t.x >= int(pc.size.x) || t.y >= int(pc.size.x)) return;
    float z = texelFetch(depthMap, SM_MOMENTS_AT(t), 0).r;
#if SM_MOMENTS == 1
    imageStore(moments, SM_MOMENTS_AT(t), msmQuantise(z));
#else
    vec2 w = smEvsmWarp(z, pc.evsm.xy);
    imageStore(moments, SM_MOMENTS_AT(t), vec4(w.x, w.x * w.x, w.y, w.y * w.y));
#endif
}
