#version 450
#extension GL_GOOGLE_include_directive : require
// The casters, drawn into the pages allocated this frame: vertex 3j + c is corner c of pair j
// (triangle, slot) from vsm_bin.comp. The level's clip position is moved into the page's tile
// of the pool atlas (an affine map of clip x, y, so it holds for a spot's perspective), and
// four clip distances cut the triangle to the tile: a caster never writes another page.
#define VSM_LEVELS_BINDING 0
#include "techniques/vsm/vsm_common.glsl"
#define DRAW_TABLE_INDICES 11
#define DRAW_TABLE_VERTICES 12
#define DRAW_TABLE_DRAWS 13
#include "framework/render/draw_table.glsl"

layout(std430, set = 0, binding = 5) readonly buffer Table { uvec4 table[]; };
layout(std430, set = 0, binding = 10) readonly buffer Pairs { uvec2 pairs[]; };

#if ALPHA_TEST
// Alpha-tested casters: the vertex's UV and material for light_depth_alpha.frag, the shadow
// map's alpha test (one lookup per texel).
#include "framework/render/alpha_interface.h"
layout(std430, set = 0, binding = 3) readonly buffer AlphaVertices { AlphaVertex alphaVertices[]; };
layout(location = 0) out vec2 outUv;
layout(location = 1) flat out uint outMaterial;
#endif

out gl_PerVertex {
    vec4 gl_Position;
    float gl_ClipDistance[4];
};

// The atlas clip position of window texel coordinates scaled by w (clip.xy * 0.5 + 0.5 * w,
// times the virtual size), with `shift` texels (tile - page origin) moved, and tile bounds.
void main() {
    uvec2 pair = pairs[uint(gl_VertexIndex) / 3u];
    uint idx[3];
    drawTableVertices(pair.x, idx);
    uint vertex = idx[uint(gl_VertexIndex) % 3u];
#if ALPHA_TEST
    outUv = alphaVertices[vertex].uv;
    outMaterial = alphaVertices[vertex].material;
#endif
    uint slot = pair.y;
    uint k = slot / (pc.pages.x * pc.pages.x);
    uvec4 e = table[slot];
    ivec2 windowPage = ivec2(e.yz) - levels[k].window.xy;
    uint phys = e.x - 1u;
    vec2 tile = vec2(phys % pc.pages.w, phys / pc.pages.w);
    float page = float(pc.size.w);
    float atlas = float(pc.pages.w) * page;
    vec4 c = levels[k].viewProj * vec4(drawTablePosition(vertex, pc.sceneOffset.xyz), 1.0);
    // Window texels (times w), moved to the tile, then to atlas clip space.
    vec2 texel = (c.xy * 0.5 + 0.5 * c.w) * float(pc.size.z) + (tile - vec2(windowPage)) * page * c.w;
    vec2 xy = texel / atlas * 2.0 - c.w;
    gl_Position = vec4(xy, c.z, c.w);
    vec2 lo = tile * page / atlas * 2.0 - 1.0, hi = (tile + 1.0) * page / atlas * 2.0 - 1.0;
    gl_ClipDistance[0] = xy.x - lo.x * c.w;
    gl_ClipDistance[1] = hi.x * c.w - xy.x;
    gl_ClipDistance[2] = xy.y - lo.y * c.w;
    gl_ClipDistance[3] = hi.y * c.w - xy.y;
}
