#include "framework/view/camera_controls.h"

#include <cmath>

#include <gtest/gtest.h>

namespace shadowlab::view {
namespace {

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

void expectValidCamera(const Camera& cam) {
    EXPECT_NEAR(glm::length(cam.forward), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(cam.up), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(cam.forward, cam.up), 0.0f, 1e-5f);
}

TEST(OrbitController, DefaultLooksAtTargetFromPlusZ) {
    const OrbitController orbit({1.0, 2.0, 3.0}, 5.0, 0.0f, 0.0f);
    const Camera cam = orbit.camera();
    expectNear(cam.position, {1.0, 2.0, 8.0}, 1e-6);
    EXPECT_NEAR(cam.forward.z, -1.0f, 1e-6f);
    expectValidCamera(cam);
}

TEST(OrbitController, RotateKeepsDistanceAndLooksAtTarget) {
    OrbitController orbit({0.5, -1.0, 2.0}, 4.0, 0.3f, 0.2f);
    orbit.rotate(120.0f, -45.0f);
    const Camera cam = orbit.camera();
    const glm::dvec3 toTarget = orbit.target() - cam.position;
    EXPECT_NEAR(glm::length(toTarget), 4.0, 1e-5);
    const glm::vec3 dir = glm::normalize(glm::vec3(toTarget));
    EXPECT_NEAR(glm::dot(dir, cam.forward), 1.0f, 1e-5f);
    expectValidCamera(cam);
}

TEST(OrbitController, DragRightIncreasesYawDragDownMovesCameraUp) {
    OrbitController orbit({0.0, 0.0, 0.0}, 3.0, 0.0f, 0.0f);
    orbit.rotate(10.0f, 0.0f);
    EXPECT_GT(orbit.yaw(), 0.0f);
    orbit.rotate(0.0f, 10.0f);
    EXPECT_LT(orbit.pitch(), 0.0f);
    EXPECT_GT(orbit.camera().position.y, 0.0);  // camera above the target, looking down
}

TEST(OrbitController, PitchIsClampedAwayFromPoles) {
    OrbitController orbit({0.0, 0.0, 0.0}, 3.0, 0.0f, 0.0f);
    orbit.rotate(0.0f, -1e6f);
    EXPECT_FLOAT_EQ(orbit.pitch(), kPitchLimit);
    expectValidCamera(orbit.camera());
    orbit.rotate(0.0f, 1e6f);
    EXPECT_FLOAT_EQ(orbit.pitch(), -kPitchLimit);
    const Camera cam = orbit.camera();
    expectValidCamera(cam);
    EXPECT_TRUE(std::isfinite(cam.viewRotation()[0][0]));
}

TEST(OrbitController, ZoomScalesDistanceAndClamps) {
    OrbitController orbit({0.0, 0.0, 0.0}, 10.0, 0.0f, 0.0f);
    orbit.zoom(1.0f);
    EXPECT_NEAR(orbit.distance(), 10.0 * std::exp(-0.1), 1e-6);
    orbit.zoom(-1.0f);
    EXPECT_NEAR(orbit.distance(), 10.0, 1e-9);
    orbit.zoom(1e4f);
    EXPECT_DOUBLE_EQ(orbit.distance(), orbit.minDistance);
    orbit.zoom(-1e5f);
    EXPECT_DOUBLE_EQ(orbit.distance(), orbit.maxDistance);
}

TEST(OrbitController, PanMovesTargetInViewPlane) {
    OrbitController orbit({0.0, 0.0, 0.0}, 10.0, 0.0f, 0.0f);
    orbit.pan(100.0f, 0.0f);
    // Default view: right = +X. Dragging right moves the target left, scaled by distance.
    EXPECT_NEAR(orbit.target().x, -100.0 * orbit.panSpeed * 10.0, 1e-6);
    EXPECT_NEAR(orbit.target().y, 0.0, 1e-9);
    EXPECT_NEAR(orbit.target().z, 0.0, 1e-6);
    orbit.pan(0.0f, 50.0f);
    EXPECT_GT(orbit.target().y, 0.0);
}

TEST(OrbitController, IgnoresNonFiniteInput) {
    OrbitController orbit({0.0, 0.0, 0.0}, 10.0, 0.1f, 0.1f);
    orbit.rotate(NAN, 1.0f);
    orbit.zoom(INFINITY);
    orbit.pan(1.0f, NAN);
    EXPECT_FLOAT_EQ(orbit.yaw(), 0.1f);
    EXPECT_DOUBLE_EQ(orbit.distance(), 10.0);
    EXPECT_EQ(orbit.target(), glm::dvec3(0.0));
}

TEST(FlyController, MovesForwardRightAndUp) {
    FlyController fly({0.0, 0.0, 0.0}, 0.0f, 0.0f);
    fly.moveSpeed = 2.0;
    fly.move({.forward = 1.0f}, 0.5f);
    expectNear(fly.position(), {0.0, 0.0, -1.0}, 1e-9);
    fly.move({.right = 1.0f}, 0.5f);
    expectNear(fly.position(), {1.0, 0.0, -1.0}, 1e-9);
    fly.move({.up = -1.0f, .speedScale = 2.0f}, 0.25f);
    expectNear(fly.position(), {1.0, -1.0, -1.0}, 1e-9);
}

TEST(FlyController, DiagonalIsNotFasterAndBadDtIsIgnored) {
    FlyController fly({0.0, 0.0, 0.0}, 0.0f, 0.0f);
    fly.move({.forward = 1.0f, .right = 1.0f}, 1.0f);
    EXPECT_NEAR(glm::length(fly.position()), fly.moveSpeed, 1e-9);
    const glm::dvec3 before = fly.position();
    fly.move({.forward = 1.0f}, -1.0f);
    fly.move({.forward = 1.0f}, NAN);
    EXPECT_EQ(fly.position(), before);
}

TEST(FlyController, LookTurnsRightAndClampsPitch) {
    FlyController fly({0.0, 0.0, 0.0}, 0.0f, 0.0f);
    fly.look(100.0f, 0.0f);
    EXPECT_GT(fly.camera().forward.x, 0.0f);  // turned towards +X (right)
    fly.look(0.0f, -1e6f);
    EXPECT_FLOAT_EQ(fly.pitch(), kPitchLimit);
    expectValidCamera(fly.camera());
    // Moving "right" stays horizontal even when looking almost straight up.
    fly.move({.right = 1.0f}, 1.0f);
    EXPECT_NEAR(fly.position().y, 0.0, 1e-9);
}

TEST(FlyController, StaysPreciseFarFromOrigin) {
    const glm::dvec3 start(1e7, 0.0, -3e6);
    FlyController fly(start, 0.0f, 0.0f);
    fly.moveSpeed = 1.0;
    for (int i = 0; i < 1000; ++i) fly.move({.forward = 1.0f}, 1e-3f);  // 1 mm steps
    EXPECT_NEAR(fly.position().z - start.z, -1.0, 1e-6);
}

TEST(FlyController, CameraKeepsLens) {
    Camera lens;
    lens.fovY = 1.2f;
    lens.nearPlane = 0.3f;
    lens.farPlane = 42.0f;
    const Camera cam = FlyController({1.0, 2.0, 3.0}, 0.5f, -0.2f).camera(lens);
    EXPECT_FLOAT_EQ(cam.fovY, 1.2f);
    EXPECT_FLOAT_EQ(cam.nearPlane, 0.3f);
    EXPECT_FLOAT_EQ(cam.farPlane, 42.0f);
    EXPECT_EQ(cam.position, glm::dvec3(1.0, 2.0, 3.0));
    expectValidCamera(cam);
}

}  // namespace
}  // namespace shadowlab::view
