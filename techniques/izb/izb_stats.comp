#version 450
#extension GL_GOOGLE_include_directive : require
// Statistics (izb.stats): the list length of every light texel, taken after the build and
// before the traversal unlinks anything: summed, histogrammed and written to the
// `list_length` debug image. One invocation per texel; the group reduces in shared memory
// first, because per-texel global atomics are expensive on lavapipe.
#include "izb_common.glsl"

layout(local_size_x = 64) in;
// linked: head + next; compact: offsets (grid^2 + 1) bound at 0 and 1.
layout(std430, set = 0, binding = 0) readonly buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 1) readonly buffer Nodes { uint next[]; };
layout(std430, set = 0, binding = 2) buffer Stats {
    IZB_LIST_STATS_MEMBERS
} stats;
layout(set = 0, binding = 3, r32f) uniform writeonly image2D listLength;

shared uint sSum[64];
shared uint sMax[64];
shared uint sNonEmpty[64];
shared uint sHistogram[16];

#include "izb_list_length.glsl"

void main() {
    // One dispatch row per texel row: grid^2 / 64 groups in one dimension would exceed the
    // 65535 limit from grid 2048 up.
    uint grid = pc.size.x;
    uint x = gl_GlobalInvocationID.x;
    uint texel = gl_WorkGroupID.y * grid + x;
    uint lid = gl_LocalInvocationIndex;
    if (lid < 16u) sHistogram[lid] = 0u;
    barrier();
    uint length = 0u;
    if (x < grid) {
        length = listLengthOf(texel);
        if (length > 0u) atomicAdd(sHistogram[min(findMSB(length), 15)], 1u);
        // With layers (fit = cascades) the image shows layer 0, the nearest.
        if (pc.layer.z == 0.0)
            imageStore(listLength, ivec2(texel % grid, texel / grid), vec4(float(length)));
    }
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
    if (lid < 16u && sHistogram[lid] > 0u) atomicAdd(stats.histogram[lid], sHistogram[lid]);
    if (lid == 0u && sSum[0] > 0u) {
        atomicAdd(stats.samples, sSum[0]);
        atomicAdd(stats.nonEmpty, sNonEmpty[0]);
        atomicMax(stats.maxLength, sMax[0]);
    }
}
