#version 450
// Down-sweep of the multi-level exclusive scan: adds the scanned block sums of the next level
// to every value of this level's blocks (count + 1 values: the total included). One group per
// block, so the offset is one uniform load; block 0 adds 0 and is not dispatched (the first
// dispatch starts at block 1). As in prefix_sum_block.comp, a dispatch sees a window of data
// starting at its first block, and values move as uvec4, which lavapipe handles in one lane
// loop instead of four.

#extension GL_EXT_control_flow_attributes : require

// BLOCK must match prefix_sum_block.comp and kPrefixSumBlock in prefix_sum.h.
#define BLOCK 8192u
#define WG 256u
#define PER (BLOCK / WG)

layout(local_size_x = 256) in;

layout(std430, set = 0, binding = 0) buffer Data4 { uvec4 v[]; } data4;
layout(std430, set = 0, binding = 1) readonly buffer Offsets { uint v[]; } offsets;
// The same buffer as Data4, for the tail that a whole uvec4 would overrun.
layout(std430, set = 0, binding = 2) buffer Data { uint v[]; } data;

layout(push_constant) uniform AddPush {
    uint count;       // this level's input values: data holds count + 1
    uint firstBlock;  // of this dispatch, where the window starts
    uint pad0;
    uint pad1;
} pc;

void main() {
    uint block = pc.firstBlock + gl_WorkGroupID.x;
    uint offset = offsets.v[block];
    uint base = block * BLOCK + gl_LocalInvocationIndex * PER;
    uint window = pc.firstBlock * BLOCK;
    if (base + PER <= pc.count + 1u) {
        uint base4 = (base - window) / 4u;
        [[unroll]] for (uint j = 0u; j < PER / 4u; ++j) data4.v[base4 + j] += offset;
    } else {
        for (uint i = base; i <= pc.count; ++i) data.v[i - window] += offset;
    }
}
