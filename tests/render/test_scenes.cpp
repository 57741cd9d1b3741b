#include "tests/render/test_scenes.h"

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
