#version 450
#extension GL_GOOGLE_include_directive : require
// SDSM splits: the practical scheme (lambda log + (1 - lambda) uniform, as
// cascade_layout.cpp's splitDistances) over the visible samples' view-depth range, from
// render::BoundsPass's reduction of dot(p, forward) (its x). No visible sample: the host's
// splits stay.
#include "framework/render/cascade_set.glsl"

layout(local_size_x = 1) in;
layout(std430, set = 0, binding = 0) buffer Set { CascadeSet set; };
layout(std430, set = 0, binding = 1) readonly buffer Bounds {
    uint minBits[3];
    uint maxBits[3];
    uint count;
    uint pad;
} bounds;

void main() {
    if (bounds.count == 0u) return;
    float lo = fromOrderedBits(bounds.minBits[0]), hi = fromOrderedBits(bounds.maxBits[0]);
    float near = max(lo, cascadeSplit(set, 0));
    float far = max(hi, near * 1.001);
    int n = int(set.info.x);
    float lambda = set.params.x;
    for (int i = 0; i <= n; ++i) {
        float t = float(i) / float(n);
        float v = lambda * near * pow(far / near, t) + (1.0 - lambda) * (near + (far - near) * t);
        if (i == 0) v = near;
        if (i == n) v = far;
        set.splits[i >> 2][i & 3] = v;
    }
}
