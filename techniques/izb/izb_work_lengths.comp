#version 450
#extension GL_GOOGLE_include_directive : require
// izb.work, before the traversal: the length of every texel's list as built (the traversal's
// counts use it: izb_work.glsl), and the nodes per warp tile (the per-pixel view's
// denominator, izb_work_pixels.comp). One invocation per texel, one dispatch row per texel row,
// one z slice per layer.
#include "izb_common.glsl"
#include "techniques/izb/izb_work.h"

layout(local_size_x = 64) in;
// linked: head + next; compact: offsets (grid^2 + 1) bound at 0 and 1.
layout(std430, set = 0, binding = 0) readonly buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 1) readonly buffer Nodes { uint next[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Lengths { uint listLength[]; };
layout(std430, set = 0, binding = 3) buffer TileNodes { uint tileNodes[]; };  // cleared to 0

#include "izb_list_length.glsl"

void main() {
    uint grid = pc.size.x;
    uint x = gl_GlobalInvocationID.x;
    if (x >= grid) return;
    uint y = gl_WorkGroupID.y, layer = gl_WorkGroupID.z;
    uint texel = layer * grid * grid + y * grid + x;
    uint length = listLengthOf(texel);
    if ((pc.size.w & IZB_FLAG_COMPACT) == 0u) listLength[texel] = length;
    uint tilesX = (grid + kIzbWarpTileW - 1u) / kIzbWarpTileW;
    uint tilesY = (grid + kIzbWarpTileH - 1u) / kIzbWarpTileH;
    uint tile = layer * tilesX * tilesY + (y / kIzbWarpTileH) * tilesX + x / kIzbWarpTileW;
    if (length > 0u) atomicAdd(tileNodes[tile], length);
}
