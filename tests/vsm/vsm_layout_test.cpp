// The VSM's host layout without a device: the clipmap levels' windows follow the camera by
// whole pages on a world-fixed page grid (so a world point keeps its page and texel, which is
// what makes pages cacheable), the depth range holds the scene, and moved meshes are found.

#include <cmath>

#include <gtest/gtest.h>

#include "techniques/vsm/vsm_layout.h"

namespace shadowlab::vsm {
namespace {

view::Light testSun() {
    view::Light l;
    l.direction = glm::normalize(glm::vec3(-0.6f, -0.65f, -0.45f));
    return l;
}

// Window texel coordinates and depth of world point w in level l for a camera at `camera`.
glm::dvec3 texelOf(const VsmLevel& l, const glm::dvec3& w, const glm::dvec3& camera,
                   uint32_t virtualTexels) {
    const glm::vec4 c = l.viewProj * glm::vec4(glm::vec3(w - camera), 1.0f);
    return {(c.x * 0.5 + 0.5) * virtualTexels, (c.y * 0.5 + 0.5) * virtualTexels, c.z};
}

TEST(VsmLayout, AWorldPointKeepsItsPageAndTexelWhileTheCameraMoves) {
    LayoutSettings s;
    const glm::dvec3 lo(-20.0, 0.0, -20.0), hi(20.0, 8.0, 20.0);
    const LayoutEpoch e = makeEpoch(testSun(), lo, hi, s, 1e-3);
    const glm::dvec3 world(3.25, 0.5, -4.75);
    const glm::dvec3 cameraA(0.0, 2.0, 6.0), cameraB(1.7, 2.3, 4.9);
    const auto a = makeLevels(e, cameraA, s, {});
    const auto b = makeLevels(e, cameraB, s, {});
    ASSERT_EQ(a.size(), s.levels);
    int windowsHolding = 0;
    for (uint32_t k = 0; k < s.levels; ++k) {
        SCOPED_TRACE("level " + std::to_string(k));
        // Each level is twice the last's, and the camera sits near the window's middle.
        if (k > 0) EXPECT_FLOAT_EQ(a[k].texel.x, 2.0f * a[k - 1].texel.x);
        const glm::dvec3 tc = texelOf(a[k], cameraA, cameraA, s.virtualTexels);
        EXPECT_NEAR(tc.x / s.virtualTexels, 0.5, 1.0 / s.pagesPerSide());
        EXPECT_NEAR(tc.y / s.virtualTexels, 0.5, 1.0 / s.pagesPerSide());
        const glm::dvec3 ta = texelOf(a[k], world, cameraA, s.virtualTexels);
        const glm::dvec3 tb = texelOf(b[k], world, cameraB, s.virtualTexels);
        auto inside = [&](const glm::dvec3& t) {
            return t.x >= 0 && t.y >= 0 && t.x < s.virtualTexels && t.y < s.virtualTexels;
        };
        if (!inside(ta) || !inside(tb)) continue;  // the finest windows hold only the camera
        ++windowsHolding;
        // Absolute texel = window's first page * page + window texel.
        const glm::dvec2 absA = glm::dvec2(a[k].window) * double(s.pageTexels) + glm::dvec2(ta);
        const glm::dvec2 absB = glm::dvec2(b[k].window) * double(s.pageTexels) + glm::dvec2(tb);
        // fp32 window coordinates below 2^14 texels: about two ulps.
        EXPECT_NEAR(absA.x, absB.x, 4e-3);
        EXPECT_NEAR(absA.y, absB.y, 4e-3);
        EXPECT_NEAR(ta.z, tb.z, 1e-6);
    }
    EXPECT_GE(windowsHolding, 4) << "the point lies in the coarser levels' windows";
}

TEST(VsmLayout, TheDepthRangeHoldsTheSceneAndTheAutoExtentSpansIt) {
    LayoutSettings s;
    const glm::dvec3 lo(-20.0, 0.0, -20.0), hi(20.0, 8.0, 20.0);
    const double pixelAngle = 1e-3;
    const LayoutEpoch e = makeEpoch(testSun(), lo, hi, s, pixelAngle);
    EXPECT_TRUE(epochHolds(e, lo, hi));
    EXPECT_FALSE(epochHolds(e, lo, hi + glm::dvec3(0.0, 40.0, 0.0)));
    const auto levels = makeLevels(e, glm::dvec3(0.0, 2.0, 6.0), s, {});
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y,
                                (i & 4) ? hi.z : lo.z);
        const double z =
            texelOf(levels.back(), corner, glm::dvec3(0.0, 2.0, 6.0), s.virtualTexels).z;
        EXPECT_GT(z, 0.0);
        EXPECT_LT(z, 1.0);
    }
    // The coarsest texel: a pixel's footprint twice the diameter away.
    const double diameter = glm::length(hi - lo);
    EXPECT_NEAR(levels.back().texel.x, 2.0 * diameter * pixelAngle, 1e-6);
}

TEST(VsmLayout, MovedMeshesGiveTheirBoxesAndOtherChangesDropEverything) {
    scene::Scene sc;
    scene::Mesh a, b;
    a.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    b.positions = {{5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
    sc.meshes = {a, b};
    const LayoutEpoch e = makeEpoch(testSun(), {-10, -10, -10}, {10, 10, 10}, {}, 1e-3);
    const auto before = meshPrints(sc);
    EXPECT_TRUE(movedBoxes(e, before, before, 4)->empty());
    sc.meshes[1].positions[0].x += 0.5f;
    const auto after = meshPrints(sc);
    const auto boxes = movedBoxes(e, before, after, 4);
    ASSERT_TRUE(boxes.has_value());
    ASSERT_EQ(boxes->size(), 1u);
    // The box holds the moved mesh's old and new corners in light space.
    for (const glm::vec3& p : {glm::vec3(5, 0, 0), glm::vec3(5.5f, 0, 0), glm::vec3(6, 0, 0)}) {
        const glm::vec4 q = lightBox(e, glm::dvec3(p), glm::dvec3(p));
        EXPECT_LE((*boxes)[0].x, q.x + 1e-5f);
        EXPECT_GE((*boxes)[0].z, q.z - 1e-5f);
    }
    EXPECT_FALSE(movedBoxes(e, before, after, 0).has_value()) << "more moved than boxes";
    sc.meshes.pop_back();
    EXPECT_FALSE(movedBoxes(e, before, meshPrints(sc), 4).has_value()) << "a mesh went";
}

}  // namespace
}  // namespace shadowlab::vsm
