#pragma once

#include <filesystem>
// Geometry clean-up applied to every loaded mesh: drop triangles that no rasteriser or ray
// tracer can use consistently, and make sure every vertex has a usable normal.

#include "framework/scene/scene.h"

namespace shadowlab::scene {

// Relative area threshold: a triangle is degenerate when |cross(e1, e2)| <= kDegenerateEps *
// (longest edge)^2, i.e. its smallest angle is below ~1e-7 rad (fp32 cannot resolve it anyway),
// or when its longest edge is below the fp32 resolution of its coordinates' magnitude.
inline constexpr double kDegenerateEps = 1e-7;

// Removes triangles with a non-finite vertex (counted in stats.nonFiniteDropped) and zero-area
// triangles (stats.degenerateDropped). Non-finite vertices are not refused: real scanned and
// exported data contains a few, and dropping their triangles keeps the rest usable. Vertices
// are not compacted here (spatialSort drops unreferenced ones). Precondition: indices in range.
void dropBadTriangles(Mesh& mesh, LoadStats& stats);

// Area-weighted vertex normals from the triangles (cross products summed unnormalised);
// vertices that no triangle touches get +Y.
void generateNormals(Mesh& mesh);

// True if `normals` matches the positions and every normal is finite and non-zero.
bool normalsUsable(const Mesh& mesh);

// Normalises the normals; generates them all if they are missing or unusable.
void ensureNormals(Mesh& mesh);

// Throws SceneError naming `file` when nothing drawable is left after validation, with the
// counts of what was dropped (so a user sees why an apparently valid file is empty).
void refuseIfNoTriangles(const Scene& scene, const std::filesystem::path& file);

}  // namespace shadowlab::scene
