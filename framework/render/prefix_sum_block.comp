#version 450
// One level of the multi-level exclusive scan (prefix_sum.cpp drives the levels). Each group
// scans one block of BLOCK values into dst and writes the block's total to sums for the next
// level: every invocation scans PER consecutive values serially, the WG per-invocation totals
// are scanned in shared memory, and each invocation adds its offset while writing out.
//
// Shaped for lavapipe (the CPU driver that runs this): it executes a group as SIMD chunks of 8
// invocations and every buffer or shared access as a loop over the 8 lanes, one loop per vec4
// rather than per component. So values move as uvec4 (4x fewer lane loops), stay in registers
// between the load and the store, and few invocations with long runs keep the shared-memory
// part small. Measured on lavapipe: 2.3x faster than 256 invocations x 16 scalar values.
//
// The output has count + 1 values: the input is read as if padded with zeros, so dst[count]
// gets the last block's sum, which becomes the grand total once the add pass has applied the
// block offsets. A count that is a multiple of BLOCK thus gets one extra block, holding just
// dst[count]. Sums wrap modulo 2^32 (uint arithmetic).
//
// A dispatch scans blocks firstBlock.. and sees windows of the input and the output starting at
// block firstBlock (maxStorageBufferRange may be as small as 128 MiB: 32M values), so indices
// into src and dst are relative to the window, counts and sums global.

#extension GL_EXT_control_flow_attributes : require

// Must match kPrefixSumBlock in prefix_sum.h and prefix_sum_add.comp.
#define WG 64u
#define PER 128u
#define BLOCK (WG * PER)
// The WG totals are scanned as WG / ROW rows of ROW.
#define ROW 8u

layout(local_size_x = 64) in;

// The input and the output are bound twice: as uvec4 for whole runs, as uint for the tail
// (a vec4 access must lie entirely inside the buffer, whose size need not be a multiple of 16).
layout(std430, set = 0, binding = 0) readonly buffer Src4 { uvec4 v[]; } src4;
layout(std430, set = 0, binding = 1) writeonly buffer Dst4 { uvec4 v[]; } dst4;
layout(std430, set = 0, binding = 2) writeonly buffer Sums { uint v[]; } sums;
layout(std430, set = 0, binding = 3) readonly buffer Src { uint v[]; } src;
layout(std430, set = 0, binding = 4) writeonly buffer Dst { uint v[]; } dst;

layout(push_constant) uniform ScanPush {
    uint count;       // input values; count + 1 outputs
    uint firstBlock;  // of this dispatch, where the windows start
    uint writeSums;   // 0 on the last level (one block): there is nothing to propagate
    uint pad;
} pc;

// One padding slot per row so that the row scanners below hit distinct banks on a real GPU.
shared uint sPartial[WG + WG / ROW];
shared uint sRow[WG / ROW + 1u];

uint padded(uint i) {
    return i + i / ROW;
}

void main() {
    uint block = pc.firstBlock + gl_WorkGroupID.x;
    uint lid = gl_LocalInvocationIndex;
    uint base = block * BLOCK + lid * PER;     // global index of this invocation's run
    uint window = pc.firstBlock * BLOCK;      // global index of src[0] and dst[0]
    uint base4 = (base - window) / 4u;        // the run in uvec4s of the window
    bool whole = base + PER <= pc.count;

    uint total = 0u;
    uvec4 v[PER / 4u];
    if (whole) {
        [[unroll]] for (uint j = 0u; j < PER / 4u; ++j) {
            v[j] = src4.v[base4 + j];
            total += v[j].x + v[j].y + v[j].z + v[j].w;
        }
    } else {
        for (uint i = base; i < pc.count; ++i) total += src.v[i - window];  // the tail, if any
    }

    // Exclusive scan of the invocation totals: ROW invocations scan a row each, one scans the
    // row sums. Serial, but three barriers instead of 2 log2(WG) for a log-step scan.
    sPartial[padded(lid)] = total;
    barrier();
    if (lid < WG / ROW) {
        uint s = 0u;
        for (uint j = 0u; j < ROW; ++j) {
            uint i = lid * (ROW + 1u) + j;  // padded(lid * ROW + j)
            uint x = sPartial[i];
            sPartial[i] = s;
            s += x;
        }
        sRow[lid] = s;
    }
    barrier();
    if (lid == 0u) {
        uint s = 0u;
        for (uint j = 0u; j < WG / ROW; ++j) {
            uint x = sRow[j];
            sRow[j] = s;
            s += x;
        }
        sRow[WG / ROW] = s;
    }
    barrier();
    uint prefix = sRow[lid / ROW] + sPartial[padded(lid)];

    if (whole) {
        [[unroll]] for (uint j = 0u; j < PER / 4u; ++j) {
            uvec4 x = v[j];
            uvec4 o;
            o.x = prefix;
            o.y = o.x + x.x;
            o.z = o.y + x.y;
            o.w = o.z + x.z;
            prefix = o.w + x.w;
            dst4.v[base4 + j] = o;
        }
    } else if (base <= pc.count) {
        // The tail run also holds output `count`. Only it writes that one: a whole run ending
        // at count must not, as the next block (zero-based there) may be the owner.
        for (uint i = base; i < pc.count; ++i) {
            uint x = src.v[i - window];
            dst.v[i - window] = prefix;
            prefix += x;
        }
        dst.v[pc.count - window] = prefix;
    }
    if (lid == 0u && pc.writeSums != 0u) sums.v[block] = sRow[WG / ROW];
}
