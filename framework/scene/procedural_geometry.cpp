#include "framework/scene/procedural_geometry.h"

#include <algorithm>
#include <cmath>

#include "framework/scene/spatial_sort.h"

namespace shadowlab::scene {

glm::vec3 Rng::inUnitSphere() {
    for (;;) {
        const glm::vec3 p(range(-1, 1), range(-1, 1), range(-1, 1));
        if (glm::dot(p, p) <= 1.0f) return p;
    }
}

glm::vec3 Rng::onUnitSphere() {
    for (;;) {
        const glm::vec3 p = inUnitSphere();
        const float len2 = glm::dot(p, p);
        if (len2 > 1e-4f) return p / std::sqrt(len2);
    }
}

void addBox(Mesh& mesh, const glm::vec3& center, const glm::vec3& half, float yaw) {
    const float c = std::cos(yaw), s = std::sin(yaw);
    auto rot = [&](const glm::vec3& v) {
        return glm::vec3(c * v.x + s * v.z, v.y, -s * v.x + c * v.z);
    };
    // Each face: normal n, tangent axes u, v with u x v = n so corners go CCW from outside.
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int a = 0; a < 3; ++a) {
        for (float sign : {1.0f, -1.0f}) {
            const glm::vec3 n = axes[a] * sign;
            const glm::vec3 u = axes[(a + 1) % 3] * sign;
            const glm::vec3 v = axes[(a + 2) % 3];
            const uint32_t base = uint32_t(mesh.positions.size());
            for (int k = 0; k < 4; ++k) {
                const float su = (k == 1 || k == 2) ? 1.0f : -1.0f;
                const float sv = (k >= 2) ? 1.0f : -1.0f;
                const glm::vec3 local = n + u * su + v * sv;  // on the unit cube
                mesh.positions.push_back(center + rot(local * half));
                mesh.normals.push_back(rot(n));
            }
            mesh.indices.insert(mesh.indices.end(),
                                {base, base + 1, base + 2, base, base + 2, base + 3});
        }
    }
}

void addGrid(Mesh& mesh, float cx, float cz, float sizeX, float sizeZ, float height, int nx,
             int nz) {
    const uint32_t base = uint32_t(mesh.positions.size());
    for (int j = 0; j <= nz; ++j)
        for (int i = 0; i <= nx; ++i) {
            mesh.positions.emplace_back(cx + sizeX * (float(i) / float(nx) - 0.5f), height,
                                        cz + sizeZ * (float(j) / float(nz) - 0.5f));
            mesh.normals.emplace_back(0.0f, 1.0f, 0.0f);
        }
    const uint32_t row = uint32_t(nx + 1);
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nx; ++i) {
            const uint32_t v = base + uint32_t(j) * row + uint32_t(i);
            // (x, z) -> (x, z+1) -> (x+1, z) is CCW seen from +Y.
            mesh.indices.insert(mesh.indices.end(),
                                {v, v + row, v + 1, v + 1, v + row, v + row + 1});
        }
}

void addTube(Mesh& mesh, const std::vector<glm::vec3>& points, float radius, int sides) {
    const size_t rings = points.size();
    const uint32_t base = uint32_t(mesh.positions.size());
    glm::vec3 t = glm::normalize(points[1] - points[0]);
    // Any vector not parallel to t starts the frame.
    glm::vec3 n = std::abs(t.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    n = glm::normalize(n - t * glm::dot(n, t));
    for (size_t r = 0; r < rings; ++r) {
        if (r > 0) {
            const glm::vec3 next =
                r + 1 < rings ? points[r + 1] - points[r - 1] : points[r] - points[r - 1];
            const float len = glm::length(next);
            if (len > 0.0f) t = next / len;
            // Parallel transport: remove the component of n along the new tangent.
            const glm::vec3 projected = n - t * glm::dot(n, t);
            const float plen = glm::length(projected);
            if (plen > 1e-6f) n = projected / plen;
        }
        const glm::vec3 b = glm::cross(t, n);
        for (int s = 0; s < sides; ++s) {
            const float a = 6.28318530718f * float(s) / float(sides);
            const glm::vec3 dir = n * std::cos(a) + b * std::sin(a);
            mesh.positions.push_back(points[r] + dir * radius);
            mesh.normals.push_back(dir);
        }
    }
    const uint32_t S = uint32_t(sides);
    for (uint32_t r = 0; r + 1 < rings; ++r)
        for (uint32_t s = 0; s < S; ++s) {
            const uint32_t a = base + r * S + s, b2 = base + r * S + (s + 1) % S;
            const uint32_t c = a + S, d = b2 + S;
            // Ring r -> r+1 along t; angle increases n -> b: (a, b2, c) is CCW from outside.
            mesh.indices.insert(mesh.indices.end(), {a, b2, c, b2, d, c});
        }
}

void addGroundGrid(Mesh& mesh, float size, long triangles) {
    const long cells = std::max(1L, triangles / 2);
    const int nx = std::max(1, int(std::sqrt(double(cells))));
    const int nz = std::max(1, int(std::lround(double(cells) / nx)));
    addGrid(mesh, 0.0f, 0.0f, size, size, 0.0f, nx, nz);
}

Material proceduralMaterial(const char* name, glm::vec3 color) {
    Material m;
    m.name = name;
    m.baseColor = color;
    return m;
}

Mesh proceduralMesh(const char* name, uint32_t material) {
    Mesh m;
    m.name = name;
    m.material = material;
    return m;
}

Scene finishProcedural(Scene scene, const char* name) {
    scene.name = name;
    for (Mesh& m : scene.meshes) spatialSort(m);
    std::erase_if(scene.meshes, [](const Mesh& m) { return m.indices.empty(); });
    scene.stats.meshesLoaded = scene.meshes.size();
    scene.stats.materialsLoaded = scene.materials.size() - 1;
    return scene;
}

}  // namespace shadowlab::scene
