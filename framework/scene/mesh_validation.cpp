#include "framework/scene/mesh_validation.h"

#include "framework/scene/scene_error.h"

#include <algorithm>
#include <cmath>

namespace shadowlab::scene {

namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool degenerate(const glm::vec3& a32, const glm::vec3& b32, const glm::vec3& c32) {
    const glm::dvec3 a(a32), b(b32), c(c32);
    const glm::dvec3 e0 = b - a, e1 = c - a, e2 = c - b;
    const double longest2 = std::max({glm::dot(e0, e0), glm::dot(e1, e1), glm::dot(e2, e2)});
    // fp32 spacing at the largest coordinate magnitude: edges shorter than that are noise.
    const double magnitude = std::max({glm::length(a), glm::length(b), glm::length(c), 1e-30});
    const double resolution = magnitude * 1.2e-7;
    if (longest2 <= resolution * resolution) return true;
    const glm::dvec3 n = glm::cross(e0, e1);
    return glm::dot(n, n) <= (kDegenerateEps * longest2) * (kDegenerateEps * longest2);
}

}  // namespace

void dropBadTriangles(Mesh& mesh, LoadStats& stats) {
    std::vector<uint32_t>& idx = mesh.indices;
    const std::vector<glm::vec3>& p = mesh.positions;
    size_t out = 0;
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
        const glm::vec3& a = p[idx[t]];
        const glm::vec3& b = p[idx[t + 1]];
        const glm::vec3& c = p[idx[t + 2]];
        if (!finite(a) || !finite(b) || !finite(c)) {
            ++stats.nonFiniteDropped;
            continue;
        }
        if (degenerate(a, b, c)) {
            ++stats.degenerateDropped;
            continue;
        }
        idx[out] = idx[t];
        idx[out + 1] = idx[t + 1];
        idx[out + 2] = idx[t + 2];
        out += 3;
    }
    idx.resize(out);
}

void generateNormals(Mesh& mesh) {
    std::vector<glm::vec3> n(mesh.positions.size(), glm::vec3(0.0f));
    const std::vector<glm::vec3>& p = mesh.positions;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        // The unnormalised cross product is twice the area: area weighting for free.
        const glm::vec3 f = glm::cross(p[i1] - p[i0], p[i2] - p[i0]);
        if (!finite(f)) continue;
        n[i0] += f;
        n[i1] += f;
        n[i2] += f;
    }
    // Lengths in double: a float vector's squared length can overflow (components ~1e20) or
    // underflow (~1e-23) in float, never in double.
    for (glm::vec3& v : n) {
        const double len = glm::length(glm::dvec3(v));
        v = (len > 0.0 && std::isfinite(len)) ? glm::vec3(glm::dvec3(v) / len)
                                              : glm::vec3(0.0f, 1.0f, 0.0f);
    }
    mesh.normals = std::move(n);
}

bool normalsUsable(const Mesh& mesh) {
    if (mesh.normals.size() != mesh.positions.size()) return false;
    // In double, as in generateNormals: in float, (1e20, 0, 0) squared overflows to infinity
    // and normalises to zero (found by fuzz_gltf).
    return std::all_of(mesh.normals.begin(), mesh.normals.end(), [](const glm::vec3& v) {
        return finite(v) && glm::dot(glm::dvec3(v), glm::dvec3(v)) > 0.0;
    });
}

void ensureNormals(Mesh& mesh) {
    if (!normalsUsable(mesh)) {
        generateNormals(mesh);
        return;
    }
    for (glm::vec3& v : mesh.normals) v = glm::vec3(glm::normalize(glm::dvec3(v)));
}

void refuseIfNoTriangles(const Scene& scene, const std::filesystem::path& file) {
    if (scene.triangleCount() > 0) return;
    refuse(file, "it contains no triangles (" + std::to_string(scene.stats.nonFiniteDropped) +
                     " dropped as non-finite, " + std::to_string(scene.stats.degenerateDropped) +
                     " as degenerate, " + std::to_string(scene.stats.primitivesSkipped) +
                     " primitives skipped)");
}

}  // namespace shadowlab::scene
