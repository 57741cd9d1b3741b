// The alpha-tested procedural scenes (procedural_foliage.cpp): determinism, budgets, the UV
// invariant, the generated textures' opaque fractions against their closed forms (sampled with
// framework/shadow/alpha.h, the rule every technique uses), and the scene files that use them.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "framework/scene/load.h"
#include "framework/scene/procedural.h"
#include "framework/scene/procedural_geometry.h"
#include "framework/scene/spatial_sort.h"
#include "framework/shadow/alpha.h"
#include "tests/scene/test_util.h"

namespace shadowlab::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using Generator = Scene (*)(const ProceduralParams&);
struct Named {
    const char* name;
    Generator fn;
};
const Named kGenerators[] = {
    {"hedge", hedge}, {"chainLinkFence", chainLinkFence}, {"checkerCard", checkerCard}};

// alpha.h's rule at uv for material m: base alpha x bilinear texture alpha >= cutoff.
bool opaqueAt(const AlphaTexture& t, const Material& m, glm::vec2 uv) {
    glm::vec2 w;
    const glm::ivec4 x = shadow::alphaBilinearTexels(uv, int(t.width), int(t.height),
                                                     uint32_t(m.wrapU), uint32_t(m.wrapV), w);
    auto texel = [&](int i, int j) { return float(t.alpha[size_t(j) * t.width + size_t(i)]); };
    const float a = shadow::alphaBilinear(texel(x.x, x.y), texel(x.z, x.y), texel(x.x, x.w),
                                          texel(x.z, x.w), w);
    return shadow::alphaOpaque(m.baseAlpha * a, alphaCutoffOf(m));
}

// Fraction of [0, 1)^2 that is opaque, on a grid of `perTexel` x `perTexel` points per texel
// (offset by half a step, so that no point lies on a texel edge or centre).
double opaqueFraction(const AlphaTexture& t, const Material& m, int perTexel) {
    const int nx = int(t.width) * perTexel, ny = int(t.height) * perTexel;
    size_t opaque = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            opaque +=
                opaqueAt(t, m, {(float(i) + 0.5f) / float(nx), (float(j) + 0.5f) / float(ny)});
    return double(opaque) / (double(nx) * double(ny));
}

// The same from `samples` points of the R2 low-discrepancy sequence (Roberts 2018: additive
// recurrence by powers of the plastic number's inverse): unlike a grid aligned with the texels,
// it does not quantise the widths of the chain link's 45-degree wires (a grid of n x n points
// counts a diagonal strip in whole diagonals of its points: ~1 / n of error per strip edge).
double opaqueFractionR2(const AlphaTexture& t, const Material& m, int samples) {
    const double g = 1.32471795724474602596, a1 = 1.0 / g, a2 = 1.0 / (g * g);
    size_t opaque = 0;
    for (int k = 0; k < samples; ++k) {
        const double u = std::fmod(0.5 + a1 * k, 1.0), v = std::fmod(0.5 + a2 * k, 1.0);
        opaque += opaqueAt(t, m, {float(u), float(v)});
    }
    return double(opaque) / double(samples);
}

// The mesh's alpha-tested material with its texture (the generators have exactly one).
const Mesh& maskedMesh(const Scene& s) {
    for (const Mesh& m : s.meshes)
        if (alphaTested(s.materials[m.material])) return m;
    throw std::runtime_error("no alpha-tested mesh");
}

TEST(Foliage, DeterministicPerSeed) {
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
            EXPECT_TRUE(a.meshes[i].uvs == b.meshes[i].uvs);
        }
        EXPECT_EQ(a.alphaTextures[0].alpha, b.alphaTextures[0].alpha);
        if (std::string(g.name) == "checkerCard") continue;  // its seed is unused
        p.seed = 43;
        const Scene c = g.fn(p);
        bool differs = false;
        for (size_t i = 0; i < a.meshes.size() && i < c.meshes.size(); ++i)
            differs = differs || !(a.meshes[i].positions == c.meshes[i].positions);
        EXPECT_TRUE(differs);
    }
}

