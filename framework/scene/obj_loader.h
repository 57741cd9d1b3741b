#pragma once
// Wavefront OBJ to the flat world-space scene model (via tinyobjloader).

#include <filesystem>

#include "framework/scene/load.h"

namespace shadowlab::scene {

// Positions, and normals where every corner of a (shape, material) group has one (otherwise
// generated); polygons triangulated as fans. One Mesh per (shape, material); .mtl diffuse
// colour and dissolve become the material's baseColor / baseAlpha (d < 1: BLEND). Not yet
// spatially sorted.
// Alpha textures: a material's `map_d` image (PNG, JPEG, TGA, BMP... by stb_image; its first
// channel is the alpha, per the MTL spec; `-imfchan` is not read) makes it MASK at cutoff 0.5,
// alpha = d x texture, wrap Repeat (Clamp with `-clamp on`), and its meshes get per-vertex UVs
// from `vt`, with v flipped (uv = (u, 1 - v): OBJ's v points up the image, AlphaTexture row 0
// is at v = 0); corners without a `vt` get (0, 0). A map_d path is relative to the model's
// folder and may not leave it (path_safety.h); one that does, or that cannot be read or
// decoded, is not used: the material keeps its d alpha and stats.texturesMissing counts it,
// once per path.
Scene loadObj(const std::filesystem::path& file, const ModelPlacement& placement = {},
              const LoadOptions& options = {});

}  // namespace shadowlab::scene
