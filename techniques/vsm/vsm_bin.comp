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
layout(std430, set = 0, binding = 10) writeonly buffer Pairs { uvec2 pairs[]; };

void main() {
    uint tri = gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * 65535u * 64u;
    if (tri >= pc.frame.w || state.dirtyCount == 0u) return;
    vec3 v[3];
    drawTableTriangle(tri, pc.sceneOffset.xyz, v);
    uint capacity = uint(pairs.length());
    int last = int(pc.pages.x) - 1;
    for (uint k = 0u; k < vsmLevelCount(); ++k) {
        vec2 lo = vec2(3.0e38), hi = vec2(-3.0e38);
        bool behind = false;
        for (int i = 0; i < 3; ++i) {
            vec4 c = levels[k].viewProj * vec4(v[i], 1.0);
            behind = behind || !(c.w > 0.0);
            vec2 t = (c.xy / c.w * 0.5 + 0.5) * float(pc.size.z);
            lo = min(lo, t);
            hi = max(hi, t);
        }
        // Behind a spot light: the projection is no bound; every page of the window.
        ivec2 a = behind ? ivec2(0) : ivec2(floor(lo / float(pc.size.w)));
        ivec2 b = behind ? ivec2(last) : ivec2(floor(hi / float(pc.size.w)));
        if (any(lessThan(b, ivec2(0))) || any(greaterThan(a, ivec2(last)))) continue;
        a = clamp(a, ivec2(0), ivec2(last));
        b = clamp(b, ivec2(0), ivec2(last));
        ivec2 w = levels[k].window.xy;
        for (int y = a.y; y <= b.y; ++y) {
            for (int x = a.x; x <= b.x; ++x) {
                uint slot = vsmSlot(k, w + ivec2(x, y));
                if (table[slot].w != pc.frame.x || table[slot].x == 0u) continue;
                uint j = atomicAdd(state.pairs, 1u);
                if (j < capacity) pairs[j] = uvec2(tri, slot);
            }
        }
    }
}
