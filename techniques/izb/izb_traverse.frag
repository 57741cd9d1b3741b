#version 450
#extension GL_GOOGLE_include_directive : require
// Traversal, layout `linked`: the fragment walks its light texel's list and tests each sample
// against the triangle's shadow volume. Early fragment tests are declared so the culling
// prepass really culls (without them lavapipe runs the depth test late and every fragment
// would walk its list).
#include "izb_common.glsl"

layout(early_fragment_tests) in;

layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(std430, set = 0, binding = 2) buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 3) buffer Nodes { uint next[]; };
layout(std430, set = 0, binding = 4) buffer Shadowed { uint shadowed[]; };
layout(set = 0, binding = 5) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 6) buffer Counters { IzbCounters counters; };

layout(location = 0) flat in vec3 inV0;
layout(location = 1) flat in vec3 inV1;
layout(location = 2) flat in vec3 inV2;
layout(location = 3) flat in uint inLayer;  // the grid (layer) the geometry stage routed to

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

#include "izb_traverse_common.glsl"
#include "izb_alpha.glsl"

void main() {
    izbUseLayer(inLayer);
    ShadowVolume sv;
    if (!makeShadowVolume(sv)) return;
    uint texel;
    if (!traversalTexel(texel)) return;
#if IZB_ALPHA == 2
    if (!izbAlphaFragmentOpaque()) return;  // izb.alpha = fragment: the whole texel is a hole
#endif
#if IZB_WORK
    izbWorkFragment(uvec2(gl_FragCoord.xy), inLayer, listLength[texel], inTriangle);
#endif
    uint width = pc.size.y;
    bool earlyOut = (pc.size.w & IZB_FLAG_EARLY_OUT) != 0u;
    uint tests = 0u, unlinked = 0u;
    uint prev = IZB_EMPTY;
    uint cur = head[texel];
    while (cur != IZB_EMPTY) {
        uint pixel = cur - 1u;
        uint nxt = next[pixel];
        ivec2 px = ivec2(pixel % width, pixel / width);
        vec3 g = texelFetch(gPosition, px, 0).xyz;
        // The reference's shadow-ray origin, so creases and shared edges next to the receiver
        // are judged exactly as Embree judges them.
        vec3 p = izbRayOrigin(g, normalize(texelFetch(gGeoNormal, px, 0).xyz));
        ++tests;
#if IZB_ALPHA == 1
        if (inShadowVolume(sv, p) && izbAlphaOpaque(sv, p)) {
#else
        if (inShadowVolume(sv, p)) {
#endif
            if (shadowed[pixel] == 0u) shadowed[pixel] = 1u;  // write once
            if (earlyOut) {
                // Unlink: later fragments skip this sample. Races only ever skip shadowed
                // nodes (a node's next pointer is never redirected past a lit node).
                if (prev == IZB_EMPTY) head[texel] = nxt;
                else next[prev - 1u] = nxt;
                ++unlinked;
                cur = nxt;
                continue;
            }
        }
        prev = cur;
        cur = nxt;
    }
    countWalk(tests, unlinked);
}
