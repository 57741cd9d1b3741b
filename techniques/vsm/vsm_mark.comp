#version 450
#extension GL_GOOGLE_include_directive : require
// Page marking: every G-buffer sample that may be lit asks for the pages its filter taps read,
// at the level its footprint chooses (vsm_common.glsl), and for the same at the coarsest level,
// the fallback when the pool cannot hold a finer page. A store of 1: every asker writes the
// same value, so no atomics.
#define VSM_LEVELS_BINDING 0
#include "techniques/vsm/vsm_common.glsl"
#include "framework/render/light_xform.glsl"
#include "framework/shadow/sampling.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) buffer Request { uint request[]; };
layout(std430, set = 0, binding = 4) readonly buffer Light { LightXform xform; };

void markPages(uint k, vec2 t) {
    ivec2 lo, hi;
    vsmTapPages(t, lo, hi);
    ivec2 w = levels[k].window.xy;
    for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) request[vsmSlot(k, w + ivec2(x, y))] = 1u;
}

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.x || px.y >= pc.size.y) return;
    vec4 p = texelFetch(gPosition, ivec2(px), 0);
    if (!(p.w > 0.0)) return;
    vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
    bool spot = xform.light.w > 0.5;
    if (!mayBeLit(ng, toLightFrom(xform, p.xyz), spot, xform.spot.xyz, xform.spot.w)) return;
    uint last = vsmLevelCount() - 1u;
    for (uint k = vsmLevelFor(p.w, p.xyz, vsmTilt(ng, toLightFrom(xform, p.xyz), p.xyz)); k <= last; ++k) {
        vec3 t = vsmLevelTexel(k, vsmLookupPoint(k, p.xyz, ng));
        if (!vsmInsideWindow(t.xy) || t.z > 1.0) continue;
        markPages(k, t.xy);
        if (k < last) {
            vec3 f = vsmLevelTexel(last, vsmLookupPoint(last, p.xyz, ng));
            if (vsmInsideWindow(f.xy)) markPages(last, f.xy);
        }
        break;
    }
}
