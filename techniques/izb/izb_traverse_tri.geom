#version 450
#extension GL_GOOGLE_include_directive : require
// Conservative coverage from the triangle itself. `geometry` path (IZB_FLAG_EXPAND): every edge
// is pushed outwards by half a texel diagonal's projection onto its normal (the bounding
// triangle of Hasselgren et al.), so every texel the triangle touches has its centre inside;
// when a rectangle along the longest edge or the texel bounding box is smaller (slivers), that
// is emitted instead.
// With a dilation D (pc.misc.z, the approximate 32 spp insertion) every cover grows by D
// texels more. `hardware` path (D = 0 only): the triangle as it is, and the rasteriser
// over-estimates. Either way all
// vertices get a conservative depth (izb_depth_plane.glsl), so the culling prepass never drops a
// fragment that can shadow a sample.
#include "izb_common.glsl"
#include "izb_depth_plane.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;
#include "izb_layers.glsl"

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

#include "izb_light_plane.glsl"

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

void emit(vec2 texel, DepthPlane z) {
    outV0 = inRelative[0];
    outV1 = inRelative[1];
    outV2 = inRelative[2];
    outLayer = izbLayer;
    gl_Layer = int(izbLayer);
    gl_Position = vec4(texel / float(pc.size.x) * 2.0 - 1.0, depthAt(z, texel), 1.0);
    IZB_SET_WORK();
        IZB_SET_ALPHA();
    EmitVertex();
}

void main() {
    izbUseLayer(inLayer[0]);
#if IZB_WORK
    izbTriangle = izbWorkTriangle();
#endif
    float grid = float(pc.size.x);
    vec3 verts[3] = vec3[](inRelative[0], inRelative[1], inRelative[2]);
    if (izbStraddles(verts)) {  // a vertex at or behind a spot light: izb_light_plane.glsl
        vec2 lo, hi;
        if (!izbStraddleBox(verts, grid, pc.misc.z, lo, hi)) return;
        const DepthPlane nearest = DepthPlane(vec3(0.0), 0.0, 0.0, false);  // depth 0: never culled
        emit(lo, nearest);
        emit(vec2(hi.x, lo.y), nearest);
        emit(vec2(lo.x, hi.y), nearest);
        emit(hi, nearest);
        EndPrimitive();
        return;
    }
    vec2 t[3];
    float zs[3];
    for (int i = 0; i < 3; ++i) {
        vec4 c = xform.viewProj * vec4(inRelative[i], 1.0);
        vec3 ndc = c.xyz / c.w;
        t[i] = (ndc.xy * 0.5 + 0.5) * grid;
        zs[i] = ndc.z;
    }
    // Depth clamp keeps the interpolated depth in [0, 1] per fragment.
    DepthPlane z = makeDepthPlane(t, zs);
    float area = cross2(t[1] - t[0], t[2] - t[0]);
    if (!(abs(area) > 0.0)) return;  // edge-on to the light: no shadow volume
    if ((pc.size.w & IZB_FLAG_EXPAND) == 0u) {
        emit(t[0], z);
        emit(t[1], z);
        emit(t[2], z);
        EndPrimitive();
        return;
    }
    float s = area > 0.0 ? 1.0 : -1.0;
    vec2 n[3];
    float d[3];
    for (int i = 0; i < 3; ++i) {
        vec2 e = t[(i + 1) % 3] - t[i];
        n[i] = normalize(s * vec2(e.y, -e.x));  // outward
        d[i] = dot(n[i], t[i]) + (0.5 + pc.misc.z) * (abs(n[i].x) + abs(n[i].y));
    }
    vec2 lo = floor(min(min(t[0], t[1]), t[2])) - pc.misc.z;
    vec2 hi = ceil(max(max(t[0], t[1]), t[2])) + pc.misc.z;
    vec2 q[3];
    bool far = false;
    for (int i = 0; i < 3; ++i) {
        int j = (i + 2) % 3;  // the edge before vertex i
        float det = cross2(n[j], n[i]);
        q[i] = vec2(d[j] * n[i].y - d[i] * n[j].y, n[j].x * d[i] - n[i].x * d[j]) / det;
        far = far || !(all(greaterThan(q[i], lo - 2.0)) && all(lessThan(q[i], hi + 2.0)));
    }
    // Three conservative covers; the smallest one costs the fewest fragments. For the long,
    // thin triangles of hair and grass the bounding triangle's corners shoot far and the
    // texel box is mostly empty: the rectangle along the longest edge is several times smaller.
    float triangleArea = far ? 1e30 : 0.5 * abs(cross2(q[1] - q[0], q[2] - q[0]));
    vec2 boxLo = clamp(lo, vec2(0.0), vec2(grid)), boxHi = clamp(hi, vec2(0.0), vec2(grid));
    if (any(greaterThanEqual(boxLo, boxHi))) return;  // entirely outside the grid
    vec2 boxSize = boxHi - boxLo;
    float boxArea = boxSize.x * boxSize.y;
    // Oriented rectangle: the triangle's extent along its longest edge u and across it v,
    // grown by a texel square's support in each direction (plus 1/256 texel, so a centre on
    // the boundary is never lost to the rasteriser's tie rule).
    int k = 0;
    float longest = 0.0;
    for (int i = 0; i < 3; ++i) {
        float l = dot(t[(i + 1) % 3] - t[i], t[(i + 1) % 3] - t[i]);
        if (l > longest) {
            longest = l;
            k = i;
        }
    }
    vec2 u = normalize(t[(k + 1) % 3] - t[k]), v = vec2(-u.y, u.x);
    vec2 uRange = vec2(1e30, -1e30), vRange = vec2(1e30, -1e30);
    for (int i = 0; i < 3; ++i) {
        float a = dot(t[i], u), b = dot(t[i], v);
        uRange = vec2(min(uRange.x, a), max(uRange.y, a));
        vRange = vec2(min(vRange.x, b), max(vRange.y, b));
    }
    const float m = 1.0 / 256.0;
    float h = 0.5 + pc.misc.z;  // the (dilated) texel square's half size
    float hu = h * (abs(u.x) + abs(u.y)) + m, hv = h * (abs(v.x) + abs(v.y)) + m;
    uRange += vec2(-hu, hu);
    vRange += vec2(-hv, hv);
    float rectArea = (uRange.y - uRange.x) * (vRange.y - vRange.x);
    if (triangleArea <= rectArea && triangleArea <= boxArea) {
        emit(q[0], z);
        emit(q[1], z);
        emit(q[2], z);
    } else if (rectArea < boxArea) {
        emit(u * uRange.x + v * vRange.x, z);
        emit(u * uRange.y + v * vRange.x, z);
        emit(u * uRange.x + v * vRange.y, z);
        emit(u * uRange.y + v * vRange.y, z);
    } else {
        emit(boxLo, z);
        emit(vec2(boxHi.x, boxLo.y), z);
        emit(vec2(boxLo.x, boxHi.y), z);
        emit(boxHi, z);
    }
    EndPrimitive();
}
