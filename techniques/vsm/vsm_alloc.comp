#version 450
#extension GL_GOOGLE_include_directive : require
// The physical pool's bookkeeping, one mode per dispatch (VSM_ALLOC_*, pc.frame.z), one
// invocation per page-table slot (per pool page for INIT, one for SETTLE). The free pages are
// a stack; a frame's order is RELEASE, GRANT (coarsest level first: the fallback), SETTLE,
// GRANT (the rest), SETTLE, EVICT (only when pages ran short), GRANT, SETTLE.
#define VSM_LEVELS_BINDING 0
#include "techniques/vsm/vsm_common.glsl"

layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 3) readonly buffer Request { uint request[]; };
// Per slot: physical page + 1 (0: none), the absolute page it holds, the frame it was drawn.
layout(std430, set = 0, binding = 5) buffer Table { uvec4 table[]; };
layout(std430, set = 0, binding = 6) buffer State {
    VSM_STATE_MEMBERS
} state;
layout(std430, set = 0, binding = 7) buffer Free { uint freeStack[]; };
layout(std430, set = 0, binding = 8) buffer Dirty { uint dirty[]; };
// Boxes of casters that moved since the last frame, in world light-space xy (min, max), and
// their count in moved[0].x; pages overlapping one are drawn again.
layout(std430, set = 0, binding = 9) readonly buffer Moved { vec4 moved[]; };

void release(uint slot) {
    uint i = atomicAdd(state.freeCount, 1u);
    freeStack[i] = table[slot].x - 1u;
    table[slot] = uvec4(0u);
}

bool touchedByMoved(uint slot, ivec2 abs) {
    uint k = slot / (pc.pages.x * pc.pages.x);
    float side = levels[k].texel.x * float(pc.size.w);  // world size of a page
    if (!(side > 0.0)) return uint(moved[0].x) > 0u;    // a spot: any motion
    vec2 lo = vec2(abs) * side, hi = lo + side;
    for (uint b = 1u; b <= uint(moved[0].x); ++b)
        if (all(lessThanEqual(moved[b].xy, hi)) && all(lessThanEqual(lo, moved[b].zw))) return true;
    return false;
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint mode = pc.frame.z;
    uint slots = pc.pages.y * pc.pages.x * pc.pages.x;
    if (mode == VSM_ALLOC_INIT) {
        if (i >= pc.pages.z) return;
        freeStack[i] = pc.pages.z - 1u - i;  // pops take page 0 first
        if (i == 0u) state.freeCount = pc.pages.z;
        return;
    }
    if (mode == VSM_ALLOC_SETTLE) {
        if (i != 0u) return;
        uint granted = min(state.popped, state.freeCount);
        state.pad0 = state.popped > state.freeCount ? 1u : 0u;  // ran short: EVICT next
        state.freeCount -= granted;
        state.popped = 0u;
        state.clearDraw = uvec4(6u * state.dirtyCount, 1u, 0u, 0u);
        state.renderDraw = uvec4(3u * min(state.pairs, pc.frame.w), 1u, 0u, 0u);
        return;
    }
    if (i >= slots) return;
    bool asked = request[i] != 0u;
    if (mode == VSM_ALLOC_RELEASE) {
        if (asked) atomicAdd(state.requested, 1u);
        if (table[i].x == 0u) return;
        ivec2 abs = vsmSlotPage(i);
        bool stale = pc.frame.y != 0u || ivec2(table[i].yz) != abs || touchedByMoved(i, abs);
        if (stale) {
            release(i);
            atomicAdd(state.released, 1u);
        } else if (asked) {
            atomicAdd(state.cached, 1u);
        }
        return;
    }
    if (mode == VSM_ALLOC_EVICT) {
        if (state.pad0 == 0u || asked || table[i].x == 0u) return;
        release(i);
        atomicAdd(state.evicted, 1u);
        return;
    }
    // GRANT: levels [frame.w >> 8, frame.w & 255); bit 16: count what finds no page.
    uint k = i / (pc.pages.x * pc.pages.x);
    uint first = (pc.frame.w >> 8) & 255u, end = pc.frame.w & 255u;
    if (!asked || table[i].x != 0u || k < first || k >= end) return;
    uint n = atomicAdd(state.popped, 1u);
    if (n >= state.freeCount) {
        if ((pc.frame.w & 0x10000u) != 0u) atomicAdd(state.poolShort, 1u);
        return;
    }
    uint phys = freeStack[state.freeCount - 1u - n];
    table[i] = uvec4(phys + 1u, uvec2(vsmSlotPage(i)), pc.frame.x);
    dirty[atomicAdd(state.dirtyCount, 1u)] = i;
}
