#version 450
#extension GL_GOOGLE_include_directive : require
// Culling prepass: light-space depth = the texel's farthest sample depth, 0 where the list is
// empty, so the traversal's early depth test drops fragments that cannot shadow anything.
#include "izb_common.glsl"

layout(std430, set = 0, binding = 0) readonly buffer MaxDepth { uint maxDepth[]; };

void main() {
    uvec2 t = uvec2(gl_FragCoord.xy);
    gl_FragDepth = uintBitsToFloat(maxDepth[t.y * pc.size.x + t.x]);
}