TEST(Foliage, BudgetWithinTenPercent) {
    for (const Named& g : kGenerators) {
        for (size_t budget : {5000u, 30000u, 250000u}) {  // above every fixed part (procedural.h)
            SCOPED_TRACE(std::string(g.name) + " budget " + std::to_string(budget));
            ProceduralParams p;
            p.triangleBudget = budget;
            const double n = double(g.fn(p).triangleCount());
            EXPECT_GE(n, 0.9 * double(budget));
            EXPECT_LE(n, 1.1 * double(budget));
        }
        const Scene d = g.fn({});
        std::printf("%s default: %zu triangles, %zu meshes\n", g.name, d.triangleCount(),
                    d.meshes.size());
    }
    EXPECT_EQ(checkerCard({}).triangleCount(), 4u);
    EXPECT_EQ(chainLinkFence({}).triangleCount(), 26u * 4 + 12 + 2);
    EXPECT_NEAR(double(hedge({}).triangleCount()), 20000.0, 2.0);
}

// The loaders' invariants, and UVs exactly where a material is alpha-tested with a texture.
TEST(Foliage, WellFormedWithUvsOnlyOnTexturedMaskMeshes) {
    for (const Named& g : kGenerators) {
        SCOPED_TRACE(g.name);
        const Scene s = g.fn({});
        EXPECT_TRUE(s.hasAlphaMasked());
        EXPECT_EQ(s.origin, glm::dvec3(0.0));
        EXPECT_FALSE(s.camera.has_value());
        EXPECT_TRUE(s.lights.empty());
        ASSERT_EQ(s.alphaTextures.size(), 1u);
        const AlphaTexture& t = s.alphaTextures[0];
        EXPECT_EQ(t.alpha.size(), size_t(t.width) * t.height);
        ASSERT_EQ(s.materials[0].name, "default");
        size_t masked = 0;
        for (const Mesh& m : s.meshes) {
            ASSERT_LT(m.material, s.materials.size());
            const Material& mat = s.materials[m.material];
            ASSERT_EQ(m.normals.size(), m.positions.size());
            for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
            for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
            if (alphaTested(mat) && mat.alphaTexture >= 0) {
                ++masked;
                EXPECT_EQ(mat.alphaMode, AlphaMode::Mask);
                EXPECT_EQ(mat.alphaCutoff, 0.5f);
                EXPECT_EQ(mat.baseAlpha, 1.0f);
                EXPECT_EQ(mat.alphaTexture, 0);
                ASSERT_EQ(m.uvs.size(), m.positions.size());
                for (const glm::vec2& uv : m.uvs)
                    ASSERT_TRUE(std::isfinite(uv.x) && std::isfinite(uv.y));
            } else {
                EXPECT_FALSE(alphaTested(mat));
                EXPECT_TRUE(m.uvs.empty());
            }
        }
        EXPECT_EQ(masked, 1u);
        EXPECT_GE(s.bounds().min.y, -1e-6f);  // on or above y = 0
    }
}

// After the spatial sort every card vertex keeps the UV that its position implies.
TEST(Foliage, CheckerCardUvsFollowTheirVertices) {
    ProceduralParams p;
    p.size = 3.0f;
    const Scene s = checkerCard(p);
    const Mesh& card = maskedMesh(s);
    ASSERT_EQ(card.positions.size(), 4u);
    for (size_t i = 0; i < card.positions.size(); ++i) {
        const glm::vec3& q = card.positions[i];
        EXPECT_NEAR(q.y, kCheckerCardHeight, 1e-6f);
        EXPECT_NEAR(card.uvs[i].x, (q.x + 1.5f) / 3.0f, 1e-6f);
        EXPECT_NEAR(card.uvs[i].y, (1.5f - q.z) / 3.0f, 1e-6f);
        EXPECT_NEAR(card.normals[i].y, 1.0f, 1e-6f);
    }
}

