#version 450
#extension GL_GOOGLE_include_directive : require
// Traversal: the fragment walks its light texel's list and tests each sample against the
// triangle's shadow volume (3 planes through the light and an edge, and the triangle's own
// plane). Early fragment tests are declared so the culling prepass really culls (without them
// lavapipe runs the depth test late and every fragment would walk its list).
#include "izb_common.glsl"

layout(early_fragment_tests) in;

layout(std430, set = 0, binding = 0) readonly buffer Xform { LightXform xform; };
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(std430, set = 0, binding = 2) buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 3) buffer Nodes { uint next[]; };
layout(std430, set = 0, binding = 4) buffer Shadowed { uint shadowed[]; };
layout(set = 0, binding = 5) uniform sampler2D gGeoNormal;

layout(location = 0) flat in vec3 inV0;
layout(location = 1) flat in vec3 inV1;
layout(location = 2) flat in vec3 inV2;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

// Exact texel-overlap test: does the triangle's light-space projection touch the texel square
// [t, t + 1]^2? Separating axes: the square's, then each edge normal. Touching counts.
bool touchesTexel(vec2 texel) {
    float grid = float(pc.size.x);
    vec2 q[3];
    vec3 v[3] = vec3[](inV0, inV1, inV2);
    for (int i = 0; i < 3; ++i) {
        vec4 c = xform.viewProj * vec4(v[i], 1.0);
        q[i] = (c.xy / c.w * 0.5 + 0.5) * grid;
    }
    vec2 lo = min(min(q[0], q[1]), q[2]), hi = max(max(q[0], q[1]), q[2]);
    // A margin of 1/256 texel: rounding must never reject a texel the triangle touches (an
    // extra texel only costs a list walk; a missing one loses shadow).
    const float m = 1.0 / 256.0;
    if (any(greaterThan(lo, texel + 1.0 + m)) || any(lessThan(hi, texel - m))) return false;
    float s = cross2(q[1] - q[0], q[2] - q[0]) > 0.0 ? 1.0 : -1.0;
    for (int i = 0; i < 3; ++i) {
        vec2 e = q[(i + 1) % 3] - q[i];
        vec2 inward = s * vec2(-e.y, e.x);
        // The square corner furthest along the inward normal.
        vec2 corner = texel + vec2(inward.x > 0.0 ? 1.0 + m : -m, inward.y > 0.0 ? 1.0 + m : -m);
        if (dot(inward, corner - q[i]) < 0.0) return false;
    }
    return true;
}

void main() {
    bool isSpot = xform.light.w > 0.5;
    vec3 lp = xform.light.xyz;
    vec3 d = normalize(xform.light.xyz);
    vec3 n = cross(inV1 - inV0, inV2 - inV0);
    float nLen = length(n);
    if (!(nLen > 0.0)) return;
    n /= nLen;
    // Which side of the triangle's plane the light is on, and the edge orientation that makes
    // "inside" positive for this winding.
    float lightSide = isSpot ? dot(n, lp - inV0) : -dot(n, d);
    if (abs(lightSide) < 1e-7 * (isSpot ? length(lp - inV0) : 1.0)) return;  // edge-on: no area
    float orient = lightSide > 0.0 ? 1.0 : -1.0;
    vec3 e0, e1, e2;
    if (isSpot) {
        e0 = cross(inV0 - lp, inV1 - lp);
        e1 = cross(inV1 - lp, inV2 - lp);
        e2 = cross(inV2 - lp, inV0 - lp);
    } else {
        e0 = cross(inV1 - inV0, d);
        e1 = cross(inV2 - inV1, d);
        e2 = cross(inV0 - inV2, d);
    }
    uint grid = pc.size.x, width = pc.size.y;
    uvec2 t = uvec2(gl_FragCoord.xy);
    if ((pc.size.w & IZB_FLAG_EXACT_TEXEL) != 0u && !touchesTexel(vec2(t))) return;
    uint texel = t.y * grid + t.x;
    bool earlyOut = (pc.size.w & IZB_FLAG_EARLY_OUT) != 0u;

    uint prev = IZB_EMPTY;
    uint cur = head[texel];
    while (cur != IZB_EMPTY) {
        uint pixel = cur - 1u;
        uint nxt = next[pixel];
        ivec2 px = ivec2(pixel % width, pixel / width);
        vec3 g = texelFetch(gPosition, px, 0).xyz;
        // The same shadow-ray origin the reference traces from (sampling.h): the sample lifted
        // off its surface along its geometric normal, so creases and shared edges next to the
        // receiver are judged exactly as Embree judges them.
        vec3 p = shadowRayOrigin(g, normalize(texelFetch(gGeoNormal, px, 0).xyz), selfShadowEpsilon(g, pc.misc.x));
        // Inside the three edge planes (ties count as inside, so two triangles sharing an edge
        // leave no gap) and beyond the triangle's plane, seen from the light.
        vec3 a = isSpot ? p - lp : p;
        bool inside;
        if (isSpot) {
            // [v0-l, v1-l, v2-l] = -lightSide * |n|: interior points are on the negative side.
            inside = orient * dot(e0, a) <= 0.0 && orient * dot(e1, a) <= 0.0 && orient * dot(e2, a) <= 0.0;
        } else {
            // dot(cross(v1-v0, d), v2-v0) = -dot(n, d) = lightSide: interior is positive.
            inside = orient * dot(e0, p - inV0) >= 0.0 && orient * dot(e1, p - inV1) >= 0.0 &&
                     orient * dot(e2, p - inV2) >= 0.0;
        }
        bool behind = orient * dot(n, p - inV0) < 0.0;
        if (inside && behind) {
            if (shadowed[pixel] == 0u) shadowed[pixel] = 1u;  // write once
            if (earlyOut) {
                // Unlink: later fragments skip this sample. Races only ever skip shadowed
                // nodes (a node's next pointer is never redirected past a lit node).
                if (prev == IZB_EMPTY) head[texel] = nxt;
                else next[prev - 1u] = nxt;
                cur = nxt;
                continue;
            }
        }
        prev = cur;
        cur = nxt;
    }
}
