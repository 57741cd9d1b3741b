#version 450
#extension GL_GOOGLE_include_directive : require
// izb.work's per-pixel view (1 spp, debug image `pixel_warp_steps`): each sample's share of the
// warp-model cost of the warp tile its list lies in, that tile's cost over the nodes its lists
// hold. Summed over the pixels it gives simt_steps_w32 (a tile with cost has nodes).
#include "izb_common.glsl"
#include "techniques/izb/izb_work.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) readonly buffer TileCost { uint tileCost[]; };
layout(std430, set = 0, binding = 4) readonly buffer TileNodes { uint tileNodes[]; };
layout(set = 0, binding = 5, r32f) uniform writeonly image2D pixelWarpSteps;
#define IZB_ROUTE_BINDING 6
#include "izb_layers.glsl"

#include "izb_insert.glsl"

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.y || px.y >= pc.size.z) return;
    uint layer = izbRoutePixel(ivec2(px));
    izbUseLayer(layer);
    IzbSample s = izbClassify(ivec2(px));
    float share = 0.0;
    if (s.inserted) {
        uint grid = pc.size.x;
        uint tilesX = (grid + kIzbWarpTileW - 1u) / kIzbWarpTileW;
        uint tilesY = (grid + kIzbWarpTileH - 1u) / kIzbWarpTileH;
        uvec2 t = uvec2(s.texel % grid, s.texel / grid);
        uint tile = layer * tilesX * tilesY + (t.y / kIzbWarpTileH) * tilesX + t.x / kIzbWarpTileW;
        uint nodes = tileNodes[tile];
        share = nodes > 0u ? float(tileCost[tile]) / float(nodes) : 0.0;
    }
    imageStore(pixelWarpSteps, ivec2(px), vec4(share));
}