TEST(Foliage, SpatialSortKeepsUvsWithTheirVertices) {
    Rng rng(9);
    Mesh m;
    auto uvOf = [](const glm::vec3& q) { return glm::vec2(q.x + 2.0f * q.y, q.z - q.y); };
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 c = rng.inUnitSphere() * 10.0f;
        const uint32_t base = uint32_t(m.positions.size());
        for (int k = 0; k < 3; ++k) {
            m.positions.push_back(c + rng.inUnitSphere() * 0.2f);
            m.normals.emplace_back(0, 1, 0);
            m.uvs.push_back(uvOf(m.positions.back()));
        }
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    }
    spatialSort(m);
    ASSERT_EQ(m.uvs.size(), m.positions.size());
    for (size_t i = 0; i < m.positions.size(); ++i) ASSERT_EQ(m.uvs[i], uvOf(m.positions[i])) << i;
}

TEST(FoliageTextures, CheckerboardIsExactlyItsSquares) {
    const Scene s = checkerCard({});
    const Material& mat = s.materials[maskedMesh(s).material];
    EXPECT_EQ(s.alphaTextures[0].width, 256u);
    EXPECT_EQ(opaqueFraction(s.alphaTextures[0], mat, 4), 0.5);
    for (int n : {1, 3, 4, 7, 16}) {
        SCOPED_TRACE(n);
        const AlphaTexture t = checkerAlphaTexture(n);
        const double expected = double((n * n + 1) / 2) / double(n * n);  // ceil(n^2 / 2) / n^2
        EXPECT_EQ(opaqueFraction(t, mat, 4), expected);
        // And square by square: the centre of square (i, j) is opaque iff i + j is even.
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                EXPECT_EQ(opaqueAt(t, mat, {(i + 0.5f) / n, (j + 0.5f) / n}), (i + j) % 2 == 0);
    }
}

TEST(FoliageTextures, LeafIsItsEllipse) {
    const Scene s = hedge({});
    const AlphaTexture& t = s.alphaTextures[0];
    const Material& mat = s.materials[maskedMesh(s).material];
    EXPECT_EQ(mat.wrapU, AlphaWrap::Clamp);
    ASSERT_EQ(t.width, 128u);
    const double a = kLeafSemiAxisU, b = kLeafSemiAxisV;
    const double expected = 3.14159265358979 * a * b;
    // Ramanujan's perimeter (in uv): the contour may sit a fraction of a texel off the ellipse.
    const double perimeter =
        3.14159265358979 * (3.0 * (a + b) - std::sqrt((3.0 * a + b) * (a + 3.0 * b)));
    for (uint32_t size : {128u, 32u}) {
        const AlphaTexture tex = size == 128 ? t : leafAlphaTexture(size);
        const double fraction = opaqueFractionR2(tex, mat, 1 << 20);
        std::printf("leaf %ux%u: opaque %.5f, pi a b %.5f\n", size, size, fraction, expected);
        EXPECT_NEAR(fraction, expected, perimeter * 0.05 / size);  // within 1/20 texel
    }
    // Opaque at the centre, clear in the corners, a ramp (not a hard edge) between.
    EXPECT_EQ(t.alpha[64 * 128 + 64], 255);
    EXPECT_EQ(t.alpha[0], 0);
    size_t partial = 0;
    for (uint8_t v : t.alpha) partial += v > 0 && v < 255;
    EXPECT_GT(partial, 200u);
}

TEST(FoliageTextures, ChainLinkOpenFractionMatchesTheWireWidth) {
    ProceduralParams p;
    const Scene s = chainLinkFence(p);
    const Material& mat = s.materials[maskedMesh(s).material];
    EXPECT_EQ(mat.wrapU, AlphaWrap::Repeat);
    EXPECT_EQ(mat.wrapV, AlphaWrap::Repeat);
    for (float wire : {0.05f, 5.0f / 60.0f, 0.2f, 0.4f}) {
        SCOPED_TRACE(wire);
        const AlphaTexture t = chainLinkAlphaTexture(128, wire);
        const double open = 1.0 - opaqueFractionR2(t, mat, 1 << 20);
        const double expected = std::pow(1.0 - std::sqrt(2.0) * wire, 2.0);
        std::printf("chain link wire %.4f: open %.5f, (1 - sqrt2 w)^2 %.5f\n", wire, open,
                    expected);
        // Straight edges are exact (procedural_foliage.cpp, kChainLinkRamp); the ramp rounds the
        // 8 hole corners of a repeat, each by at most (1 - pi/4) ramp^2 = 1.9 texel^2: 9.4e-4
        // at 128 texels. Measured 0.7e-4 to 3.1e-4 (always less open: the corners fill in).
        EXPECT_NEAR(open, expected, 1e-3);
        EXPECT_LE(open, expected + 2e-5);
    }
    // The default fence: 5 mm wire on a 6 cm pitch, and the wire width clamps.
    EXPECT_EQ(s.alphaTextures[0].alpha, chainLinkAlphaTexture(128, 0.005f / kChainLinkPitch).alpha);
    p.thickness = 1.0f;  // metres: clamped to half the pitch
    EXPECT_EQ(chainLinkFence(p).alphaTextures[0].alpha, chainLinkAlphaTexture(128, 0.5f).alpha);
}

