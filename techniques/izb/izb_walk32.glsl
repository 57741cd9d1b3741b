// Traversal at 32 spp (exact coverage; included like izb_walk_linked.glsl, by shaders that
// enable GL_EXT_control_flow_attributes): each node is a pixel with samples in this texel; every sample of
// its footprint not yet shadowed is tested against the triangle's shadow volume at its
// shadow-ray origin, and the new bits are OR-ed into the pixel's mask (an atomic only when the
// mask changes). A node whose pixel's mask is full is unlinked (early-out).
#include "izb_common.glsl"

// One pipeline per coverage mode (IZB_LUT 0 or 1, defined by CMake): lavapipe's
// per-invocation cost grows with the shader's size even where a branch skips the code.
#ifndef IZB_LUT
#error "compile with -DIZB_LUT=0 or 1"
#endif

layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(std430, set = 0, binding = 2) buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 3) buffer Nodes { uvec2 nodes[]; };  // pixel, next
layout(std430, set = 0, binding = 4) buffer Masks { uint masks[]; };
layout(set = 0, binding = 5) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 6) buffer Counters { IzbCounters counters; };
layout(std430, set = 0, binding = 7) readonly buffer Lut { uint lut[]; };  // izb_coverage_lut.h

#include "izb_traverse_inputs.glsl"

#include "izb_layers.glsl"

// izb.work (IZB_WORK=1): the warp model's counts (izb_work.glsl).
#ifndef IZB_WORK
#define IZB_WORK 0
#endif
#if IZB_WORK
#define IZB_WORK_BINDING 8
#define IZB_WORK_FRAGMENT
#include "izb_work.glsl"
layout(location = 4) flat in uint inTriangle;  // izbWorkTriangle's number
layout(std430, set = 0, binding = 10) readonly buffer Lengths { uint listLength[]; };  // as built
#endif

#include "izb_footprint.glsl"
#include "izb_traverse_common.glsl"
#define IZB_ALPHA_FOOTPRINT
#include "izb_alpha.glsl"

// The shadow volume's four planes restricted to the footprint: each an affine function of the
// sample coordinates (u, v), as (value at (0, 0), d/du, d/dv). Inside the three edge planes:
// all >= 0; behind the triangle: plane < 0 (inShadowVolume's rules, evaluated per sample with
// two multiply-adds instead of a 3D point and four dot products).
struct FootprintLines {
    vec3 e0, e1, e2, plane;
};

vec3 line(vec3 normal, float offset, vec3 base, IzbFootprint f) {
    return vec3(dot(normal, base) - offset, dot(normal, f.axisU), dot(normal, f.axisV));
}

FootprintLines footprintLines(ShadowVolume sv, IzbFootprint f) {
    vec3 base = f.origin + f.geoNormal * f.epsilon;  // shadowRayOrigin of (u, v) = (0, 0)
    float o = sv.orient;
    FootprintLines l;
    if (sv.isSpot) {
        vec3 lp = xform.light.xyz;
        l.e0 = -o * line(sv.e0, dot(sv.e0, lp), base, f);
        l.e1 = -o * line(sv.e1, dot(sv.e1, lp), base, f);
        l.e2 = -o * line(sv.e2, dot(sv.e2, lp), base, f);
    } else {
        l.e0 = o * line(sv.e0, dot(sv.e0, inV0), base, f);
        l.e1 = o * line(sv.e1, dot(sv.e1, inV1), base, f);
        l.e2 = o * line(sv.e2, dot(sv.e2, inV2), base, f);
    }
    // The triangle's plane is tested where the rays start (sampling.h's footprintRayStart):
    // the edge planes contain the rays, so only this line moves. Directional: every origin
    // moves by rayStart towards the light; spot: a fixed fraction of the way to it, which keeps
    // the start points affine in (u, v) (their axes shrink by 1 - s).
    if (sv.isSpot) {
        vec3 lp = xform.light.xyz;
        float s = f.rayStart;
        vec3 n = sv.n;
        l.plane = o * vec3(dot(n, mix(base, lp, s)) - dot(n, inV0), (1.0 - s) * dot(n, f.axisU),
                           (1.0 - s) * dot(n, f.axisV));
    } else {
        l.plane = o * line(sv.n, dot(sv.n, inV0), base + f.rayStart * toLightFrom(xform, base), f);
    }
    return l;
}

// izb_coverage_lut.cpp's lutCoverage: the samples with a + b u + c v >= 0, from the table.
const float kLutMaxDistance = 0.70710678;
const float kTwoPi = 6.28318531;

