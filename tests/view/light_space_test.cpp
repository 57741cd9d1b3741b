#include "framework/view/light_space.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "framework/view/view_math.h"
#include "tests/view/view_test_util.h"

namespace shadowlab::view {
namespace {

using test::finiteMatrix;
using test::toNdc;

Light directional(const glm::vec3& dir) {
    Light l;
    l.type = LightType::Directional;
    l.direction = dir;
    return l;
}

Light spot(const glm::dvec3& pos, const glm::vec3& axis, float cone) {
    Light l;
    l.type = LightType::Spot;
    l.position = pos;
    l.direction = axis;
    l.coneAngle = cone;
    return l;
}

// Every corner inside [-1,1]^2 x [0,1] (with float slack) and the box touching the bounds of the
// volume (tight: the largest |x|, |y| reach 1 and depth spans 0..1).
void expectTightFit(const LightSpace& ls, const Box& box, bool checkXY = true) {
    constexpr float kSlack = 1e-5f;
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 n = toNdc(ls.viewProj, box.corner(i));
        lo = glm::min(lo, n);
        hi = glm::max(hi, n);
        if (checkXY) {
            EXPECT_LE(std::abs(n.x), 1.0f + kSlack) << "corner " << i;
            EXPECT_LE(std::abs(n.y), 1.0f + kSlack) << "corner " << i;
        }
        EXPECT_GE(n.z, -kSlack) << "corner " << i;
        EXPECT_LE(n.z, 1.0f + kSlack) << "corner " << i;
    }
    if (checkXY) {
        EXPECT_NEAR(lo.x, -1.0f, 1e-4f);
        EXPECT_NEAR(hi.x, 1.0f, 1e-4f);
        EXPECT_NEAR(lo.y, -1.0f, 1e-4f);
        EXPECT_NEAR(hi.y, 1.0f, 1e-4f);
    }
    EXPECT_NEAR(lo.z, 0.0f, 1e-4f);
    EXPECT_NEAR(hi.z, 1.0f, 1e-4f);
}

const glm::vec3 kAxes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

TEST(LightSpace, BasisIsOrthonormalForEveryAxisAndNearAxes) {
    std::vector<glm::vec3> dirs(std::begin(kAxes), std::end(kAxes));
    dirs.push_back({1e-7f, -1.0f, 0.0f});
    dirs.push_back({0.0f, 1e-7f, -1.0f});
    dirs.push_back({0.0f, 0.0f, -0.0f + -1.0f});
    dirs.push_back({-0.4f, -1.0f, -0.3f});
    for (const glm::vec3& d : dirs) {
        const glm::mat4 v = lightView(directional(d), glm::dvec3(0.0));
        ASSERT_TRUE(finiteMatrix(v));
        const glm::mat3 r(v);
        const glm::mat3 rrt = r * glm::transpose(r);
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(rrt[c][k], c == k ? 1.0f : 0.0f, 1e-6f);
        EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-6f);
        // The light looks down its view -Z.
        const glm::vec3 mapped = r * glm::normalize(d);
        EXPECT_NEAR(mapped.z, -1.0f, 1e-6f);
    }
}

TEST(LightSpace, OrthonormalBasisIsRightHanded) {
    for (const glm::vec3& n : kAxes) {
        glm::vec3 b1, b2;
        orthonormalBasis(n, b1, b2);
        const glm::vec3 c = glm::cross(b1, b2);
        EXPECT_NEAR(glm::distance(c, n), 0.0f, 1e-6f);
    }
}

TEST(LightSpace, DirectionalFitIsTightForAxisAndObliqueLights) {
    const Box box{{-3.0f, -0.5f, -8.0f}, {4.0f, 2.5f, -1.0f}};
    std::vector<glm::vec3> dirs(std::begin(kAxes), std::end(kAxes));
    dirs.push_back({-0.4f, -1.0f, -0.3f});
    dirs.push_back({0.7f, 0.1f, 0.05f});
    for (const glm::vec3& d : dirs) {
        const LightSpace ls = fitDirectional(directional(d), box);
        ASSERT_TRUE(finiteMatrix(ls.viewProj));
        EXPECT_TRUE(ls.orthographic);
        EXPECT_LT(ls.nearDepth, ls.farDepth);
        expectTightFit(ls, box);
    }
}

