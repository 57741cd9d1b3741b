#version 450
#extension GL_GOOGLE_include_directive : require
// Caster culling per page: one invocation per scene triangle finds, in every level, the pages
// of its light-space box that were allocated this frame (drawn this frame: table.w = frame) and
// appends a (triangle, slot) pair for each; vsm_render.vert draws the pairs. Pairs beyond the
// buffer are counted (state.pairs), and the host grows the buffer and draws the pages again.
#define VSM_LEVELS_BINDING 0
#include "techniques/vsm/vsm_common.glsl"
#define DRAW_TABLE_INDICES 11
#define DRAW_TABLE_VERTICES 12
#define DRAW_TABLE_DRAWS 13
#include "framework/render/draw_table.glsl"

layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 5) readonly buffer Table { uvec4 table[]; };
layout(std430, set = 0, binding = 6) buffer State {
    VSM_STATE_MEMBERS
} state;
layout(std430, set = 0, binding = 8) readonly buffer Dirty { uint dirty[]; };
layout(std430, set = 0, binding = 10) writeonly buffer Pairs { uvec2 pairs[]; };

vec3 gV[3];  // the triangle, camera-relative

// The window pages [a, b] of the triangle's box in level k; false when it misses the window.
bool pageBox(uint k, out ivec2 a, out ivec2 b) {
    vec2 lo = vec2(3.0e38), hi = vec2(-3.0e38);
    bool behind = false;
    for (int i = 0; i < 3; ++i) {
        vec4 c = levels[k].viewProj * vec4(gV[i], 1.0);
        behind = behind || !(c.w > 0.0);
        vec2 t = (c.xy / c.w * 0.5 + 0.5) * float(pc.size.z);
        lo = min(lo, t);
        hi = max(hi, t);
    }
    int last = int(pc.pages.x) - 1;
    // Behind a spot light: the projection is no bound; every page of the window.
    a = behind ? ivec2(0) : ivec2(floor(lo / float(pc.size.w)));
    b = behind ? ivec2(last) : ivec2(floor(hi / float(pc.size.w)));
    if (any(lessThan(b, ivec2(0))) || any(greaterThan(a, ivec2(last)))) return false;
    a = clamp(a, ivec2(0), ivec2(last));
    b = clamp(b, ivec2(0), ivec2(last));
    return true;
}

uint gTri;  // the triangle's number

void emit(uint slot) {
    uint j = atomicAdd(state.pairs, 1u);
    if (j < uint(pairs.length())) pairs[j] = uvec2(gTri, slot);
}

void main() {
    uint tri = gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * 65535u * 64u;
    uint drawn = state.dirtyCount;
    if (tri >= pc.frame.w || drawn == 0u) return;
    gTri = tri;
    drawTableTriangle(tri, pc.sceneOffset.xyz, gV);
    // The boxes' pages in all levels, against the pages drawn this frame: walk whichever is
    // shorter. Measured reason: llvmpipe ends a loop after 65535 iterations, and a box face
    // over every page of 12 fine levels is 12 x 128^2 pages; pages drawn are at most the pool.
    uint boxPages = 0u;
    for (uint k = 0u; k < vsmLevelCount(); ++k) {
        ivec2 a, b;
        if (pageBox(k, a, b)) boxPages += uint((b.x - a.x + 1) * (b.y - a.y + 1));
    }
    if (boxPages > drawn) {
        uint p2 = pc.pages.x * pc.pages.x;
        uint boxLevel = 0xffffffffu;
        ivec2 a = ivec2(0), b = ivec2(-1);
        for (uint d = 0u; d < drawn; ++d) {
            uint slot = dirty[d];
            uint k = slot / p2;
            if (k != boxLevel) {  // dirty pages come level by level: few recomputations
                boxLevel = k;
                if (!pageBox(k, a, b)) b = ivec2(-1);
            }
            ivec2 page = ivec2(table[slot].yz) - levels[k].window.xy;
            if (all(greaterThanEqual(page, a)) && all(lessThanEqual(page, b))) emit(slot);
        }
        return;
    }
    for (uint k = 0u; k < vsmLevelCount(); ++k) {
        ivec2 a, b;
        if (!pageBox(k, a, b)) continue;
        ivec2 w = levels[k].window.xy;
        for (int y = a.y; y <= b.y; ++y) {
            for (int x = a.x; x <= b.x; ++x) {
                uint slot = vsmSlot(k, w + ivec2(x, y));
                if (table[slot].w == pc.frame.x && table[slot].x != 0u) emit(slot);
            }
        }
    }
}
