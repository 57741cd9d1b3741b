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
    float size = 0.0f;          // ground side (or hairball diameter); 0: default
    int count = 0;              // groundWithBoxes: number of boxes; 0: default (20)
    float thickness = 0.0f;     // tube / blade base / wire radius; 0: default
};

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

// By name: "groundWithBoxes", "hairball", "grassField", "wires". Throws SceneError naming
// `context` (the file that asked) for an unknown name.
Scene makeProcedural(const std::string& type, const ProceduralParams& params,
                     const std::string& context = "procedural");

}  // namespace shadowlab::scene
