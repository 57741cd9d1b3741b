#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// Per pixel: the sample's level (vsm_common.glsl, as vsm_mark.comp chose it), its lookup point
// and the shared filter (shadow_filter.glsl) over the virtual map, whose texel fetch goes
// through the page table into the pool atlas, so taps cross page borders. A level whose pages
// the taps need are not all resident (the pool was full) gives way to the next coarser one; a
// sample no level serves is lit and counted (state.unresolved). The facing rule as
// shadowmap_apply.comp applies it.
#define VSM_LEVELS_BINDING 0
#include "techniques/vsm/vsm_common.glsl"
#include "framework/render/light_xform.glsl"
#include "framework/shadow/sampling.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 4) readonly buffer Light { LightXform xform; };
layout(std430, set = 0, binding = 5) readonly buffer Table { uvec4 table[]; };
layout(std430, set = 0, binding = 6) buffer State {
    VSM_STATE_MEMBERS
} state;
layout(set = 0, binding = 14) uniform sampler2D pool;  // the atlas, nearest
layout(set = 0, binding = 15, r16f) uniform writeonly image2D visibility;

// The level the filter reads, and the atlas texel origins of the (at most 2 x 2) pages its
// taps reach, found by vsmResident: each tap then costs one texel fetch, not a page-table
// lookup too (the apply pass took 80 ms at 960x540 with a lookup per tap of a 3x3 PCF).
uint gLevel = 0u;
ivec2 gFirstPage = ivec2(0);
ivec2 gTile[4];

float vsmFetch(ivec2 t) {
    int page = int(pc.size.w);
    ivec2 d = t / page - gFirstPage;  // 0 or 1 per axis: the taps reach less than a page
    return texelFetch(pool, gTile[d.y * 2 + d.x] + t % page, 0).r;
}
#define SM_MAP sampler2D
#define SM_FETCH(map, t) vsmFetch(t)
#define SM_COMPARE_MAP sampler2DShadow
#define SM_COMPARE(map, uv, z) 1.0
#include "techniques/shadowmap/shadow_filter.glsl"

#ifndef VSM_APPLY_FILTER
#error "compile with -DVSM_APPLY_FILTER=<SM_FILTER_*>"
#endif

// Are all pages the taps around t read resident in level k? Keeps their atlas origins.
bool vsmResident(uint k, vec2 t) {
    ivec2 lo, hi;
    vsmTapPages(t, lo, hi);
    ivec2 w = levels[k].window.xy;
    for (int y = lo.y; y <= hi.y; ++y) {
        for (int x = lo.x; x <= hi.x; ++x) {
            uvec4 e = table[vsmSlot(k, w + ivec2(x, y))];
            if (e.x == 0u || ivec2(e.yz) != w + ivec2(x, y)) return false;
            uint phys = e.x - 1u;
            gTile[(y - lo.y) * 2 + (x - lo.x)] =
                ivec2(phys % pc.pages.w, phys / pc.pages.w) * int(pc.size.w);
        }
    }
    gFirstPage = lo;
    return true;
}

float vsmLit(uvec2 px, vec3 p, vec3 ng, float viewDepth) {
    int res = int(pc.size.z);
    for (uint k = vsmLevelFor(viewDepth, p, vsmTilt(ng, toLightFrom(xform, p), p), state.fitStep); k < vsmLevelCount(); ++k) {
        vec3 q = vsmLookupPoint(k, p, ng);
        vec3 c = vsmLevelTexel(k, q);
        if (!vsmInsideWindow(c.xy)) continue;
        if (c.z > 1.0) return 1.0;  // beyond the far plane: nothing behind it can be in front
        if (!vsmResident(k, c.xy)) continue;
        gLevel = k;
        vec2 uv = c.xy / float(res);
        // Receiver-plane depth bias (sceneOffset.w = 1), with the level's texel as the step.
        vec2 grad = pc.sceneOffset.w > 0.5
                        ? smPlaneSlope(levels[k].viewProj, res, q, ng, vsmWorldTexel(k, q))
                        : vec2(0.0);
#if VSM_APPLY_FILTER == SM_FILTER_HARD
        return smHard(pool, uv, c.z, grad, res);
#elif VSM_APPLY_FILTER == SM_FILTER_PCF
        return smPcf(pool, uv, c.z, grad, res, int(pc.params.y));
#else
        return smPoisson(pool, uv, c.z, grad, res, pc.params.y, smRotation(px));
#endif
    }
    atomicAdd(state.unresolved, 1u);
    return 1.0;
}

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.x || px.y >= pc.size.y) return;
    vec4 p = texelFetch(gPosition, ivec2(px), 0);
    float lit = 1.0;
    if (p.w > 0.0) {
        vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
        bool spot = xform.light.w > 0.5;
        if (!mayBeLit(ng, toLightFrom(xform, p.xyz), spot, xform.spot.xyz, xform.spot.w))
            lit = 0.0;
        else
            lit = vsmLit(px, p.xyz, ng, p.w);
    }
    imageStore(visibility, ivec2(px), vec4(lit));
}
