#pragma once
// Building blocks for the procedural generators: boxes, grids, tubes, appended to a Mesh, and
// the materials, meshes and final clean-up every generator shares.
// Normals are analytic (flat for boxes and grids, radial for tubes). Winding is CCW seen from
// outside. Random numbers come from Rng, whose output is the same on every platform for a seed.

#include <cstdint>
#include <random>
#include <vector>

#include "framework/scene/scene.h"

namespace shadowlab::scene {

class Rng {
  public:
    explicit Rng(uint32_t seed) : m_engine(seed) {}
    // Uniform in [0, 1) from the top 24 bits: unlike std::uniform_real_distribution, the result
    // is specified by the standard's mt19937 alone, so scenes are identical across libraries.
    float unit() { return float(m_engine() >> 8) * (1.0f / 16777216.0f); }
    float range(float lo, float hi) { return lo + (hi - lo) * unit(); }
    glm::vec3 inUnitSphere();
    glm::vec3 onUnitSphere();

  private:
    std::mt19937 m_engine;
};

// Axis-aligned box rotated by `yaw` radians about +Y, centre `center`, half extents `half`:
// 24 vertices, 12 triangles.
void addBox(Mesh& mesh, const glm::vec3& center, const glm::vec3& half, float yaw);

// Horizontal grid of nx * nz cells in the plane y = height, centred at (cx, cz), normal +Y:
// 2 * nx * nz triangles.
void addGrid(Mesh& mesh, float cx, float cz, float sizeX, float sizeZ, float height, int nx,
             int nz);

// Tube of `sides` (>= 3) around the polyline `points` (>= 2), open ends, frames by parallel
// transport: 2 * sides * (points.size() - 1) triangles.
void addTube(Mesh& mesh, const std::vector<glm::vec3>& points, float radius, int sides);

// Ground grid centred at the origin in y = 0 of about `triangles` triangles (at least 2):
// nx * nz cells, nx ~ nz.
void addGroundGrid(Mesh& mesh, float size, long triangles);

// An opaque material of colour `color`, and an empty mesh using material index `material`.
Material proceduralMaterial(const char* name, glm::vec3 color);
Mesh proceduralMesh(const char* name, uint32_t material);

// What every generator returns (procedural.h's contract): names the scene, spatially sorts every
// mesh (UVs move with their vertices), drops empty meshes, fills the load statistics.
Scene finishProcedural(Scene scene, const char* name);

}  // namespace shadowlab::scene
