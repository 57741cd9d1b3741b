// Triangles that straddle a spot light's plane (a vertex at or behind it, w <= 0): their part in
// front of the light can still shadow samples, so they must be drawn, but their vertices
// cannot be projected. The triangle is clipped against w = kIzbMinW and covered by the texel
// bounding box of what is left, at depth 0 so the culling prepass keeps every fragment: points
// just in front of the light project far out, so the box is often the whole grid. That is
// expensive and rare (an occluder reaching up to the light), and exact: the fragment stage
// tests samples against the whole, unclipped triangle (its texel-overlap test,
// izb_traverse_common.glsl, passes such triangles with the same 1e-6). Needs `xform`.
const float kIzbMinW = 1e-6;

bool izbStraddles(vec3 v[3]) {
    for (int i = 0; i < 3; ++i)
        if ((xform.viewProj * vec4(v[i], 1.0)).w <= kIzbMinW) return true;
    return false;
}

// The clipped triangle's texel bounding box, grown by `dilate` texels and clamped to the grid;
// false when nothing of it lies in front of the light or inside the grid.
bool izbStraddleBox(vec3 v[3], float grid, float dilate, out vec2 lo, out vec2 hi) {
    vec4 c[3];
    for (int i = 0; i < 3; ++i) c[i] = xform.viewProj * vec4(v[i], 1.0);
    lo = vec2(1e30);
    hi = vec2(-1e30);
    bool any = false;
    for (int i = 0; i < 3; ++i) {
        vec4 a = c[i], b = c[(i + 1) % 3];
        if (a.w > kIzbMinW) {
            vec2 t = (a.xy / a.w * 0.5 + 0.5) * grid;
            lo = min(lo, t);
            hi = max(hi, t);
            any = true;
        }
        if ((a.w > kIzbMinW) != (b.w > kIzbMinW)) {  // the edge crosses the clip plane
            vec4 p = mix(a, b, (kIzbMinW - a.w) / (b.w - a.w));
            vec2 t = (p.xy / kIzbMinW * 0.5 + 0.5) * grid;
            lo = min(lo, t);
            hi = max(hi, t);
            any = true;
        }
    }
    if (!any) return false;
    lo = clamp(floor(lo) - dilate, vec2(0.0), vec2(grid));
    hi = clamp(ceil(hi) + dilate, vec2(0.0), vec2(grid));
    return all(lessThan(lo, hi));
}
