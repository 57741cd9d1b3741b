#version 450
#extension GL_GOOGLE_include_directive : require
// The light projection fitted tightly around the light-view bounds of the visible samples, on
// the GPU from render::BoundsPass's result (no readback). The closed form is view::fitToBounds'
// (framework/view/light_space.h) for a directional light, plus a margin of whole texels in x
// and y (points lifted off the samples, or filter taps around them, must stay inside).
#include "framework/render/light_xform.glsl"

layout(local_size_x = 1) in;
layout(std430, set = 0, binding = 0) readonly buffer Bounds {
    uint minBits[3];
    uint maxBits[3];
    uint count;
    uint pad;
} bounds;
layout(std430, set = 0, binding = 1) writeonly buffer Xform { LightXform xform; };
// viewProj holds the light's view matrix (hostLightXform with viewOnly).
layout(std430, set = 0, binding = 2) readonly buffer Base { LightXform base; };

#include "framework/render/render_interface.h"
layout(push_constant) uniform Push {
    FIT_PUSH_MEMBERS
} pc;

float decodeOrdered(uint bits) {
    return uintBitsToFloat((bits & 0x80000000u) != 0u ? (bits & 0x7fffffffu) : ~bits);
}

void main() {
    // No visible sample: nothing will read the map, any invertible transform does.
    xform = base;
    if (bounds.count == 0u) return;
    vec3 lo = vec3(decodeOrdered(bounds.minBits[0]), decodeOrdered(bounds.minBits[1]),
                   decodeOrdered(bounds.minBits[2]));
    vec3 hi = vec3(decodeOrdered(bounds.maxBits[0]), decodeOrdered(bounds.maxBits[1]),
                   decodeOrdered(bounds.maxBits[2]));
    vec3 magnitude = max(vec3(1.0), max(abs(lo), abs(hi)));
    vec3 ext = max(hi - lo, 1e-5 * magnitude);  // view::kMinExtent
    vec3 c = 0.5 * (lo + hi);
    lo = c - 0.5 * ext;
    hi = c + 0.5 * ext;
    // m texels of margin on a map of r texels: the extent e grows to e * r / (r - 2m), so the
    // margin is whole texels of the final map.
    float r = float(pc.resolution), m = min(pc.marginTexels, 0.25 * r);
    vec2 margin = (hi.xy - lo.xy) * m / (r - 2.0 * m);
    lo.xy -= margin;
    hi.xy += margin;
    float n = -hi.z, f = -lo.z;
    mat4 proj = mat4(1.0);
    proj[0][0] = 2.0 / (hi.x - lo.x);
    proj[1][1] = -2.0 / (hi.y - lo.y);
    proj[2][2] = -1.0 / (f - n);
    proj[3][0] = -(hi.x + lo.x) / (hi.x - lo.x);
    proj[3][1] = (hi.y + lo.y) / (hi.y - lo.y);
    proj[3][2] = -n / (f - n);
    xform.viewProj = proj * base.viewProj;
}
