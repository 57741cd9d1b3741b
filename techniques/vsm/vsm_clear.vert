#version 450
#extension GL_GOOGLE_include_directive : require
// The pages allocated this frame cleared to the far depth before their casters are drawn:
// vertex 6d + c is corner c of a quad over the tile of dirty page d, drawn at depth 1 with the
// compare ALWAYS. Quads on whole texel edges cover exactly the tile's texels.
#define VSM_LEVELS_BINDING 0
#include "techniques/vsm/vsm_common.glsl"

layout(std430, set = 0, binding = 5) readonly buffer Table { uvec4 table[]; };
layout(std430, set = 0, binding = 8) readonly buffer Dirty { uint dirty[]; };

void main() {
    uint d = uint(gl_VertexIndex) / 6u, c = uint(gl_VertexIndex) % 6u;
    uint phys = table[dirty[d]].x - 1u;
    vec2 tile = vec2(phys % pc.pages.w, phys / pc.pages.w);
    // Two triangles: (0,0) (1,0) (0,1), (1,0) (1,1) (0,1).
    const vec2 corners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(0, 1), vec2(1, 0), vec2(1, 1),
                                   vec2(0, 1));
    vec2 xy = (tile + corners[c]) / float(pc.pages.w) * 2.0 - 1.0;
    gl_Position = vec4(xy, 1.0, 1.0);
}
