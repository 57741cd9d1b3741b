// 32 spp: the pixel's footprint on its tangent plane and its samples' shadow-ray origins,
// computed exactly as the reference computes them (sampling.h), so both test the same 32 points.
// The build finds each footprint's crease levels from the pixel's four G-buffer neighbours and
// stores them (one byte per half-axis) beside the pixel's mask, at masks[2 * pixel + 1]: the
// traversal reads both with one fetch instead of four neighbours per node.

struct IzbFootprint {
    vec3 origin, axisU, axisV;  // sampling.h's parallelogram
    vec3 geoNormal;
    float epsilon;  // the pixel's self-shadow offset (from its centre sample, as the reference)
    // Where the shadow rays start (sampling.h): directional, footprintRayStart (a distance);
    // spot, spotRayStartFraction of the way to the light.
    float rayStart;
};

// The unclipped footprint (sampling.h's pixelFootprint).
IzbFootprint izbFullFootprint(uvec2 px, vec3 p, vec3 ng) {
    IzbFootprint f;
    vec2 size = vec2(pc.size.yz);
    vec2 x = vec2(px);
    vec3 d00 = pixelCornerDirection(pc.invViewProj, x, size);
    vec3 d10 = pixelCornerDirection(pc.invViewProj, x + vec2(1.0, 0.0), size);
    vec3 d01 = pixelCornerDirection(pc.invViewProj, x + vec2(0.0, 1.0), size);
    pixelFootprint(p, ng, d00, d10, d01, f.origin, f.axisU, f.axisV);
    f.rayStart = footprintRayStart(p, d00, d10, d01);
    if (xform.light.w > 0.5) f.rayStart = spotRayStartFraction(p, xform.light.xyz, f.rayStart);
    f.geoNormal = ng;
    f.epsilon = selfShadowEpsilonWith(p, pc.misc.x, pc.misc.y);
    return f;
}

// Crease levels packed as bytes (-u, +u, -v, +v) from low to high.
uint izbPackCrease(ivec4 l) {
    return uint(l.x) | (uint(l.y) << 8) | (uint(l.z) << 16) | (uint(l.w) << 24);
}

ivec4 izbUnpackCrease(uint w) {
    return ivec4(w & 0xffu, (w >> 8) & 0xffu, (w >> 16) & 0xffu, w >> 24);
}

IzbFootprint izbClippedFootprint(IzbFootprint f, vec3 p, uint crease) {
    clipFootprint(p, izbUnpackCrease(crease), f.origin, f.axisU, f.axisV);
    return f;
}

// The footprint the samples lie on: clipped by the stored crease levels.
IzbFootprint izbFootprint(uvec2 px, vec3 p, vec3 ng, uint crease) {
    return izbClippedFootprint(izbFullFootprint(px, p, ng), p, crease);
}

vec3 izbSamplePosition(IzbFootprint f, int k) {
    return footprintSample(f.origin, f.axisU, f.axisV, k);
}

vec3 izbSampleOrigin(IzbFootprint f, int k) {
    return shadowRayOrigin(izbSamplePosition(f, k), f.geoNormal, f.epsilon);
}
