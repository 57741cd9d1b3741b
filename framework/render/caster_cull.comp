#version 450
#extension GL_GOOGLE_include_directive : require
// One invocation per (cluster, view): is the cluster's box inside the view's light volume?
// Outside means all eight corners beyond one side plane (x, y) or beyond the far plane: a
// caster behind every sample cannot shadow one. In front of the near plane stays in (the depth
// pass clamps it to depth 0). A box with a corner behind a spot light's eye is kept
// (conservative). Writes the cluster's indirect draw (instanceCount 0 when culled).
#include "framework/render/light_xform.glsl"

layout(local_size_x = 64) in;

struct Cluster {
    uint firstIndex, indexCount;
    int vertexOffset;
    uint pad;
    vec4 lo, hi;  // scene-local bounds
};
layout(std430, set = 0, binding = 0) readonly buffer Clusters { Cluster clusters[]; };
layout(std430, set = 0, binding = 1) readonly buffer Xforms { LightXform xforms[]; };
layout(std430, set = 0, binding = 2) readonly buffer Active { uint viewActive[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Commands { uint commands[]; };  // 5 per draw
layout(std430, set = 0, binding = 4) buffer Stats { uint stats[]; };  // 2 per view

#define CULL_ACTIVE 1u         // viewActive is bound and gates each view
#define CULL_VIEW_INSTANCE 2u  // firstInstance = the view (one instanced draw routes all views)

#include "framework/render/render_interface.h"
layout(push_constant) uniform Push {
    CULL_PUSH_MEMBERS
} pc;

bool visible(Cluster c, mat4 m) {
    // Corners inside each half-space -x, +x, -y, +y, far (outside = none inside).
    bool inL = false, inR = false, inB = false, inT = false, inFar = false;
    for (int i = 0; i < 8; ++i) {
        vec3 p = vec3((i & 1) != 0 ? c.hi.x : c.lo.x, (i & 2) != 0 ? c.hi.y : c.lo.y,
                      (i & 4) != 0 ? c.hi.z : c.lo.z) + pc.sceneOffset.xyz;
        vec4 q = m * vec4(p, 1.0);
        if (!(q.w > 0.0)) return true;
        inL = inL || q.x >= -q.w;
        inR = inR || q.x <= q.w;
        inB = inB || q.y >= -q.w;
        inT = inT || q.y <= q.w;
        inFar = inFar || q.z <= q.w;
    }
    return inL && inR && inB && inT && inFar;
}

void main() {
    uint k = gl_GlobalInvocationID.x, v = gl_GlobalInvocationID.y;
    if (k >= pc.counts.x || v >= pc.counts.y) return;
    Cluster c = clusters[k];
    bool draw = ((pc.counts.z & CULL_ACTIVE) == 0u || viewActive[v] != 0u) &&
                (pc.counts.w != 0u || visible(c, xforms[v].viewProj));
    uint o = 5u * (v * pc.counts.x + k);
    commands[o + 0u] = c.indexCount;
    commands[o + 1u] = draw ? 1u : 0u;
    commands[o + 2u] = c.firstIndex;
    commands[o + 3u] = uint(c.vertexOffset);
    commands[o + 4u] = (pc.counts.z & CULL_VIEW_INSTANCE) != 0u ? v : 0u;
    if (draw) {
        atomicAdd(stats[2u * v], 1u);
        atomicAdd(stats[2u * v + 1u], c.indexCount / 3u);
    }
}
