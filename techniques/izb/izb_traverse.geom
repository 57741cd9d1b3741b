#version 450
#extension GL_GOOGLE_include_directive : require
// Conservative coverage without hardware support (the `bbox` path): each triangle becomes the
// quad of light texels its projected bounding box touches, at a conservative light depth
// (izb_depth_plane.glsl), so early depth testing against the culling prepass never drops a
// fragment that can shadow a sample.
// Every texel the triangle overlaps is covered; the extra ones only cost list walks, since the
// per-sample test in the fragment stage is exact.
#include "izb_common.glsl"
#include "izb_depth_plane.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;
#include "izb_layers.glsl"

#include "izb_light_plane.glsl"

layout(location = 0) in vec3 inRelative[];
layout(location = 0) flat out vec3 outV0;
layout(location = 1) flat out vec3 outV1;
layout(location = 2) flat out vec3 outV2;
layout(location = 3) flat out uint outLayer;

// izb.work (IZB_WORK=1): the triangle's number, which names its warp-model groups (izb_work.glsl).
#ifndef IZB_WORK
#define IZB_WORK 0
#endif
#if IZB_WORK
#define IZB_WORK_BINDING 8
#define IZB_WORK_GEOMETRY
#include "izb_work.glsl"
layout(location = 4) flat out uint outTriangle;
uint izbTriangle = 0u;
#define IZB_SET_WORK() outTriangle = izbTriangle
#else
#define IZB_SET_WORK()
#endif
#include "izb_alpha_geom.glsl"
layout(location = 1) flat in uint inLayer[];  // gl_InstanceIndex: the grid to cover

void emitBox(vec3 v[3], vec2 lo, vec2 hi, float grid) {
    vec2 corners[4] = vec2[](lo, vec2(hi.x, lo.y), vec2(lo.x, hi.y), hi);
    for (int i = 0; i < 4; ++i) {
        outV0 = v[0];
        outV1 = v[1];
        outV2 = v[2];
        outLayer = izbLayer;
        gl_Layer = int(izbLayer);
        gl_Position = vec4(corners[i] / grid * 2.0 - 1.0, 0.0, 1.0);
        IZB_SET_WORK();
        IZB_SET_ALPHA();
        EmitVertex();
    }
    EndPrimitive();
}

void main() {
    izbUseLayer(inLayer[0]);
#if IZB_WORK
    izbTriangle = izbWorkTriangle();
#endif
    vec3 v[3] = vec3[](inRelative[0], inRelative[1], inRelative[2]);
    if (izbStraddles(v)) {  // izb_light_plane.glsl
        vec2 lo, hi;
        if (izbStraddleBox(v, float(pc.size.x), pc.misc.z, lo, hi)) {
            emitBox(v, lo, hi, float(pc.size.x));
        }
        return;
    }
    vec2 lo = vec2(1e30), hi = vec2(-1e30);
    vec2 t[3];
    float zs[3];
    float grid = float(pc.size.x);
    for (int i = 0; i < 3; ++i) {
        vec4 c = xform.viewProj * vec4(v[i], 1.0);
        vec3 ndc = c.xyz / c.w;
        lo = min(lo, ndc.xy);
        hi = max(hi, ndc.xy);
        t[i] = (ndc.xy * 0.5 + 0.5) * grid;
        zs[i] = ndc.z;
    }
    // Texel-space bounds snapped outwards to whole texels; quad edges on texel boundaries cover
    // exactly the texels whose centres lie inside.
    vec2 tLo = clamp(floor((lo * 0.5 + 0.5) * grid) - pc.misc.z, vec2(0.0), vec2(grid));
    vec2 tHi = clamp(ceil((hi * 0.5 + 0.5) * grid) + pc.misc.z, vec2(0.0), vec2(grid));
    if (any(greaterThanEqual(tLo, tHi))) return;  // entirely outside the grid
    // Depth clamp keeps the interpolated depth in [0, 1] per fragment (occluders nearer than
    // the fitted near plane at 0).
    DepthPlane z = makeDepthPlane(t, zs);
    vec2 corners[4] = vec2[](tLo, vec2(tHi.x, tLo.y), vec2(tLo.x, tHi.y), tHi);
    for (int i = 0; i < 4; ++i) {
        outV0 = v[0];
        outV1 = v[1];
        outV2 = v[2];
        outLayer = izbLayer;
        gl_Layer = int(izbLayer);
        gl_Position = vec4(corners[i] / grid * 2.0 - 1.0, depthAt(z, corners[i]), 1.0);
        IZB_SET_WORK();
        IZB_SET_ALPHA();
        EmitVertex();
    }
    EndPrimitive();
}