// The panels repeat the texture once per kChainLinkPitch metres along and up the panel.
TEST(FoliageTextures, FenceUvsRepeatPerPitch) {
    const Scene s = chainLinkFence({});
    const Mesh& m = maskedMesh(s);
    ASSERT_EQ(m.indices.size(), 4u * 6u);
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            const uint32_t i = m.indices[t + size_t(k)], j = m.indices[t + size_t(k + 1) % 3];
            const float metres = glm::length(m.positions[i] - m.positions[j]);
            const float repeats = glm::length(m.uvs[i] - m.uvs[j]);
            EXPECT_NEAR(repeats * kChainLinkPitch, metres, 1e-3f * metres);
        }
    }
    EXPECT_GT(m.uvs[0].x + m.uvs[1].x + m.uvs[2].x, 10.0f);  // many repeats per panel
}

TEST(FoliageSceneFiles, NewTypesLoadFromSceneFiles) {
    test::TempDir dir;
    for (const Named& g : kGenerators) {
        SCOPED_TRACE(g.name);
        const json desc = {{"procedural", json::array({{{"type", g.name},
                                                        {"seed", 2},
                                                        {"triangles", 6000},
                                                        {"transform", {{"translate", {1, 0, 2}}}}},
                                                       {{"type", "groundWithBoxes"}}})}};
        const Scene s = loadScene(dir.write(std::string(g.name) + ".json", desc.dump()));
        EXPECT_TRUE(s.hasAlphaMasked());
        EXPECT_EQ(s.alphaTextures.size(), 1u);
        for (const Mesh& m : s.meshes) {
            const Material& mat = s.materials[m.material];
            EXPECT_EQ(m.uvs.size(), alphaTested(mat) ? m.positions.size() : 0u);
            if (mat.alphaTexture >= 0) {
                EXPECT_LT(size_t(mat.alphaTexture), s.alphaTextures.size());
            }
        }
    }
}

TEST(FoliageSceneFiles, ShippedFoliageScenesLoad) {
    const fs::path folder = fs::path(SHADOWLAB_SOURCE_DIR) / "assets/scenes";
    for (const char* name : {"foliage", "fence", "foliage_dueling", "foliage_motion"}) {
        SCOPED_TRACE(name);
        const Scene s = loadScene(folder / (std::string(name) + ".json"));
        EXPECT_TRUE(s.hasAlphaMasked());
        EXPECT_TRUE(s.camera.has_value());
        ASSERT_EQ(s.lights.size(), 1u);
        EXPECT_GT(s.triangleCount(), 100u);
        EXPECT_LT(s.triangleCount(), 100000u);  // lavapipe renders them in well under a second
        std::printf("%s: %zu triangles\n", name, s.triangleCount());
        const float facing = glm::dot(s.camera->forward, glm::normalize(s.lights[0].direction));
        if (std::string(name) == "foliage_dueling") {
            EXPECT_LT(facing, -0.9f);  // the camera looks into the light
        } else {
            EXPECT_GT(facing, -0.5f);
        }
        if (std::string(name) == "foliage_motion") {
            ASSERT_TRUE(s.animation.has_value());
            EXPECT_GT(s.animation->lightRotationSpeed, 0.0f);
            EXPECT_GE(s.animation->cameraPath.size(), 2u);
        }
    }
}

}  // namespace
}  // namespace shadowlab::scene
