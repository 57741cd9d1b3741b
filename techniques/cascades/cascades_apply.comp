#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// Per pixel: its cascade (by view depth), the lit fraction from that cascade's layer with the
// shadow-map filters (shadow_filter.glsl on an array map), blended with the next cascade over
// the last `blend band` of the cascade so the switch leaves no seam. Normal offset and
// receiver-plane bias as techniques/shadowmap, per cascade (each has its own texel size).
// Samples that face away from the light are shadowed by sampling.h's rule.
#include "framework/render/cascade_set.glsl"
#include "framework/shadow/sampling.h"

int smLayer = 0;
#define SM_MAP sampler2DArray
#define SM_FETCH(map, t) texelFetch(map, ivec3(t, smLayer), 0).r
#define SM_COMPARE_MAP sampler2DArrayShadow
#define SM_COMPARE(map, uv, z) texture(map, vec4(uv, float(smLayer), z))
#include "techniques/shadowmap/shadow_filter.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 0) readonly buffer Set { CascadeSet set; };
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(set = 0, binding = 3) uniform sampler2DArray maps;              // nearest
layout(set = 0, binding = 4) uniform sampler2DArrayShadow mapsCompare;  // the same, compare
layout(set = 0, binding = 5, r16f) uniform writeonly image2D visibility;
layout(set = 0, binding = 6, r32f) uniform writeonly image2D cascadeIndex;
layout(set = 0, binding = 7) uniform sampler2DArray moments;  // EVSM, MSM (else the maps)

// One pipeline per filter: SM_APPLY_FILTER is defined by CMake (shadowlab_add_shader_variants).
#ifndef SM_APPLY_FILTER
#error "compile with -DSM_APPLY_FILTER=<filter>"
#endif

#include "techniques/shadowmap/map_interface.h"
layout(push_constant) uniform Push {
    SM_APPLY_PUSH_MEMBERS
} pc;

bool insideMap(int c, vec3 p) {
    vec4 h = set.xforms[c].viewProj * vec4(p, 1.0);
    vec3 ndc = h.xyz / h.w;
    return all(lessThanEqual(abs(ndc.xy), vec2(1.0))) && ndc.z <= 1.0;
}

float litIn(int c, vec3 p, vec3 ng, uvec2 px) {
    smLayer = c;
    int res = int(pc.size.z);
    mat4 m = set.xforms[c].viewProj;
    float texel = smWorldTexel(m, res, p);
    vec3 q = p + ng * (pc.params.x * texel);
    vec3 t = smLightTexel(m, res, q);
    vec2 uv = t.xy / float(res);
    float z = t.z;
    if (z > 1.0) return 1.0;
    vec2 grad = pc.params.z > 0.5 ? smPlaneSlope(m, res, q, ng, texel) : vec2(0.0);
#if SM_APPLY_FILTER == SM_FILTER_HARD
    return smHard(maps, uv, z, grad, res);
#elif SM_APPLY_FILTER == SM_FILTER_PCF2X2
    return smPcf2x2(mapsCompare, uv, z);
#elif SM_APPLY_FILTER == SM_FILTER_PCF
    return smPcf(maps, uv, z, grad, res, int(pc.params.y));
#elif SM_APPLY_FILTER == SM_FILTER_POISSON
    return smPoisson(maps, uv, z, grad, res, pc.params.y, smRotation(px));
#elif SM_APPLY_FILTER == SM_FILTER_EVSM
    return smEvsm(textureLod(moments, vec3(uv, float(c)), 0.0), z, pc.evsm.xy, pc.params.w);
#else
    return smMsm(textureLod(moments, vec3(uv, float(c)), 0.0), z, pc.evsm.z, pc.params.w);
#endif
}

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.x || px.y >= pc.size.y) return;
    vec4 p = texelFetch(gPosition, ivec2(px), 0);
    float lit = 1.0, index = -1.0;
    if (p.w > 0.0) {
        vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
        vec3 toLight = toLightFrom(set.xforms[0], p.xyz);
        float d = p.w;  // the G-buffer's view depth, as the partition
        int c = cascadeOf(set, d);
        index = float(c);
        if (!mayBeLit(ng, toLight, false, vec3(0.0), 0.0)) {
            lit = 0.0;
        } else {
            lit = litIn(c, p.xyz, ng, px);
            // The blend band: the last fraction of this cascade fades into the next one, whose
            // map holds these samples (they count for its activity and fit, and the host's
            // slices reach back over the band); blended only where the sample projects inside
            // it, so no map that missed the sample can lend it light.
            float t = blendWeight(set, c, d);
            if (t > 0.0 && insideMap(c + 1, p.xyz)) {
                lit = mix(lit, litIn(c + 1, p.xyz, ng, px), t);
                index = float(c) + t;
            }
        }
    }
    imageStore(visibility, ivec2(px), vec4(lit));
    imageStore(cascadeIndex, ivec2(px), vec4(index));
}
