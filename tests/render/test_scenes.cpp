#include "tests/render/test_scenes.h"

#include <cmath>

namespace shadowlab::test {

void addQuad(scene::Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    uint32_t base = static_cast<uint32_t>(m.positions.size());
    for (glm::vec3 p : {a, b, c, d}) {
        m.positions.push_back(p);
        m.normals.push_back(n);
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

void addBox(scene::Mesh& m, glm::vec3 lo, glm::vec3 hi) {
    glm::vec3 p[8];
    for (int i = 0; i < 8; ++i)
        p[i] = {i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
    addQuad(m, p[0], p[4], p[6], p[2]);  // -x
    addQuad(m, p[1], p[3], p[7], p[5]);  // +x
    addQuad(m, p[0], p[1], p[5], p[4]);  // -y
    addQuad(m, p[2], p[6], p[7], p[3]);  // +y
    addQuad(m, p[0], p[2], p[3], p[1]);  // -z
    addQuad(m, p[4], p[5], p[7], p[6]);  // +z
}

void addSphere(scene::Mesh& m, glm::vec3 c, float r, int segments, int rings) {
    const double pi = 3.14159265358979323846;
    uint32_t base = static_cast<uint32_t>(m.positions.size());
    // The seam (i = segments) repeats i = 0 and the poles are exact, so that vertices meant to be
    // one point are bit-identical: the mesh is closed, its pole triangles exactly degenerate.
    for (int j = 0; j <= rings; ++j) {
        double theta = pi * j / rings;
        double st = j == 0 || j == rings ? 0.0 : std::sin(theta);
        double ct = j == 0 ? 1.0 : j == rings ? -1.0 : std::cos(theta);
        for (int i = 0; i <= segments; ++i) {
            double phi = 2.0 * pi * (i % segments) / segments;
            glm::dvec3 n(st * std::cos(phi), ct, st * std::sin(phi));
            m.positions.push_back(c + r * glm::vec3(n));
            m.normals.push_back(glm::vec3(n));
        }
    }
    auto at = [&](int i, int j) { return base + uint32_t(j * (segments + 1) + i); };
    for (int j = 0; j < rings; ++j) {
        for (int i = 0; i < segments; ++i) {
            // Pole rows give one degenerate triangle per quad; Embree skips those.
            for (uint32_t k : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1),
                               at(i, j + 1)})
                m.indices.push_back(k);
        }
    }
}

void addOrientedBox(scene::Mesh& m, glm::dvec3 centre, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    // Each face: its outward half-axis n and two others s, t with s x t along n, corners
    // counter-clockwise seen from outside (addQuad's normal then points out).
    const glm::dvec3 faces[6][3] = {{a, b, c},  {-a, c, b}, {b, c, a},
                                    {-b, a, c}, {c, a, b},  {-c, b, a}};
    for (const auto& [n, s, t] : faces) {
        const glm::dvec3 f = centre + n;
        addQuad(m, glm::vec3(f - s - t), glm::vec3(f + s - t), glm::vec3(f + s + t),
                glm::vec3(f - s + t));
    }
}

scene::Scene planeAndBox() {
    scene::Scene s;
    s.name = "plane-and-box";
    s.materials.push_back({});
    scene::Mesh plane;
    plane.name = "plane";
    addQuad(plane, {-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10});
    scene::Mesh box;
    box.name = "box";
    addBox(box, {-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f});
    s.meshes.push_back(std::move(plane));
    s.meshes.push_back(std::move(box));
    return s;
}

}  // namespace shadowlab::test
