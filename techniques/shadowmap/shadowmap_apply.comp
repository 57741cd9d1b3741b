#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// Per pixel: the G-buffer sample's light-space position (moved along its normal by the normal
// offset, scaled by the world size of a texel), the receiver plane's depth slope (receiver-plane
// depth bias), and the lit fraction from the chosen filter (shadow_filter.glsl). Samples that
// face away from the light or lie outside a spot cone are shadowed by sampling.h's rule, as the
// reference does.
#include "framework/render/light_xform.glsl"
#include "framework/shadow/sampling.h"
#include "techniques/shadowmap/shadow_filter.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 0) readonly buffer Xform { LightXform xform; };
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(set = 0, binding = 3) uniform sampler2D depthMap;         // nearest
layout(set = 0, binding = 4) uniform sampler2DShadow depthCompare;  // the same map, compare
layout(set = 0, binding = 5) uniform sampler2D moments;          // EVSM, MSM (else the depth map)
layout(set = 0, binding = 6, r16f) uniform writeonly image2D visibility;

// One pipeline per filter: SM_APPLY_FILTER is defined by CMake (shadowlab_add_shader_variants).
#ifndef SM_APPLY_FILTER
#error "compile with -DSM_APPLY_FILTER=<filter>"
#endif

#include "techniques/shadowmap/map_interface.h"
layout(push_constant) uniform Push {
    SM_APPLY_PUSH_MEMBERS
} pc;

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.x || px.y >= pc.size.y) return;
    vec4 p = texelFetch(gPosition, ivec2(px), 0);
    float lit = 1.0;
    if (p.w > 0.0) {
        vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
        vec3 toLight = toLightFrom(xform, p.xyz);
        bool spot = xform.light.w > 0.5;
        if (!mayBeLit(ng, toLight, spot, xform.spot.xyz, xform.spot.w)) {
            lit = 0.0;
        } else {
            int res = int(pc.size.z);
            float texel = smWorldTexel(xform.viewProj, res, p.xyz);
            vec3 q = p.xyz + ng * (pc.params.x * texel);
            vec3 c = smLightTexel(xform.viewProj, res, q);
            vec2 uv = c.xy / float(res);
            float z = c.z;
            vec2 grad = pc.params.z > 0.5 ? smPlaneSlope(xform.viewProj, res, q, ng, texel)
                                          : vec2(0.0);
            if (z > 1.0) {
                lit = 1.0;  // beyond the far plane: nothing behind it can be in front
            } else {
#if SM_APPLY_FILTER == SM_FILTER_HARD
                lit = smHard(depthMap, uv, z, grad, res);
#elif SM_APPLY_FILTER == SM_FILTER_PCF2X2
                lit = smPcf2x2(depthCompare, uv, z);
#elif SM_APPLY_FILTER == SM_FILTER_PCF
                lit = smPcf(depthMap, uv, z, grad, res, int(pc.params.y));
#elif SM_APPLY_FILTER == SM_FILTER_POISSON
                lit = smPoisson(depthMap, uv, z, grad, res, pc.params.y, smRotation(px));
#elif SM_APPLY_FILTER == SM_FILTER_EVSM
                lit = smEvsm(textureLod(moments, uv, 0.0), z, pc.evsm.xy, pc.params.w);
#else
                lit = smMsm(textureLod(moments, uv, 0.0), z, pc.evsm.z, pc.params.w);
#endif
            }
        }
    }
    imageStore(visibility, ivec2(px), vec4(lit));
}
