#pragma once
// Procedural test scenes. Every generator is deterministic for a given seed (same triangles,
// same order, on every platform), hits its triangle budget within +-10% (for budgets above its
// fixed parts, noted per generator), and returns a spatially sorted Scene with its own
// materials (index 0 is the default), origin (0,0,0), no camera and no lights.
// Units: metres; +Y up; everything stands on (or floats above) the plane y = 0.

#include <cstdint>
#include <string>

#include "framework/scene/scene.h"

namespace shadowlab::scene {

struct ProceduralParams {
    uint32_t seed = 1;
    size_t triangleBudget = 0;  // target triangle count; 0: the generator's default
    float size = 0.0f;          // ground side, hairball diameter, row length, card side; 0: default
    int count = 0;              // boxes, shrubs, fence panels, checker squares; 0: default
    float thickness = 0.0f;     // tube/blade/wire radius, stem radius, wire width; 0: default
};

// A bare ground plane at y = 0 (default 10 x 10, two triangles unless a budget asks for more),
// to put a model on in a scene file.
Scene ground(const ProceduralParams& params);

// Ground plane (default 40 x 40, tessellated to fill the budget) with `count` boxes of random
// sizes around the origin (every 4th one tall) and 3 thin poles: the default scene.
// Default budget ~ 2 + 12 * (count + 3); budgets above ~2x that are met within +-10%.
Scene groundWithBoxes(const ProceduralParams& params);

// Random tubes (polylines with small radius, 6 sides) filling a sphere (default diameter 10)
// floating above a small ground quad: a worst case for shadow-map aliasing and IZB list
// lengths. Default budget 100k; scales linearly (4M triangles in about a second).
Scene hairball(const ProceduralParams& params);

// Thin tapered blades (5 triangles each) on a plane (default 20 x 20). Default budget 100k.
Scene grassField(const ProceduralParams& params);

// Sagging cylinders (default radius 5 mm: sub-pixel from a few metres away) strung between two
// gantries over a 40 x 40 plane. Default budget 20k.
Scene wires(const ProceduralParams& params);

// --- Alpha-tested occluders (procedural_foliage.cpp). Their cards are one MASK material
// (alphaCutoff 0.5, baseAlpha 1) with one generated AlphaTexture and per-vertex UVs; every other
// mesh is opaque and has no UVs.

// A hedge: `count` shrubs (default 5, at most 10000) in a row along x (length `size`, default
// 6 m) on a ground quad of side 2 * size; each shrub has 3 stems (tubes of radius `thickness`,
// default 25 mm) with 2 side branches each, and leaf cards (about 9 x 13 cm, random
// orientations, facing up on average) clustered around 7 points per stem. All cards share
// leafAlphaTexture(128), clamped. Fixed part: 2 + 252 * count triangles; the leaves fill the
// rest of the budget (default 20k).
Scene hedge(const ProceduralParams& params);

// A chain-link fence: `count` panels (default 4, at most 10000) along a polyline that turns by
// up to ~17 degrees per post (length `size`, default 12 m), about 2 m high, with box posts and
// top rails, on a ground grid of side 1.5 * size that fills the budget. The panels are single
// quads whose UVs run kChainLinkPitch metres per repeat (wrap Repeat both ways) over
// chainLinkAlphaTexture(128, thickness / kChainLinkPitch): `thickness` is the wire width in
// metres (default 5 mm), clamped to [2 texels, kChainLinkPitch / 2].
// Fixed part: 26 * count + 12 triangles; default budget: the fixed part + 2.
Scene chainLinkFence(const ProceduralParams& params);

// A horizontal square card of side `size` (default 2 m) at height kCheckerCardHeight, centred
// over the origin, facing +Y, over a ground grid of side 5 * size that fills the budget (default
// 4 triangles). Its texture is checkerAlphaTexture(count), count squares per side (default 4,
// at most 256), clamped; the seed is unused. The card maps u to +x and v to -z:
// (x, z) = (-size/2 + u * size, size/2 - v * size), so square (i, j) = (floor(u * count),
// floor(v * count)) is opaque iff i + j is even, and a ground point p under a directional light
// of direction d (d.y < 0) is shadowed iff the card point p.xz + d.xz * kCheckerCardHeight / d.y
// lies in an opaque square: a shadow with a closed form, exactly (the texture's opaque region
// is exactly the squares; see checkerAlphaTexture).
Scene checkerCard(const ProceduralParams& params);

inline constexpr float kChainLinkPitch = 0.06f;    // metres per texture repeat on a fence panel
inline constexpr float kCheckerCardHeight = 1.0f;  // metres above the ground

// The leaf silhouette: an ellipse centred at uv (0.5, 0.5) with semi-axes kLeafSemiAxisU and
// kLeafSemiAxisV (in uv), alpha 255 inside and 0 outside with a linear ramp 1.5 texels wide
// centred on the ellipse, so the opaque fraction (alpha >= 0.5, bilinear) is close to
// pi * kLeafSemiAxisU * kLeafSemiAxisV. size x size texels (size >= 8).
inline constexpr float kLeafSemiAxisU = 0.30f, kLeafSemiAxisV = 0.46f;
AlphaTexture leafAlphaTexture(uint32_t size);

// One repeat of a diamond chain-link mesh, size x size texels: wires along u + v = k and
// u - v = k (k integer) of width `wire` (in repeats, measured across the wire), alpha 255 on
// them and 0 in the diamond holes, with a linear ramp 3 texels wide centred on the wire's edge.
// Tiles seamlessly under Repeat. The open fraction is (1 - sqrt(2) * wire)^2 for wire in
// [0, 1 / sqrt(2)].
AlphaTexture chainLinkAlphaTexture(uint32_t size, float wire);

// A squares x squares checkerboard, square (0, 0) (at uv 0) opaque: 255 or 0, no ramp, each
// square max(2, 256 / squares) texels wide. Sampled bilinearly between texel centres, the region
// where alpha >= 0.5 is exactly the opaque squares (the 0.5 level of a bilinear blend of 0 and
// 255 lies on the texel edges), so its opaque fraction is ceil(squares^2 / 2) / squares^2.
AlphaTexture checkerAlphaTexture(int squares);

// By name: "groundWithBoxes", "hairball", "grassField", "wires", "hedge", "chainLinkFence",
// "checkerCard". Throws SceneError naming `context` (the file that asked) for an unknown name.
Scene makeProcedural(const std::string& type, const ProceduralParams& params,
                     const std::string& context = "procedural");

}  // namespace shadowlab::scene
