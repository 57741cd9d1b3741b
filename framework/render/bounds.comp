#version 450
// Bounds of the visible samples after a transform (identity: camera-relative bounds; a light
// view matrix: light-space bounds for fitting). Each group reduces in shared memory and issues
// one atomic per bound, because per-sample atomics are slow on lavapipe.
// Floats are mapped to uints whose unsigned order matches float order.

// 8x8 invocations, each reducing a 4x4 block of pixels serially (a group covers 32x32): on
// lavapipe every barrier switches all of a group's invocations, so fewer, fuller groups are
// several times faster than one pixel per invocation.
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D gPosition;
layout(std430, set = 0, binding = 1) buffer Bounds {
    uint minBits[3];
    uint maxBits[3];
    uint count;
    uint pad;
} bounds;

layout(push_constant) uniform BoundsPush {
    mat4 transform;
    uvec4 size;
} pc;

shared vec3 sMin[64];
shared vec3 sMax[64];
shared uint sCount[64];

uint orderedBits(float f) {
    uint u = floatBitsToUint(f);
    return (u & 0x80000000u) != 0u ? ~u : (u | 0x80000000u);
}

void main() {
    uint lid = gl_LocalInvocationIndex;
    ivec2 base = ivec2(gl_GlobalInvocationID.xy) * 4;
    vec3 lo = vec3(3.0e38), hi = vec3(-3.0e38);
    uint n = 0u;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            ivec2 px = base + ivec2(x, y);
            if (any(greaterThanEqual(uvec2(px), pc.size.xy))) continue;
            vec4 p = texelFetch(gPosition, px, 0);
            if (p.w > 0.0) {
                vec3 q = (pc.transform * vec4(p.xyz, 1.0)).xyz;
                lo = min(lo, q);
                hi = max(hi, q);
                ++n;
            }
        }
    }
    sMin[lid] = lo;
    sMax[lid] = hi;
    sCount[lid] = n;
    barrier();
    for (uint s = 32u; s > 0u; s >>= 1) {
        if (lid < s) {
            sMin[lid] = min(sMin[lid], sMin[lid + s]);
            sMax[lid] = max(sMax[lid], sMax[lid + s]);
            sCount[lid] += sCount[lid + s];
        }
        barrier();
    }
    if (lid == 0u && sCount[0] > 0u) {
        for (int i = 0; i < 3; ++i) {
            atomicMin(bounds.minBits[i], orderedBits(sMin[0][i]));
            atomicMax(bounds.maxBits[i], orderedBits(sMax[0][i]));
        }
        atomicAdd(bounds.count, sCount[0]);
    }
}
