// Traversal, layout `compact` (included like izb_walk_linked.glsl): the texel's samples are
// contiguous with their shadow-ray origins inline, so the walk is a linear read that never
// touches the G-buffer. Early-out marks a shadowed node instead of unlinking it; later
// triangles skip it after one read.
#include "izb_common.glsl"

layout(std430, set = 0, binding = 1) readonly buffer Offsets { uint offset[]; };  // grid^2 + 1
layout(std430, set = 0, binding = 2) buffer Nodes { IzbNode nodes[]; };
layout(std430, set = 0, binding = 3) buffer Shadowed { uint shadowed[]; };
layout(std430, set = 0, binding = 4) buffer Counters { IzbCounters counters; };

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
    izbWorkFragment(t, inLayer, offset[texel + 1u] - offset[texel], inTriangle);
#endif
    bool earlyOut = (pc.size.w & IZB_FLAG_EARLY_OUT) != 0u;
    uint tests = 0u, unlinked = 0u;
    uint end = offset[texel + 1u];
    for (uint i = offset[texel]; i < end; ++i) {
        uint pixel = nodes[i].pixel;
        if ((pixel & IZB_NODE_SHADOWED) != 0u) continue;
        ++tests;
#if IZB_ALPHA == 1
        if (inShadowVolume(sv, nodes[i].origin) && izbAlphaOpaque(sv, nodes[i].origin)) {
#else
        if (inShadowVolume(sv, nodes[i].origin)) {
#endif
            if (shadowed[pixel] == 0u) shadowed[pixel] = 1u;  // write once
            if (earlyOut) {
                nodes[i].pixel = pixel | IZB_NODE_SHADOWED;
                ++unlinked;
            }
        }
    }
    countWalk(tests, unlinked);
}
