#version 450
#extension GL_GOOGLE_include_directive : require
// Hot-spot reprojection, step 1 of 2: the coarse count. Every sample the build will insert is
// counted in its texel of layer 0's grid, at the shadow-ray origin the build projects, and
// each tile of the grid (pc.layer: x tile side in texels, y tiles per row) keeps the longest
// list it will hold: the count a texel reached. Long lists are where the traversal walks
// longest (and where a shadow map of this grid aliases worst).
#include "izb_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) buffer Route {
    IZB_ROUTE_HEADER_MEMBERS
    uint tileLongest[];
} route;  // izb_layers.glsl's Route, cleared to 0 before this pass
layout(std430, set = 0, binding = 4) buffer TexelCount { uint texelCount[]; };  // cleared to 0

#define IZB_LAYERED 0
#include "izb_layers.glsl"  // binding 0: layer 0's transform (the fitted grid)
#include "izb_insert.glsl"

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.y || px.y >= pc.size.z) return;
    IzbSample s = izbClassify(ivec2(px));
    if (!s.inserted) return;
    int tile = izbHotTile(s.origin, uint(pc.layer.x), uint(pc.layer.y));
    if (tile < 0) return;
    uint length = atomicAdd(texelCount[s.texel], 1u) + 1u;
    atomicMax(route.tileLongest[tile], length);
}
