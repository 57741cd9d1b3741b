#version 450
#extension GL_GOOGLE_include_directive : require
// Statistics (param izb.stats): list length per light texel, walked after the build and
// before the traversal unlinks anything. One invocation per texel; the group reduces in shared
// memory first, because per-texel atomics are expensive on lavapipe.
#include "izb_common.glsl"

layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) readonly buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 1) readonly buffer Nodes { uint next[]; };
layout(std430, set = 0, binding = 2) buffer Stats {
    uint samples;      // nodes in all lists = samples inserted
    uint nonEmpty;     // texels with a list
    uint maxLength;
    uint pad;
    uint histogram[16];  // bin b: lengths in [2^b, 2^(b+1)), bin 15 open-ended
} stats;

shared uint sSum[64];
shared uint sMax[64];
shared uint sNonEmpty[64];

void main() {
    uint texel = gl_GlobalInvocationID.x;
    uint grid = pc.size.x;
    uint length = 0u;
    if (texel < grid * grid) {
        // Bounded by the pixel count: a list cannot hold a node twice.
        uint cur = head[texel];
        uint limit = pc.size.y * pc.size.z;
        while (cur != IZB_EMPTY && length < limit) {
            ++length;
            cur = next[cur - 1u];
        }
        if (length > 0u) atomicAdd(stats.histogram[min(findMSB(length), 15)], 1u);
    }
    uint lid = gl_LocalInvocationIndex;
    sSum[lid] = length;
    sMax[lid] = length;
    sNonEmpty[lid] = length > 0u ? 1u : 0u;
    barrier();
    for (uint s = 32u; s > 0u; s >>= 1) {
        if (lid < s) {
            sSum[lid] += sSum[lid + s];
            sMax[lid] = max(sMax[lid], sMax[lid + s]);
            sNonEmpty[lid] += sNonEmpty[lid + s];
        }
        barrier();
    }
    if (lid == 0u && sSum[0] > 0u) {
        atomicAdd(stats.samples, sSum[0]);
        atomicAdd(stats.nonEmpty, sNonEmpty[0]);
        atomicMax(stats.maxLength, sMax[0]);
    }
}
