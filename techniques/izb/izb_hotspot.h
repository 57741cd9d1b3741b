#pragma once
// Hot-spot reprojection (izb.hotspot, as NVIDIA's hybrid frustum-traced shadows): a count of
// the samples per texel of the fitted grid, kept per tile as the tile's longest list, finds
// where the lists will be long, and a second grid (layer 1) with a projection cropped to
// those tiles takes their samples. The IZB
// stays exact: each sample is in exactly one layer, every layer is traversed by every
// occluder that can reach it, and the per-sample test does not depend on the projection.

#include "techniques/izb/izb_pipelines.h"

namespace shadowlab::izb {

// Tiles per grid row: coarse enough for a cheap count, fine enough to isolate a hot spot.
inline constexpr uint32_t kHotspotTilesPerRow = 64;
// Layer 1 reaches this many of layer 0's texels beyond the hot tiles.
inline constexpr float kHotspotMarginTexels = 2.0f;

struct HotspotLayers {
    graph::BufferHandle xforms;  // 2 LightXform: the fitted grid and the cropped one
    graph::BufferHandle route;   // IzbRouteHeader + the longest list per tile
    graph::BufferHandle found;   // uint[4]: layer activity (2), hot tiles, zoom (float bits)
};

// threshold: the list length that makes a tile hot. f.xform: layer 0's transform; pipes:
// with the hot-spot pipelines. Passes `izb.hotspot.*`.
HotspotLayers addHotspot(IzbFrame& f, const IzbPipelines& pipes, float threshold);

// Tile side in texels and tiles per row for a grid (tiles cover the grid).
glm::uvec2 hotspotTiling(uint32_t grid);

}  // namespace shadowlab::izb
