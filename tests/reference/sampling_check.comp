#version 450
#extension GL_GOOGLE_include_directive : require
// Evaluates framework/shadow/sampling.h on the GPU for the cases of sampling_test.cpp, which
// compares every value with the C++ compilation of the same header.
#include "framework/shadow/sampling.h"

layout(local_size_x = 32) in;

struct Case {
    vec4 p;      // xyz camera-relative sample, w scene radius
    vec4 ng;     // xyz geometric normal
    vec4 pixel;  // xy pixel corner, zw image size
    vec4 light;  // xyz toLight, w spot cone angle
    vec4 axis;   // xyz spot axis (also a spot light position for spotRayStartFraction)
    vec4 q;      // xyz the +u neighbour's sample (creaseLevel)
    vec4 nq;     // xyz its geometric normal
};
layout(std430, set = 0, binding = 0) readonly buffer Cases { Case cases[]; };
// Per case 10 vec4: d00, d10, d01, origin, axisU, axisV, (eps, faces, inCone, mayBeLit), sample,
// (footprintRayStart, spotRayStartFraction, creaseLevel +u, 0), clipped origin.
layout(std430, set = 0, binding = 1) writeonly buffer Results { vec4 results[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Samples { vec2 samples[]; };
layout(push_constant) uniform Push {
    mat4 invViewProj;
    uint caseCount;
} pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < uint(kSampleCount)) samples[i] = samplePoint(int(i));
    if (i >= pc.caseCount) return;
    Case c = cases[i];
    vec2 px = c.pixel.xy, size = c.pixel.zw;
    vec3 d00 = pixelCornerDirection(pc.invViewProj, px, size);
    vec3 d10 = pixelCornerDirection(pc.invViewProj, px + vec2(1.0f, 0.0f), size);
    vec3 d01 = pixelCornerDirection(pc.invViewProj, px + vec2(0.0f, 1.0f), size);
    vec3 origin, axisU, axisV;
    pixelFootprint(c.p.xyz, c.ng.xyz, d00, d10, d01, origin, axisU, axisV);
    uint o = i * 10u;
    results[o + 0u] = vec4(d00, 0.0f);
    results[o + 1u] = vec4(d10, 0.0f);
    results[o + 2u] = vec4(d01, 0.0f);
    results[o + 3u] = vec4(origin, 0.0f);
    results[o + 4u] = vec4(axisU, 0.0f);
    results[o + 5u] = vec4(axisV, 0.0f);
    results[o + 6u] = vec4(selfShadowEpsilon(c.p.xyz, c.p.w),
                           facesLight(c.ng.xyz, c.light.xyz) ? 1.0f : 0.0f,
                           insideSpotCone(c.light.xyz, c.axis.xyz, c.light.w) ? 1.0f : 0.0f,
                           mayBeLit(c.ng.xyz, c.light.xyz, true, c.axis.xyz, c.light.w) ? 1.0f
                                                                                      : 0.0f);
    results[o + 7u] = vec4(footprintSample(origin, axisU, axisV, int(i % 32u)), 0.0f);
    float start = footprintRayStart(c.p.xyz, d00, d10, d01);
    int level = creaseLevel(c.p.xyz, normalize(c.ng.xyz), 0.5f * axisU, true, c.q.xyz, c.nq.xyz);
    results[o + 8u] =
        vec4(start, spotRayStartFraction(c.p.xyz, c.axis.xyz, start), float(level), 0.0f);
    clipFootprint(c.p.xyz, ivec4(level, kCreaseSteps, 17, 40), origin, axisU, axisV);
    results[o + 9u] = vec4(origin, 0.0f);
}
