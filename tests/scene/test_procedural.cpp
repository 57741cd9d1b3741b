// Procedural generators, spatial sort, camera framing and the Scene helpers.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include <gtest/gtest.h>

#include "framework/scene/framing.h"
#include "framework/scene/procedural.h"
#include "framework/scene/procedural_geometry.h"
#include "framework/scene/spatial_sort.h"

namespace shadowlab::scene {
namespace {

using Generator = Scene (*)(const ProceduralParams&);
struct Named {
    const char* name;
    Generator fn;
};
const Named kGenerators[] = {{"groundWithBoxes", groundWithBoxes},
                             {"hairball", hairball},
                             {"grassField", grassField},
                             {"wires", wires}};

void expectWellFormed(const Scene& s) {
    ASSERT_FALSE(s.materials.empty());
    for (const Mesh& m : s.meshes) {
        ASSERT_EQ(m.normals.size(), m.positions.size());
        ASSERT_LT(m.material, s.materials.size());
        for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
        for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-3f);
    }
}

TEST(Procedural, DeterministicPerSeed) {
    for (const Named& g : kGenerators) {
        SCOPED_TRACE(g.name);
        ProceduralParams p;
        p.seed = 42;
        p.triangleBudget = 20000;
        const Scene a = g.fn(p), b = g.fn(p);
        ASSERT_EQ(a.meshes.size(), b.meshes.size());
        for (size_t i = 0; i < a.meshes.size(); ++i) {
            EXPECT_EQ(a.meshes[i].indices, b.meshes[i].indices);
            EXPECT_TRUE(a.meshes[i].positions == b.meshes[i].positions);
        }
        p.seed = 43;
        const Scene c = g.fn(p);
        bool differs = false;
        for (size_t i = 0; i < a.meshes.size() && i < c.meshes.size(); ++i)
            differs = differs || !(a.meshes[i].positions == c.meshes[i].positions);
        EXPECT_TRUE(differs);
        expectWellFormed(a);
    }
}

TEST(Procedural, GroundIsAFlatSquareAtZero) {
    ProceduralParams p;
    p.size = 6.0f;
    p.triangleBudget = 200;
    const Scene s = makeProcedural("ground", p);
    expectWellFormed(s);
    const double n = double(s.triangleCount());
    EXPECT_GE(n, 180.0);
    EXPECT_LE(n, 220.0);
    const Bounds b = s.bounds();
    EXPECT_FLOAT_EQ(b.min.x, -3.0f);
    EXPECT_FLOAT_EQ(b.max.z, 3.0f);
    EXPECT_FLOAT_EQ(b.min.y, 0.0f);
    EXPECT_FLOAT_EQ(b.max.y, 0.0f);
    for (const glm::vec3& normal : s.meshes[0].normals) EXPECT_FLOAT_EQ(normal.y, 1.0f);
    EXPECT_EQ(makeProcedural("ground", {}).triangleCount(), 2u);
}

TEST(Procedural, BudgetWithinTenPercent) {
    for (const Named& g : kGenerators) {
        for (size_t budget : {2000u, 30000u, 250000u}) {
            SCOPED_TRACE(std::string(g.name) + " budget " + std::to_string(budget));
            ProceduralParams p;
            p.triangleBudget = budget;
            const double n = double(g.fn(p).triangleCount());
            EXPECT_GE(n, 0.9 * double(budget));
            EXPECT_LE(n, 1.1 * double(budget));
        }
    }
}

TEST(Procedural, DefaultSceneLooksLikeADemo) {
    const Scene s = groundWithBoxes({});
    expectWellFormed(s);
    ASSERT_EQ(s.meshes.size(), 3u);  // ground, boxes, poles
    const Bounds b = s.bounds();
    EXPECT_NEAR(b.extent().x, 40.0f, 0.5f);
    EXPECT_NEAR(b.extent().z, 40.0f, 0.5f);
    EXPECT_NEAR(b.min.y, 0.0f, 1e-5f);
    EXPECT_GT(b.max.y, 5.0f);  // some tall boxes and poles
    EXPECT_EQ(s.meshes[1].indices.size() / 3, 20u * 12u);
    EXPECT_FALSE(s.hasAlphaMasked());
}

TEST(Procedural, HairballOneMillionIsFast) {
    ProceduralParams p;
    p.triangleBudget = 1000000;
    const auto start = std::chrono::steady_clock::now();
    const Scene s = hairball(p);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_NEAR(double(s.triangleCount()), 1e6, 1e5);
    EXPECT_LT(seconds, 30.0);  // ~0.3 s optimised; generous for sanitizer builds
    std::printf("hairball 1M triangles: %.3f s\n", seconds);
}

// Triangles as position triples, rotated so the smallest vertex comes first (winding kept).
std::vector<std::array<float, 9>> triangleSet(const Mesh& m) {
    std::vector<std::array<float, 9>> out;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        std::array<glm::vec3, 3> v = {m.positions[m.indices[t]], m.positions[m.indices[t + 1]],
                                      m.positions[m.indices[t + 2]]};
        auto less = [](const glm::vec3& a, const glm::vec3& b) {
            return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
        };
        const size_t first = size_t(std::min_element(v.begin(), v.end(), less) - v.begin());
        std::array<float, 9> key{};
        for (size_t k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) key[k * 3 + size_t(c)] = v[(first + k) % 3][c];
        out.push_back(key);
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(SpatialSort, PreservesTheTriangleSetAndImprovesLocality) {
    Rng rng(5);
    Mesh m;
    for (int i = 0; i < 3000; ++i) {
        const glm::vec3 c = rng.inUnitSphere() * 10.0f;
        const uint32_t base = uint32_t(m.positions.size());
        for (int k = 0; k < 3; ++k) {
            m.positions.push_back(c + rng.inUnitSphere() * 0.1f);
            m.normals.emplace_back(0, 1, 0);
        }
        m.indices.insert(m.indices.end(), {base, base + 2, base + 1});
    }
    m.positions.emplace_back(99, 99, 99);  // unreferenced: dropped
    m.normals.emplace_back(0, 1, 0);
    const Mesh original = m;
    spatialSort(m);
    EXPECT_EQ(m.positions.size(), original.positions.size() - 1);
    EXPECT_EQ(m.normals.size(), m.positions.size());
    EXPECT_TRUE(triangleSet(m) == triangleSet(original));
    // Consecutive centroids are closer on average after sorting.
    auto meanStep = [](const Mesh& mesh) {
        double sum = 0.0;
        glm::vec3 prev(0.0f);
        for (size_t t = 0; t < mesh.indices.size(); t += 3) {
            const glm::vec3 c =
                (mesh.positions[mesh.indices[t]] + mesh.positions[mesh.indices[t + 1]] +
                 mesh.positions[mesh.indices[t + 2]]) /
                3.0f;
            if (t) sum += glm::length(c - prev);
            prev = c;
        }
        return sum / double(mesh.indices.size() / 3);
    };
    EXPECT_LT(meanStep(m), 0.25 * meanStep(original));
    EXPECT_LT(morton3({0.1f, 0.1f, 0.1f}), morton3({0.9f, 0.9f, 0.9f}));
}

TEST(Framing, CameraSeesTheWholeBounds) {
    for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f}) {
        SCOPED_TRACE(aspect);
        Scene s = groundWithBoxes({});
        s.origin = glm::dvec3(5000.0, 0.0, -3000.0);
        const view::Camera cam = frameCamera(s, aspect);
        EXPECT_NEAR(glm::length(cam.forward), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(cam.forward, cam.up), 0.0f, 1e-5f);
        EXPECT_LT(cam.forward.y, 0.0f);  // looking down from a raised viewpoint
        const glm::vec3 right = glm::normalize(glm::cross(cam.forward, cam.up));
        const double tanY = std::tan(0.5 * cam.fovY);
        const Bounds b = s.bounds();
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 local((corner & 1) ? b.max.x : b.min.x,
                                   (corner & 2) ? b.max.y : b.min.y,
                                   (corner & 4) ? b.max.z : b.min.z);
            const glm::dvec3 v = s.origin + local - cam.position;
            const double depth = glm::dot(v, glm::dvec3(cam.forward));
            EXPECT_GT(depth, cam.nearPlane);
            EXPECT_LT(depth, cam.farPlane);
            EXPECT_LE(std::abs(glm::dot(v, glm::dvec3(cam.up))) / depth, tanY * 1.0001);
            EXPECT_LE(std::abs(glm::dot(v, glm::dvec3(right))) / depth, tanY * aspect * 1.0001);
        }
    }
    const view::Light sun = defaultSun(Scene{});
    EXPECT_EQ(sun.type, view::LightType::Directional);
    EXPECT_NEAR(glm::length(sun.direction), 1.0f, 1e-5f);
    EXPECT_LT(sun.direction.y, 0.0f);
}

TEST(SceneMethods, CountsBoundsAndAlphaMask) {
    Scene s;
    s.materials = {defaultMaterial(), defaultMaterial()};
    s.materials[1].alphaMode = AlphaMode::Mask;
    Mesh m;
    addBox(m, {1, 2, 3}, {1, 1, 1}, 0.0f);
    s.meshes.push_back(m);
    EXPECT_EQ(s.triangleCount(), 12u);
    EXPECT_EQ(s.vertexCount(), 24u);
    EXPECT_NEAR(s.bounds().min.x, 0.0f, 1e-6f);
    EXPECT_NEAR(s.bounds().max.z, 4.0f, 1e-6f);
    EXPECT_FALSE(s.hasAlphaMasked());
    s.meshes[0].material = 1;
    EXPECT_TRUE(s.hasAlphaMasked());
}

}  // namespace
}  // namespace shadowlab::scene
