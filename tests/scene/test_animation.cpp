// Scene animation evaluated at a time: camera path interpolation and looping, the light's turn
// about +Y, the moving object's displacement (zero at the start and every period), and the
// animated scene copy leaving the other meshes alone.

#include "framework/scene/animation.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace shadowlab::scene {
namespace {

view::Camera cam(double x, glm::vec3 forward) {
    view::Camera c;
    c.position = {x, 1.0, 0.0};
    c.forward = glm::normalize(forward);
    return c;
}

TEST(Animation, CameraPathInterpolatesAndLoops) {
    Animation a;
    a.cameraPath = {cam(0.0, {0, 0, -1}), cam(10.0, {1, 0, 0})};
    EXPECT_DOUBLE_EQ(cameraAt(a, 0.0).position.x, 0.0);
    EXPECT_DOUBLE_EQ(cameraAt(a, 0.25).position.x, 2.5);
    EXPECT_DOUBLE_EQ(cameraAt(a, 1.0).position.x, 10.0);
    EXPECT_DOUBLE_EQ(cameraAt(a, 1.5).position.x, 5.0);  // back towards the first key
    EXPECT_DOUBLE_EQ(cameraAt(a, 2.25).position.x, 2.5);  // looped
    EXPECT_DOUBLE_EQ(cameraAt(a, -0.75).position.x, 7.5);  // -0.75 is 1.25 on the loop
    const view::Camera mid = cameraAt(a, 0.5);
    EXPECT_NEAR(glm::length(mid.forward), 1.0f, 1e-6f);
    EXPECT_NEAR(mid.forward.x, std::sqrt(0.5f), 1e-6f);
    EXPECT_THROW(cameraAt(Animation{}, 0.0), std::invalid_argument);
}

TEST(Animation, LightTurnsAboutY) {
    Animation a;
    a.lightRotationSpeed = float(std::numbers::pi / 2.0);  // a quarter turn per second
    view::Light l;
    l.direction = {1.0f, -1.0f, 0.0f};
    l.position = {2.0, 5.0, 0.0};
    const view::Light t1 = lightAt(a, l, 1.0);
    EXPECT_NEAR(t1.position.x, 0.0, 1e-6);  // the speed is a float
    EXPECT_NEAR(t1.position.z, -2.0, 1e-6);
    EXPECT_NEAR(t1.position.y, 5.0, 1e-12);
    EXPECT_NEAR(glm::length(t1.direction), 1.0f, 1e-6f);
    EXPECT_NEAR(t1.direction.y, -std::sqrt(0.5f), 1e-6f);
    const view::Light t0 = lightAt(a, l, 0.0);
    EXPECT_EQ(t0.direction, l.direction);
}

TEST(Animation, MovingObjectReturnsEveryPeriod) {
    Animation a;
    a.movingMesh = 1;
    a.movingMeshCount = 1;
    a.movingAxis = {1.0f, 0.0f, 0.0f};
    EXPECT_EQ(movingOffset(a, 0.0), glm::vec3(0.0f));
    EXPECT_NEAR(movingOffset(a, 2.0).x, 4.0 / std::numbers::pi, 1e-6);  // farthest at t = 2
    EXPECT_NEAR(movingOffset(a, 4.0).x, 0.0, 1e-6);
    // Its velocity is the file's axis * sin(pi t / 2): the derivative at t = 1 is the axis.
    const double h = 1e-4;
    EXPECT_NEAR((movingOffset(a, 1.0 + h).x - movingOffset(a, 1.0 - h).x) / (2 * h), 1.0, 1e-3);

    Scene s;
    s.meshes.resize(3);
    for (Mesh& m : s.meshes) m.positions = {{0, 0, 0}};
    s.animation = a;
    const Scene moved = animatedScene(s, 2.0);
    EXPECT_EQ(moved.meshes[0].positions[0], glm::vec3(0.0f));
    EXPECT_NEAR(moved.meshes[1].positions[0].x, 4.0 / std::numbers::pi, 1e-6);
    EXPECT_EQ(moved.meshes[2].positions[0], glm::vec3(0.0f));
    EXPECT_EQ(s.meshes[1].positions[0], glm::vec3(0.0f)) << "the base scene is not changed";
}

}  // namespace
}  // namespace shadowlab::scene
