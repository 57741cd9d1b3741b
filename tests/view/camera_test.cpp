#include "framework/view/camera.h"

#include <cmath>

#include <gtest/gtest.h>

#include "framework/view/view_math.h"
#include "tests/view/view_test_util.h"

namespace shadowlab::view {
namespace {

using test::finiteMatrix;
using test::toNdc;

void expectOrthonormalRotation(const glm::mat4& m) {
    const glm::mat3 r(m);
    const glm::mat3 rrt = r * glm::transpose(r);
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(rrt[c][k], c == k ? 1.0f : 0.0f, 1e-5f);
    EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-5f);
}

TEST(Camera, ProjectionMapsNearToZeroAndFarToOne) {
    Camera cam;
    cam.nearPlane = 0.1f;
    cam.farPlane = 100.0f;
    const glm::mat4 p = cam.projection(16.0f / 9.0f);
    EXPECT_NEAR(toNdc(p, {0, 0, -0.1f}).z, 0.0f, 1e-6f);
    EXPECT_NEAR(toNdc(p, {0, 0, -100.0f}).z, 1.0f, 1e-6f);
    EXPECT_NEAR(toNdc(p, {0.3f, -0.2f, -10.0f}).z, toNdc(p, {0, 0, -10.0f}).z, 1e-7f);
}

TEST(Camera, ProjectionFrustumCornersAndVulkanYDown) {
    Camera cam;
    cam.fovY = 1.0f;
    cam.nearPlane = 0.5f;
    cam.farPlane = 50.0f;
    const float aspect = 2.0f;
    const glm::mat4 p = cam.projection(aspect);
    for (float d : {cam.nearPlane, 7.0f, cam.farPlane}) {
        const float h = d * std::tan(0.5f * cam.fovY);
        const float w = h * aspect;
        // Top-right of the view (x right, y up) is NDC (+1, -1): Vulkan's y points down.
        const glm::vec3 tr = toNdc(p, {w, h, -d});
        EXPECT_NEAR(tr.x, 1.0f, 1e-5f);
        EXPECT_NEAR(tr.y, -1.0f, 1e-5f);
        const glm::vec3 bl = toNdc(p, {-w, -h, -d});
        EXPECT_NEAR(bl.x, -1.0f, 1e-5f);
        EXPECT_NEAR(bl.y, 1.0f, 1e-5f);
    }
}

TEST(Camera, DefaultViewLooksDownMinusZ) {
    Camera cam;
    const glm::mat4 v = cam.viewRotation();
    const glm::vec3 ahead = glm::vec3(v * glm::vec4(0, 0, -5, 1));
    EXPECT_NEAR(ahead.z, -5.0f, 1e-6f);
    const glm::vec3 up = glm::vec3(v * glm::vec4(0, 1, 0, 0));
    EXPECT_NEAR(up.y, 1.0f, 1e-6f);
    // Rotation only: the origin (the camera) stays at the origin.
    const glm::vec4 o = v * glm::vec4(0, 0, 0, 1);
    EXPECT_EQ(o, glm::vec4(0, 0, 0, 1));
}

TEST(Camera, ViewRotationIsOrthonormalForArbitraryInput) {
    Camera cam;
    cam.forward = glm::vec3(0.3f, -0.5f, 0.8f);  // not unit
    cam.up = glm::vec3(0.1f, 1.0f, 0.2f);        // not orthogonal
    const glm::mat4 v = cam.viewRotation();
    expectOrthonormalRotation(v);
    const glm::vec3 f = glm::normalize(cam.forward);
    const glm::vec3 mapped = glm::mat3(v) * f;
    EXPECT_NEAR(mapped.z, -1.0f, 1e-6f);
}

TEST(Camera, DegenerateForwardAndUpGiveFiniteMatrices) {
    const glm::vec3 cases[][2] = {
        {{0, 1, 0}, {0, 1, 0}},    // forward == up
        {{0, -1, 0}, {0, 1, 0}},   // forward == -up
        {{1, 0, 0}, {2, 0, 0}},    // parallel, different lengths
        {{0, 0, 0}, {0, 1, 0}},    // zero forward
        {{0, 0, -1}, {0, 0, 0}},   // zero up
        {{NAN, 0, 0}, {0, 1, 0}},  // non-finite forward
        {{0, 0, -1}, {INFINITY, 1, 0}},
    };
    for (const auto& c : cases) {
        Camera cam;
        cam.forward = c[0];
        cam.up = c[1];
        const glm::mat4 v = cam.viewRotation();
        ASSERT_TRUE(finiteMatrix(v));
        expectOrthonormalRotation(v);
        EXPECT_TRUE(finiteMatrix(cam.projection(1.5f) * v));
    }
}

TEST(Camera, LookingStraightDownKeepsScreenTopTowardsMinusZ) {
    Camera cam;
    cam.forward = {0, -1, 0};
    cam.up = {0, 1, 0};
    const ViewFrame f = cameraFrame(cam.forward, cam.up);
    EXPECT_NEAR(f.up.z, -1.0f, 1e-6f);
    EXPECT_NEAR(f.right.x, 1.0f, 1e-6f);
}

TEST(Camera, DegenerateLensParametersGiveFiniteProjection) {
    Camera cam;
    cam.fovY = 0.0f;
    cam.nearPlane = 0.0f;
    cam.farPlane = -1.0f;
    EXPECT_TRUE(finiteMatrix(cam.projection(0.0f)));
    cam.fovY = NAN;
    cam.nearPlane = 2.0f;
    cam.farPlane = 2.0f;
    EXPECT_TRUE(finiteMatrix(cam.projection(NAN)));
}

TEST(Camera, FarFromOriginProjectsLikeAtOrigin) {
    // Same configuration twice: camera + point near the origin, and translated by ~1e6.
    const glm::dvec3 offset(1.0e6 + 0.123, -2.0e6 + 0.456, 1.5e6 + 0.789);
    const glm::dvec3 localCam(0.25, 1.5, 3.0);
    const glm::dvec3 localPoint(0.6, 1.1, -2.7);

    Camera nearCam;
    nearCam.position = localCam;
    nearCam.forward = glm::normalize(glm::vec3(0.1f, -0.2f, -1.0f));
    Camera farCam = nearCam;
    farCam.position = localCam + offset;

    const glm::mat4 vpNear = nearCam.projection(1.0f) * nearCam.viewRotation();
    const glm::mat4 vpFar = farCam.projection(1.0f) * farCam.viewRotation();
    const glm::vec3 a = toNdc(vpNear, nearCam.toCameraRelative(localPoint));
    const glm::vec3 b = toNdc(vpFar, farCam.toCameraRelative(localPoint + offset));
    // The only difference is the double rounding of localPoint + offset (~1e-10 world units).
    EXPECT_NEAR(a.x, b.x, 1e-6f);
    EXPECT_NEAR(a.y, b.y, 1e-6f);
    EXPECT_NEAR(a.z, b.z, 1e-6f);

    // For contrast, fp32 world coordinates would be off by a visible fraction of the screen.
    const glm::vec3 naiveRel = glm::vec3(localPoint + offset) - glm::vec3(farCam.position);
    const glm::vec3 c = toNdc(vpFar, naiveRel);
    EXPECT_GT(glm::length(glm::vec2(c) - glm::vec2(a)), 1e-3f);
}

}  // namespace
}  // namespace shadowlab::view