TEST(LightSpace, DirectionalDepthIncreasesAlongTheLight) {
    const Light light = directional({0, -1, 0});
    const Box box{{-1, -1, -1}, {1, 1, 1}};
    const LightSpace ls = fitDirectional(light, box);
    EXPECT_NEAR(toNdc(ls.viewProj, {0, 1, 0}).z, 0.0f, 1e-6f);  // nearest the light (above)
    EXPECT_NEAR(toNdc(ls.viewProj, {0, -1, 0}).z, 1.0f, 1e-6f);
    EXPECT_NEAR(ls.farDepth - ls.nearDepth, 2.0f, 1e-6f);
}

TEST(LightSpace, FitToBoundsMatchesBoxFitAndHandlesDegenerateBounds) {
    const Light light = directional({0.2f, -1.0f, 0.4f});
    const Box box{{-2, 0, -5}, {2, 3, -1}};
    const LightSpace a = fitDirectional(light, box);
    const Box lsBox = lightSpaceBounds(a.view, box);
    const LightSpace b = fitToBounds(light, glm::dvec3(0.0), lsBox.min, lsBox.max);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_FLOAT_EQ(a.viewProj[c][r], b.viewProj[c][r]);

    // A single point, an empty (GPU reduction found no samples) and an infinite box stay finite.
    const glm::vec3 p(1.0f, 2.0f, -3.0f);
    EXPECT_TRUE(finiteMatrix(fitToBounds(light, {}, p, p).viewProj));
    EXPECT_TRUE(finiteMatrix(fitToBounds(light, {}, glm::vec3(1), glm::vec3(-1)).viewProj));
    EXPECT_TRUE(
        finiteMatrix(fitToBounds(light, {}, glm::vec3(INFINITY), glm::vec3(-INFINITY)).viewProj));
    EXPECT_TRUE(finiteMatrix(fitDirectional(light, Box{}).viewProj));
}

TEST(LightSpace, SpotFitsNearFarAndUsesConeAsFov) {
    const glm::dvec3 camPos(100.0, 0.0, -50.0);
    const Light light = spot(camPos + glm::dvec3(0.0, 10.0, 0.0), {0, -1, 0}, 0.5f);
    const Box box{{-2, -3, -2}, {2, 1, 2}};  // camera-relative; light at y = 10 above it
    const LightSpace ls = fitSpot(light, camPos, box);
    EXPECT_FALSE(ls.orthographic);
    EXPECT_NEAR(ls.nearDepth, 9.0f, 1e-5f);
    EXPECT_NEAR(ls.farDepth, 13.0f, 1e-5f);
    EXPECT_NEAR(glm::distance(ls.lightDirOrPos, glm::vec3(0, 10, 0)), 0.0f, 1e-6f);
    expectTightFit(ls, box, /*checkXY=*/false);
    // A point on the cone's edge lands on the edge of the map.
    const float r = 9.0f * std::tan(0.5f);
    const glm::vec3 n = toNdc(ls.viewProj, glm::vec3(r, 1.0f, 0.0f));
    EXPECT_NEAR(std::max(std::abs(n.x), std::abs(n.y)), 1.0f, 1e-5f);
}

TEST(LightSpace, SpotNearIsClampedPositiveWhenLightIsInsideBounds) {
    const Light light = spot({0.0, 0.0, 0.0}, {0, 0, -1}, 0.7f);
    const Box box{{-5, -5, -20}, {5, 5, 5}};
    const LightSpace ls = fitSpot(light, glm::dvec3(0.0), box);
    EXPECT_GT(ls.nearDepth, 0.0f);
    EXPECT_NEAR(ls.farDepth, 20.0f, 1e-5f);
    EXPECT_TRUE(finiteMatrix(ls.viewProj));
}

TEST(LightSpace, SpotFarFromOriginIsCameraRelative) {
    const glm::dvec3 offset(3e6, -1e6, 2e6);
    const Light nearLight =
        spot({1.0, 8.0, 0.5}, glm::normalize(glm::vec3(0.1f, -1.0f, 0.2f)), 0.6f);
    Light farLight = nearLight;
    farLight.position += offset;
    const glm::dvec3 camNear(0.5, 1.0, 4.0);
    const Box box{{-3, -3, -6}, {3, 1, -1}};
    const LightSpace a = fitSpot(nearLight, camNear, box);
    const LightSpace b = fitSpot(farLight, camNear + offset, box);
    const glm::vec3 p(0.3f, -0.7f, -2.0f);
    EXPECT_NEAR(glm::distance(toNdc(a.viewProj, p), toNdc(b.viewProj, p)), 0.0f, 1e-6f);
}

