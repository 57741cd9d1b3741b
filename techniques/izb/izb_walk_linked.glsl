// Traversal, layout `linked`: a (triangle, light texel) pair walks the texel's list and tests
// each sample against the triangle's shadow volume. Included by izb_traverse.frag (the raster
// path) and izb_traverse.comp (the compute path).
#include "izb_common.glsl"

layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(std430, set = 0, binding = 2) buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 3) buffer Nodes { uint next[]; };
layout(std430, set = 0, binding = 4) buffer Shadowed { uint shadowed[]; };
layout(set = 0, binding = 5) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 6) buffer Counters { IzbCounters counters; };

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

#include "izb_traverse_common.glsl"
#include "izb_alpha.glsl"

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
