#version 450
#extension GL_GOOGLE_include_directive : require
// Conservative coverage from the triangle itself. `geometry` path (IZB_FLAG_EXPAND): every edge
// is pushed outwards by half a texel diagonal's projection onto its normal (the bounding
// triangle of Hasselgren et al.), so every texel the triangle touches has its centre inside;
// when the expanded corners shoot far (slivers), the texel bounding box is emitted instead.
// `hardware` path: the triangle as it is, and the rasteriser over-estimates. Either way all
// vertices get the triangle's nearest light depth, so the culling prepass stays conservative.
#include "izb_common.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;
layout(std430, set = 0, binding = 0) readonly buffer Xform { LightXform xform; };

layout(location = 0) in vec3 inRelative[];
layout(location = 0) flat out vec3 outV0;
layout(location = 1) flat out vec3 outV1;
layout(location = 2) flat out vec3 outV2;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

void emit(vec2 texel, float z) {
    outV0 = inRelative[0];
    outV1 = inRelative[1];
    outV2 = inRelative[2];
    gl_Position = vec4(texel / float(pc.size.x) * 2.0 - 1.0, z, 1.0);
    EmitVertex();
}

void main() {
    float grid = float(pc.size.x);
    vec2 t[3];
    float zMin = 1e30;
    for (int i = 0; i < 3; ++i) {
        vec4 c = xform.viewProj * vec4(inRelative[i], 1.0);
        if (c.w <= 1e-20) return;  // behind a spot light (see izb_traverse.geom)
        vec3 ndc = c.xyz / c.w;
        t[i] = (ndc.xy * 0.5 + 0.5) * grid;
        zMin = min(zMin, ndc.z);
    }
    float z = clamp(zMin, 0.0, 1.0);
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
        d[i] = dot(n[i], t[i]) + 0.5 * (abs(n[i].x) + abs(n[i].y));
    }
    vec2 lo = floor(min(min(t[0], t[1]), t[2])), hi = ceil(max(max(t[0], t[1]), t[2]));
    vec2 q[3];
    bool far = false;
    for (int i = 0; i < 3; ++i) {
        int j = (i + 2) % 3;  // the edge before vertex i
        float det = cross2(n[j], n[i]);
        q[i] = vec2(d[j] * n[i].y - d[i] * n[j].y, n[j].x * d[i] - n[i].x * d[j]) / det;
        far = far || !(all(greaterThan(q[i], lo - 2.0)) && all(lessThan(q[i], hi + 2.0)));
    }
    if (far) {
        lo = clamp(lo, vec2(0.0), vec2(grid));
        hi = clamp(hi, vec2(0.0), vec2(grid));
        if (any(greaterThanEqual(lo, hi))) return;
        emit(lo, z);
        emit(vec2(hi.x, lo.y), z);
        emit(vec2(lo.x, hi.y), z);
        emit(hi, z);
    } else {
        emit(q[0], z);
        emit(q[1], z);
        emit(q[2], z);
    }
    EndPrimitive();
}