TEST(LightSpace, ValidateRejectsBadLights) {
    const auto expectThrowContains = [](const Light& l, const std::string& needle) {
        EXPECT_FALSE(isValid(l));
        try {
            validateLight(l);
            ADD_FAILURE() << "no throw for " << needle;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectThrowContains(directional({0, 0, 0}), "zero length");
    expectThrowContains(directional({NAN, -1, 0}), "not finite");
    expectThrowContains(spot({0, 0, 0}, {0, -1, 0}, 0.0f), "cone");
    expectThrowContains(spot({0, 0, 0}, {0, -1, 0}, 1.5708f), "cone");
    expectThrowContains(spot({0, 0, 0}, {0, -1, 0}, NAN), "cone");
    expectThrowContains(spot({0, INFINITY, 0}, {0, -1, 0}, 0.5f), "position");
    Light l = directional({0, -1, 0});
    l.intensity = -1.0f;
    expectThrowContains(l, "intensity");
    l = directional({0, -1, 0});
    l.color.y = NAN;
    expectThrowContains(l, "colour");

    EXPECT_TRUE(isValid(Light{}));
    EXPECT_TRUE(isValid(spot({0, 5, 0}, {0, -1, 0}, 1.5f)));
    EXPECT_THROW(fitDirectional(directional({0, 0, 0}), Box{{0, 0, 0}, {1, 1, 1}}),
                 std::invalid_argument);
    EXPECT_THROW(fitDirectional(spot({0, 5, 0}, {0, -1, 0}, 0.5f), Box{{0, 0, 0}, {1, 1, 1}}),
                 std::invalid_argument);
    EXPECT_THROW(fitDirectional(Light{}, Box{{0, 0, 0}, {NAN, 1, 1}}), std::invalid_argument);
}

TEST(LightSpace, SnapToTexelsIsStableUnderCameraTranslationAndCoversBox) {
    const Light light = directional({-0.4f, -1.0f, -0.3f});
    const uint32_t res = 1024;
    // Constant-size camera-relative box (as a cascade fitted to a bounding sphere would be).
    const Box box{{-10, -2, -10}, {10, 6, 10}};
    const LightSpace unsnapped = fitDirectional(light, box);
    const double texelW = 2.0 / unsnapped.proj[0][0] / (res - 1.0);
    const double texelH = -2.0 / unsnapped.proj[1][1] / (res - 1.0);
    const glm::dmat3 rot(glm::mat3(unsnapped.view));

    // Far from the origin, the camera moves by sub-texel steps; the map's left/bottom edge in
    // world light space must move by whole texels only.
    const glm::dvec3 base(1.0e6, 20.0, -2.0e6);
    double left0 = 0.0, bottom0 = 0.0;
    for (int i = 0; i < 6; ++i) {
        const glm::dvec3 step(0.0137 * i, 0.0021 * i, -0.0093 * i);
        LightSpace ls = fitDirectional(light, box);
        snapToTexels(ls, res, base + step);
        expectTightFit(ls, box, /*checkXY=*/false);
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 n = toNdc(ls.viewProj, box.corner(c));
            EXPECT_LE(std::abs(n.x), 1.0f + 1e-5f);
            EXPECT_LE(std::abs(n.y), 1.0f + 1e-5f);
        }
        const double width = 2.0 / ls.proj[0][0];
        const double height = -2.0 / ls.proj[1][1];
        EXPECT_NEAR(width / texelW, res, 1e-2);  // one texel larger than the fit, same texel
        const double left = -ls.proj[3][0] * width * 0.5 - 0.5 * width;
        const double bottom = ls.proj[3][1] * height * 0.5 - 0.5 * height;
        const glm::dvec3 moved = rot * step;  // camera motion in light space
        if (i == 0) {
            left0 = left;
            bottom0 = bottom;
            continue;
        }
        const double shiftX = (left + moved.x - left0) / texelW;
        const double shiftY = (bottom + moved.y - bottom0) / texelH;
        EXPECT_NEAR(shiftX, std::round(shiftX), 1e-3) << i;
        EXPECT_NEAR(shiftY, std::round(shiftY), 1e-3) << i;
    }
}

TEST(LightSpace, SnapIgnoresPerspective) {
    const Light light = spot({0, 10, 0}, {0, -1, 0}, 0.5f);
    LightSpace ls = fitSpot(light, glm::dvec3(0.0), Box{{-1, -1, -1}, {1, 1, 1}});
    const glm::mat4 before = ls.viewProj;
    snapToTexels(ls, 2048, glm::dvec3(5.0));
    EXPECT_EQ(ls.viewProj, before);
}

}  // namespace
}  // namespace shadowlab::view
