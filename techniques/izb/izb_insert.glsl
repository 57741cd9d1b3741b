// Which samples enter the lists, and where: shared by the build passes (both layouts) and the
// duality debug view, so they can never disagree. Needs izb_common.glsl, the light transform
// `xform`, and samplers gPosition / gGeoNormal declared by the includer.

struct IzbSample {
    vec3 position;  // camera-relative world position (G-buffer)
    vec3 geoNormal;
    vec3 origin;    // the shadow-ray origin (what the traversal tests) when inserted
    bool covered;   // something was drawn at this pixel
    bool mayBeLit;  // faces the light and lies inside a spot cone (sampling.h)
    bool inserted;  // goes into a list (may be lit, or N.L culling off)
    uint texel;     // its light texel when inserted
    float depth;    // its light-space depth (0..1) when inserted
};

IzbSample izbClassify(ivec2 px) {
    IzbSample s;
    s.inserted = false;
    s.mayBeLit = false;
    s.texel = 0u;
    s.depth = 0.0;
    vec4 p = texelFetch(gPosition, px, 0);
    s.position = p.xyz;
    s.covered = p.w > 0.0;
    if (!s.covered) return s;  // nothing drawn: lit, never inserted
    s.geoNormal = normalize(texelFetch(gGeoNormal, px, 0).xyz);
    bool isSpot = xform.light.w > 0.5;
    vec3 toLight = toLightFrom(xform, s.position);
    s.mayBeLit = mayBeLit(s.geoNormal, toLight, isSpot, xform.spot.xyz, xform.spot.w);
    bool outsideCone = isSpot && !insideSpotCone(toLight, xform.spot.xyz, xform.spot.w);
    // With N.L culling off the samples are inserted and tested anyway (cost only): the facing
    // rule already fixed their result.
    if (outsideCone || (!s.mayBeLit && (pc.size.w & IZB_FLAG_NL_CULL) != 0u)) return s;
    // The texel and depth of the point the traversal tests (the shadow-ray origin), not of the
    // G-buffer sample: the origin is lifted by up to a tenth of a texel, which can cross into
    // the neighbouring texel, whose triangles the sample's texel never sees.
    s.origin = izbRayOrigin(s.position, s.geoNormal);
    vec4 c = xform.viewProj * vec4(s.origin, 1.0);
    if (c.w <= 0.0) return s;  // behind a spot light: cannot be lit through the cone
    vec3 ndc = c.xyz / c.w;
    uint grid = pc.size.x;
    // Samples on the fitted frustum's boundary round to the edge texels (clamped).
    ivec2 t = clamp(ivec2(floor((ndc.xy * 0.5 + 0.5) * float(grid))), ivec2(0), ivec2(grid - 1u));
    s.texel = uint(t.y) * grid + uint(t.x);
    // > 0 keeps "non-empty" distinct from empty (0) in the farthest-depth buffer.
    s.depth = clamp(ndc.z, 1e-7, 1.0);
    s.inserted = true;
    return s;
}

