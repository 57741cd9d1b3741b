// Shared by both traversal layouts: the triangle's shadow volume (3 planes through the light
// and an edge, and the triangle's own plane), the exact texel-overlap test, and the heavy
// counters. The includer declares `counters`, includes izb_traverse_inputs.glsl (inV0..inV2) and
// izb_layers.glsl.

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

// The triangle's light-space projection in texels, or false for a triangle straddling a spot
// light's plane, which has no projection to test against (see izb_light_plane.glsl): every
// texel of its cover goes on to the exact per-sample test.
bool izbProjectTexels(out vec2 q[3]) {
    float grid = float(pc.size.x);
    vec3 v[3] = vec3[](inV0, inV1, inV2);
    for (int i = 0; i < 3; ++i) {
        vec4 c = xform.viewProj * vec4(v[i], 1.0);
        if (c.w <= 1e-6) return false;
        q[i] = (c.xy / c.w * 0.5 + 0.5) * grid;
    }
    return true;
}

#ifdef IZB_COMPUTE
// The compute traversal projects each triangle once (izb_traverse.comp), not once per texel.
vec2 izbProjected[3];
bool izbHasProjection;
#endif

// Does the projected triangle q touch the rectangle [a, b] of texel space (grown by the
// dilation)? Separating axes: the rectangle's, then each edge normal. Touching counts.
bool izbTouchesRect(vec2 q[3], vec2 a, vec2 b) {
    vec2 lo = min(min(q[0], q[1]), q[2]), hi = max(max(q[0], q[1]), q[2]);
    // A margin of 1/256 texel: rounding must never reject a texel the triangle touches (an
    // extra texel only costs a list walk; a missing one loses shadow).
    // The rectangle grows by the dilation (pc.misc.z texels) on every side.
    float m = 1.0 / 256.0 + pc.misc.z;
    if (any(greaterThan(lo, b + m)) || any(lessThan(hi, a - m))) return false;
    float s = cross2(q[1] - q[0], q[2] - q[0]) > 0.0 ? 1.0 : -1.0;
    for (int i = 0; i < 3; ++i) {
        vec2 e = q[(i + 1) % 3] - q[i];
        vec2 inward = s * vec2(-e.y, e.x);
        // The rectangle's corner furthest along the inward normal.
        vec2 corner = vec2(inward.x > 0.0 ? b.x + m : a.x - m, inward.y > 0.0 ? b.y + m : a.y - m);
        if (dot(inward, corner - q[i]) < 0.0) return false;
    }
    return true;
}

// Exact texel-overlap test: does the triangle's light-space projection touch the texel square
// [t, t + 1]^2 (grown by the dilation)?
bool touchesTexel(vec2 texel) {
    vec2 q[3];
#ifdef IZB_COMPUTE
    if (!izbHasProjection) return true;
    q = izbProjected;
#else
    if (!izbProjectTexels(q)) return true;
#endif
    return izbTouchesRect(q, texel, texel + 1.0);
}

struct ShadowVolume {
    vec3 e0, e1, e2;  // edge-plane normals
    vec3 n;           // unit triangle normal
    float orient;     // +1 / -1: the sign that makes "inside" positive for this winding
    bool isSpot;
};

// False for triangles with no area as seen from the light (degenerate or edge-on): they
// cannot shadow anything, and their planes would be NaN.
bool makeShadowVolume(out ShadowVolume sv) {
    sv.isSpot = xform.light.w > 0.5;
    vec3 lp = xform.light.xyz;
    vec3 d = normalize(xform.light.xyz);
    vec3 n = cross(inV1 - inV0, inV2 - inV0);
    float nLen = length(n);
    if (!(nLen > 0.0)) return false;
    sv.n = n / nLen;
    // Which side of the triangle's plane the light is on.
    float lightSide = sv.isSpot ? dot(sv.n, lp - inV0) : -dot(sv.n, d);
    if (abs(lightSide) < 1e-7 * (sv.isSpot ? length(lp - inV0) : 1.0)) return false;
    sv.orient = lightSide > 0.0 ? 1.0 : -1.0;
    if (sv.isSpot) {
        sv.e0 = cross(inV0 - lp, inV1 - lp);
        sv.e1 = cross(inV1 - lp, inV2 - lp);
        sv.e2 = cross(inV2 - lp, inV0 - lp);
    } else {
        sv.e0 = cross(inV1 - inV0, d);
        sv.e1 = cross(inV2 - inV1, d);
        sv.e2 = cross(inV0 - inV2, d);
    }
    return true;
}

// Is the shadow-ray origin p inside the three edge planes (ties count as inside, so two
// triangles sharing an edge leave no gap) and beyond the triangle's plane, seen from the light?
bool inShadowVolume(ShadowVolume sv, vec3 p) {
    bool inside;
    float o = sv.orient;
    if (sv.isSpot) {
        // [v0-l, v1-l, v2-l] = -lightSide * |n|: interior points are on the negative side.
        vec3 a = p - xform.light.xyz;
        inside = o * dot(sv.e0, a) <= 0.0 && o * dot(sv.e1, a) <= 0.0 && o * dot(sv.e2, a) <= 0.0;
    } else {
        // dot(cross(v1-v0, d), v2-v0) = -dot(n, d) = lightSide: interior is positive.
        inside = o * dot(sv.e0, p - inV0) >= 0.0 && o * dot(sv.e1, p - inV1) >= 0.0 &&
                 o * dot(sv.e2, p - inV2) >= 0.0;
    }
    return inside && o * dot(sv.n, p - inV0) < 0.0;
}

// Light texel t's index in the per-texel buffers, or false when the exact test rejects it
// (counted with IZB_FLAG_COUNT).
bool traversalTexel(uvec2 t, out uint texel) {
    texel = izbTexelBase() + t.y * pc.size.x + t.x;
    bool counting = (pc.size.w & IZB_FLAG_COUNT) != 0u;
    if (counting) atomicAdd(counters.fragments, 1u);
    if ((pc.size.w & IZB_FLAG_EXACT_TEXEL) != 0u && !touchesTexel(vec2(t))) {
        if (counting) atomicAdd(counters.texelRejects, 1u);
        return false;
    }
    return true;
}

void countWalk(uint tests, uint unlinked) {
    if ((pc.size.w & IZB_FLAG_COUNT) == 0u) return;
    if (tests > 0u) atomicAdd(counters.nodeTests, tests);
    if (unlinked > 0u) atomicAdd(counters.unlinked, unlinked);
}
