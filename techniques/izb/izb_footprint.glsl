// 32 spp: the pixel's footprint on its tangent plane and its samples' shadow-ray origins,
// computed exactly as the reference computes them (sampling.h), so both test the same 32 points.

struct IzbFootprint {
    vec3 origin, axisU, axisV;  // sampling.h's parallelogram
    vec3 geoNormal;
    float epsilon;  // the pixel's self-shadow offset (from its centre sample, as the reference)
};

IzbFootprint izbFootprint(uvec2 px, vec3 p, vec3 ng) {
    IzbFootprint f;
    vec2 size = vec2(pc.size.yz);
    vec2 x = vec2(px);
    pixelFootprint(p, ng, pixelCornerDirection(pc.invViewProj, x, size),
                   pixelCornerDirection(pc.invViewProj, x + vec2(1.0, 0.0), size),
                   pixelCornerDirection(pc.invViewProj, x + vec2(0.0, 1.0), size), f.origin,
                   f.axisU, f.axisV);
    f.geoNormal = ng;
    f.epsilon = selfShadowEpsilonWith(p, pc.misc.x, pc.misc.y);
    return f;
}

vec3 izbSamplePosition(IzbFootprint f, int k) {
    return footprintSample(f.origin, f.axisU, f.axisV, k);
}

vec3 izbSampleOrigin(IzbFootprint f, int k) {
    return shadowRayOrigin(izbSamplePosition(f, k), f.geoNormal, f.epsilon);
}
