#version 450
#extension GL_GOOGLE_include_directive : require
// Traversal at 32 spp (exact coverage): each node is a pixel with samples in this texel; every sample of
// its footprint not yet shadowed is tested against the triangle's shadow volume at its
// shadow-ray origin, and the new bits are OR-ed into the pixel's mask (an atomic only when the
// mask changes). A node whose pixel's mask is full is unlinked (early-out).
#include "izb_common.glsl"

layout(early_fragment_tests) in;

layout(std430, set = 0, binding = 0) readonly buffer Xform { LightXform xform; };
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(std430, set = 0, binding = 2) buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 3) buffer Nodes { uvec2 nodes[]; };  // pixel, next
layout(std430, set = 0, binding = 4) buffer Masks { uint masks[]; };
layout(set = 0, binding = 5) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 6) buffer Counters { IzbCounters counters; };

layout(location = 0) flat in vec3 inV0;
layout(location = 1) flat in vec3 inV1;
layout(location = 2) flat in vec3 inV2;

#include "izb_footprint.glsl"
#include "izb_traverse_common.glsl"

void main() {
    ShadowVolume sv;
    if (!makeShadowVolume(sv)) return;
    uint texel;
    if (!traversalTexel(texel)) return;
    uint width = pc.size.y;
    bool earlyOut = (pc.size.w & IZB_FLAG_EARLY_OUT) != 0u;
    uint tests = 0u, unlinked = 0u;
    uint prev = IZB_EMPTY;
    uint cur = head[texel];
    while (cur != IZB_EMPTY) {
        uvec2 node = nodes[cur - 1u];
        uint pixel = node.x, nxt = node.y;
        uint word = masks[pixel];
        if (word != IZB_FULL_MASK) {
            uvec2 px = uvec2(pixel % width, pixel / width);
            vec3 p = texelFetch(gPosition, ivec2(px), 0).xyz;
            vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
            IzbFootprint f = izbFootprint(px, p, ng);
            uint hit = 0u;
            for (int k = 0; k < 32; ++k) {
                if ((word & (1u << uint(k))) != 0u) continue;
                ++tests;
                if (inShadowVolume(sv, izbSampleOrigin(f, k))) hit |= 1u << uint(k);
            }
            if (hit != 0u) word = atomicOr(masks[pixel], hit) | hit;
        }
        if (word == IZB_FULL_MASK && earlyOut) {
            // Unlink: races only ever skip nodes of full pixels (see izb_traverse.frag).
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
