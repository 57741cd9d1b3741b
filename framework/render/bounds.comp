#version 450
// Bounds of the visible samples after a transform (identity: camera-relative bounds; a light
// view matrix: light-space bounds for fitting). Each 16x16 group reduces in shared memory and
// issues one atomic per bound, because per-sample atomics are slow on lavapipe.
// Floats are mapped to uints whose unsigned order matches float order.

layout(local_size_x = 16, local_size_y = 16) in;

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

shared vec3 sMin[256];
shared vec3 sMax[256];
shared uint sCount[256];

uint orderedBits(float f) {
    uint u = floatBitsToUint(f);
    return (u & 0x80000000u) != 0u ? ~u : (u | 0x80000000u);
}

void main() {
    uint lid = gl_LocalInvocationIndex;
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    vec3 lo = vec3(3.0e38), hi = vec3(-3.0e38);
    uint n = 0u;
    if (all(lessThan(uvec2(px), pc.size.xy))) {
        vec4 p = texelFetch(gPosition, px, 0);
        if (p.w > 0.0) {
            vec3 q = (pc.transform * vec4(p.xyz, 1.0)).xyz;
            lo = q;
            hi = q;
            n = 1u;
        }
    }
    sMin[lid] = lo;
    sMax[lid] = hi;
    sCount[lid] = n;
    barrier();
    for (uint s = 128u; s > 0u; s >>= 1) {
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
