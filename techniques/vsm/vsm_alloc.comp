#version 450
#extension GL_GOOGLE_include_directive : require
// The physical pool's bookkeeping, one mode per dispatch (VSM_ALLOC_*, pc.frame.z). The free
// pages are a stack, and owner[page] names the slot a page holds (+ 1), so that releasing and
// evicting walk the pool's pages and granting walks the listed requests, never the whole page
// table (12 levels of 128^2 slots: nine walks of it took 25 ms at 960x540 on lavapipe). A
// frame: COMPACT, SETTLE, RELEASE, GRANT (coarsest level first: the fallback), SETTLE, GRANT
// (the rest), SETTLE, EVICT (only when pages ran short), GRANT, SETTLE. The pool fit: COMPACT
// counts the pages each step asks for (request bit s), the first SETTLE takes the first step
// whose pages fit the pool, and from then on a slot is asked for when its bit of that step is.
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
layout(std430, set = 0, binding = 16) buffer Owner { uint owner[]; };      // per pool page
layout(std430, set = 0, binding = 17) buffer Requests { uint requests[]; };  // listed slots

void release(uint page) {
    table[owner[page] - 1u] = uvec4(0u);
    owner[page] = 0u;
    freeStack[atomicAdd(state.freeCount, 1u)] = page;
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

bool asked(uint slot) { return ((request[slot] >> state.fitStep) & 1u) != 0u; }

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint mode = pc.frame.z;
    uint slots = pc.pages.y * pc.pages.x * pc.pages.x;
    uint poolPages = pc.pages.z;
    if (mode == VSM_ALLOC_COMPACT) {
        if (i >= slots || request[i] == 0u) return;
        requests[atomicAdd(state.requestCount, 1u)] = i;
        for (uint s = 0u; s < VSM_FIT_STEPS; ++s)
            if (((request[i] >> s) & 1u) != 0u) atomicAdd(state.stepPages[s], 1u);
        return;
    }
    if (mode == VSM_ALLOC_SETTLE) {
        if (i != 0u) return;
        uint granted = min(state.popped, state.freeCount);
        state.shortOfPages = state.popped > state.freeCount ? 1u : 0u;
        state.freeCount -= granted;
        state.popped = 0u;
        uint step = 0u;  // the first step that fits, else the coarsest allowed
        while (step < pc.fit.x && state.stepPages[step] > poolPages) ++step;
        state.fitStep = step;
        state.requested = state.stepPages[step];
        state.clearDraw = uvec4(6u * state.dirtyCount, 1u, 0u, 0u);
        state.renderDraw = uvec4(3u * min(state.pairs, pc.frame.w), 1u, 0u, 0u);
        state.grantDispatch = uvec4((state.requestCount + 63u) / 64u, 1u, 1u, 0u);
        return;
    }
    if (mode == VSM_ALLOC_INIT) {
        if (i >= poolPages) return;
        freeStack[i] = poolPages - 1u - i;  // pops take page 0 first
        owner[i] = 0u;
        if (i == 0u) state.freeCount = poolPages;
        return;
    }
    if (mode == VSM_ALLOC_RELEASE || mode == VSM_ALLOC_EVICT) {
        if (i >= poolPages || owner[i] == 0u) return;
        uint slot = owner[i] - 1u;
        bool wanted = asked(slot);
        if (mode == VSM_ALLOC_EVICT) {
            if (state.shortOfPages == 0u || wanted) return;
            release(i);
            atomicAdd(state.evicted, 1u);
            return;
        }
        ivec2 abs = vsmSlotPage(slot);
        if (pc.frame.y != 0u || ivec2(table[slot].yz) != abs || touchedByMoved(slot, abs)) {
            release(i);
            atomicAdd(state.released, 1u);
        } else if (wanted) {
            atomicAdd(state.cached, 1u);
        }
        return;
    }
    // GRANT: listed request i, of levels [first, end).
    if (i >= state.requestCount) return;
    uint slot = requests[i];
    uint k = slot / (pc.pages.x * pc.pages.x);
    uint first = (pc.frame.w >> 8) & 255u, end = pc.frame.w & 255u;
    if (table[slot].x != 0u || k < first || k >= end || !asked(slot)) return;
    uint n = atomicAdd(state.popped, 1u);
    if (n >= state.freeCount) {
        if ((pc.frame.w & 0x10000u) != 0u) atomicAdd(state.poolShort, 1u);
        return;
    }
    uint phys = freeStack[state.freeCount - 1u - n];
    owner[phys] = slot + 1u;
    table[slot] = uvec4(phys + 1u, uvec2(vsmSlotPage(slot)), pc.frame.x);
    dirty[atomicAdd(state.dirtyCount, 1u)] = slot;
}
