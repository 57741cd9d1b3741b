#version 450
#extension GL_GOOGLE_include_directive : require
// Page marking: every G-buffer sample that may be lit asks for the pages its filter taps read,
// at the level its footprint chooses (vsm_common.glsl) for each step of the pool fit (request
// bit s: asked at step s; VSM_FIT_STEPS), and for the same at the coarsest level (every bit),
// the fallback when the pool cannot hold a finer page. The steps' levels are at most three
// (1.5 levels apart), so a sample marks each of its levels once, with the steps' bits together.
#define VSM_LEVELS_BINDING 0
#include "techniques/vsm/vsm_common.glsl"
#include "framework/render/light_xform.glsl"
#include "framework/shadow/sampling.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) buffer Request { uint request[]; };
layout(std430, set = 0, binding = 4) readonly buffer Light { LightXform xform; };

void markPages(uint k, vec2 t, uint bits) {
    ivec2 lo, hi;
    vsmTapPages(t, lo, hi);
    ivec2 w = levels[k].window.xy;
    for (int y = lo.y; y <= hi.y; ++y) {
        for (int x = lo.x; x <= hi.x; ++x) {
            uint slot = vsmSlot(k, w + ivec2(x, y));
            // Neighbouring samples ask for the same pages: a read skips most of the atomics.
            if ((request[slot] & bits) != bits) atomicOr(request[slot], bits);
        }
    }
}

// The first level from k on that holds the lookup point of p (inside its window, before the far
// plane), or vsmLevelCount(); its texel coordinates in t.
uint servingLevel(uint k, vec3 p, vec3 ng, out vec2 t) {
    for (; k < vsmLevelCount(); ++k) {
        vec3 c = vsmLevelTexel(k, vsmLookupPoint(k, p, ng));
        t = c.xy;
        if (vsmInsideWindow(c.xy) && c.z <= 1.0) return k;
    }
    return k;
}

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.x || px.y >= pc.size.y) return;
    vec4 p = texelFetch(gPosition, ivec2(px), 0);
    if (!(p.w > 0.0)) return;
    vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
    bool spot = xform.light.w > 0.5;
    vec3 toLight = toLightFrom(xform, p.xyz);
    if (!mayBeLit(ng, toLight, spot, xform.spot.xyz, xform.spot.w)) return;
    uint last = vsmLevelCount() - 1u;
    float tilt = vsmTilt(ng, toLight, p.xyz);
    uint marked = vsmLevelCount(), bits = 0u;
    vec2 t = vec2(0.0), markedAt = vec2(0.0);
    bool any = false;
    for (uint s = 0u; s <= pc.fit.x; ++s) {
        uint k = servingLevel(vsmLevelFor(p.w, p.xyz, tilt, s), p.xyz, ng, t);
        if (k != marked) {
            if (bits != 0u && marked < vsmLevelCount()) markPages(marked, markedAt, bits);
            marked = k;
            markedAt = t;
            bits = 0u;
        }
        bits |= 1u << s;
        any = any || k < vsmLevelCount();
    }
    if (marked < vsmLevelCount()) markPages(marked, markedAt, bits);
    if (any) {
        vec3 f = vsmLevelTexel(last, vsmLookupPoint(last, p.xyz, ng));
        if (vsmInsideWindow(f.xy)) markPages(last, f.xy, (1u << VSM_FIT_STEPS) - 1u);
    }
}