uint lutCoverage(vec3 l) {
    float len = length(l.yz);
    if (!(len > 0.0)) return l.x >= 0.0 ? IZB_FULL_MASK : 0u;
    float dist = (l.x + 0.5 * l.y + 0.5 * l.z) / len;
    if (dist >= kLutMaxDistance) return IZB_FULL_MASK;
    if (dist < -kLutMaxDistance) return 0u;
    float theta = atan(l.z, l.y);
    if (theta < 0.0) theta += kTwoPi;
    int ai = min(int(theta / kTwoPi * 32.0), 31);
    int di = clamp(int((dist / kLutMaxDistance * 0.5 + 0.5) * 32.0), 0, 31);
    return lut[ai * 32 + di];
}

// (min, max) of the line's value over the unit square.
vec2 lineRange(vec3 l) {
    return vec2(l.x + min(l.y, 0.0) + min(l.z, 0.0), l.x + max(l.y, 0.0) + max(l.z, 0.0));
}

bool inside(FootprintLines l, vec2 s) {
    vec3 us = vec3(1.0, s);
    return dot(l.e0, us) >= 0.0 && dot(l.e1, us) >= 0.0 && dot(l.e2, us) >= 0.0 &&
           dot(l.plane, us) < 0.0;
}

// Walks light texel t's list against the triangle (inV0..inV2 in layer inLayer, whose
// shadow volume sv is) : the traversal's work for one (triangle, texel) pair, the same code in
// the raster path's fragment stage and the compute path (izb_traverse.comp).
void izbWalk(ShadowVolume sv, uvec2 t) {
    uint texel;
    if (!traversalTexel(t, texel)) return;
#if IZB_ALPHA == 2
    // izb.alpha = fragment: the whole texel is a hole
    if (!izbAlphaFragmentOpaque(vec2(t) + 0.5)) return;
#endif
#if IZB_WORK
    izbWorkFragment(t, inLayer, listLength[texel], inTriangle);
#endif
    uint width = pc.size.y;
    bool earlyOut = (pc.size.w & IZB_FLAG_EARLY_OUT) != 0u;
    uint tests = 0u, unlinked = 0u;
    uint prev = IZB_EMPTY;
    uint cur = head[texel];
    while (cur != IZB_EMPTY) {
        uvec2 node = nodes[cur - 1u];
        uint pixel = node.x, nxt = node.y;
        uint word = masks[2u * pixel];  // the crease levels beside it: the same cache line
        if (word != IZB_FULL_MASK) {
            uvec2 px = uvec2(pixel % width, pixel / width);
            vec3 p = texelFetch(gPosition, ivec2(px), 0).xyz;
            vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
            IzbFootprint f = izbFootprint(px, p, ng, masks[2u * pixel + 1u]);
            FootprintLines lines = footprintLines(sv, f);
            uint hit = 0u;
            // Affine over the footprint's unit square, so each line's extremes are at corners:
            // a line negative at every corner (or the plane non-negative) rejects every
            // sample, the opposite accepts every sample, with no per-sample test.
            vec2 r0 = lineRange(lines.e0), r1 = lineRange(lines.e1), r2 = lineRange(lines.e2);
            vec2 rp = lineRange(lines.plane);
            bool none = r0.y < 0.0 || r1.y < 0.0 || r2.y < 0.0 || rp.x >= 0.0;
            bool every = r0.x >= 0.0 && r1.x >= 0.0 && r2.x >= 0.0 && rp.y < 0.0;
            if (none) {
                ++tests;
            } else if (every) {
                hit = ~word;
                ++tests;
            } else {
#if IZB_LUT
                // "Behind the triangle" is plane < 0: the table takes the negated line.
                hit = lutCoverage(lines.e0) & lutCoverage(lines.e1) & lutCoverage(lines.e2) &
                      lutCoverage(-lines.plane) & ~word;
                tests += 4u;
#else
                // Unrolled: the sample positions become constants (indexing sampling.h's
                // table with a variable costs a gather per lane on lavapipe).
                [[unroll]] for (int k = 0; k < 32; ++k) {
                    if ((word & (1u << uint(k))) != 0u) continue;
                    ++tests;
                    if (inside(lines, samplePoint(k))) hit |= 1u << uint(k);
                }
#endif
            }
#if IZB_ALPHA == 1
            if (hit != 0u) hit = izbAlphaMask(sv, f, hit);  // alpha where each ray crosses
#endif
            if (hit != 0u) word = atomicOr(masks[2u * pixel], hit) | hit;
        }
        if (word == IZB_FULL_MASK && earlyOut) {
            // Unlink: races only ever skip nodes of full pixels (see izb_walk_linked.glsl).
            if (prev == IZB_EMPTY) head[texel] = nxt;
            else nodes[prev - 1u].y = nxt;
            ++unlinked;
            cur = nxt;
            continue;
        }
        prev = cur;
        cur = nxt;
    }
    countWalk(tests, unlinked);
}
