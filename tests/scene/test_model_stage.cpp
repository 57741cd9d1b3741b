// The stage of a bare model (framework/scene/model_stage.h), without a GPU: the side sun's
// angles, the tight framing (every vertex inside the frustum, the model filling most of it) and
// the ground plane (under the model, facing up, holding the shadow for any sun azimuth).

#include <cmath>

#include <gtest/gtest.h>

#include "framework/scene/framing.h"
#include "framework/scene/load.h"
#include "framework/scene/model_stage.h"
#include "framework/scene/procedural.h"
#include "framework/scene/procedural_geometry.h"
#include "tests/scene/test_util.h"

namespace shadowlab::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;

double degrees(double radians) {
    return radians * 180.0 / kPi;
}

// A model of a few boxes of different sizes, off the origin, in a scene far from the world origin.
Scene boxModel() {
    Scene s;
    s.name = "boxes";
    s.origin = glm::dvec3(-2000.0, 10.0, 3000.0);
    s.materials.assign(1, defaultMaterial());
    Mesh m;
    addBox(m, {3.0f, 1.0f, -2.0f}, {1.0f, 1.0f, 1.0f}, 0.3f);
    addBox(m, {4.5f, 0.5f, -1.0f}, {0.4f, 0.5f, 0.6f}, 1.1f);
    addBox(m, {2.0f, 2.0f, -3.5f}, {0.3f, 2.0f, 0.3f}, 0.0f);
    s.meshes.push_back(std::move(m));
    return s;
}

// Image-plane coordinates of a world point as a fraction of the half field of view (|x| <= 1:
// inside), and its depth.
struct Projected {
    double x, y, depth;
};
Projected project(const view::Camera& cam, float aspect, const glm::dvec3& world) {
    const glm::dvec3 v = world - cam.position;
    const glm::dvec3 f(cam.forward), u(cam.up);
    const glm::dvec3 r = glm::normalize(glm::cross(f, u));
    const double depth = glm::dot(v, f);
    const double tanY = std::tan(0.5 * double(cam.fovY));
    return {glm::dot(v, r) / (depth * tanY * aspect), glm::dot(v, u) / (depth * tanY), depth};
}

// The share of the limiting half field of view the scene's vertices span (1: edge to edge).
double fill(const Scene& s, const view::Camera& cam, float aspect) {
    double lo[2] = {1e30, 1e30}, hi[2] = {-1e30, -1e30};
    for (const Mesh& m : s.meshes)
        for (const glm::vec3& p : m.positions) {
            const Projected q = project(cam, aspect, s.origin + glm::dvec3(p));
            lo[0] = std::min(lo[0], q.x), hi[0] = std::max(hi[0], q.x);
            lo[1] = std::min(lo[1], q.y), hi[1] = std::max(hi[1], q.y);
        }
    return std::max(0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]));
}

TEST(ModelStage, FramingHoldsEveryVertexAndFillsTheFrame) {
    for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f, 3.0f}) {
        SCOPED_TRACE(aspect);
        const Scene s = boxModel();
        const view::Camera cam = frameModel(s, aspect);
        EXPECT_NEAR(glm::length(cam.forward), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(cam.forward, cam.up), 0.0f, 1e-5f);
        EXPECT_LT(cam.forward.y, 0.0f);  // from above
        for (const glm::vec3& p : s.meshes[0].positions) {
            const Projected q = project(cam, aspect, s.origin + glm::dvec3(p));
            EXPECT_LE(std::abs(q.x), kStageFill + 1e-4);
            EXPECT_LE(std::abs(q.y), kStageFill + 1e-4);
            EXPECT_GT(q.depth, cam.nearPlane);
            EXPECT_LT(q.depth, cam.farPlane);
        }
        // Tight: the limiting axis is spanned to kStageFill, more than the bounding-sphere
        // framing of scene files does.
        EXPECT_NEAR(fill(s, cam, aspect), kStageFill, 1e-3);
        EXPECT_GT(fill(s, cam, aspect), fill(s, frameCamera(s, aspect), aspect));
    }
    // A long low rod, whose bounding sphere is much larger than what the view sees of it.
    Scene rod = boxModel();
    rod.meshes[0] = Mesh{};
    addBox(rod.meshes[0], {0.0f, 0.1f, 0.0f}, {4.0f, 0.1f, 0.1f}, 0.0f);
    const float aspect = 16.0f / 9.0f;
    EXPECT_NEAR(fill(rod, frameModel(rod, aspect), aspect), kStageFill, 1e-3);
    EXPECT_GT(fill(rod, frameModel(rod, aspect), aspect),
              1.3 * fill(rod, frameCamera(rod, aspect), aspect));
}

TEST(ModelStage, SunIsSidewaysAndThirtyFiveDegreesUp) {
    const Scene s = boxModel();
    for (const view::Camera& cam : {frameModel(s, 16.0f / 9.0f), frameCamera(s, 1.0f)}) {
        const view::Light sun = sideSun(cam);
        EXPECT_EQ(sun.type, view::LightType::Directional);
        EXPECT_NEAR(glm::length(sun.direction), 1.0f, 1e-5f);
        EXPECT_NEAR(degrees(std::asin(-double(sun.direction.y))), 35.0, 0.01);
        const glm::dvec2 view = glm::normalize(glm::dvec2(cam.forward.x, cam.forward.z));
        const glm::dvec2 travel = glm::normalize(glm::dvec2(sun.direction.x, sun.direction.z));
        const double azimuth = degrees(std::acos(glm::dot(view, travel)));
        EXPECT_GE(azimuth, 90.0);
        EXPECT_LE(azimuth, 120.0);
        EXPECT_NEAR(azimuth, kStageSunAzimuthDeg, 0.01);
    }
    // Looking straight down: still a valid sun at the elevation.
    view::Camera down;
    down.forward = {0.0f, -1.0f, 0.0f};
    down.up = {0.0f, 0.0f, -1.0f};
    EXPECT_NEAR(degrees(std::asin(-double(sideSun(down).direction.y))), 35.0, 0.01);
}

TEST(ModelStage, GroundLiesUnderTheModelAndHoldsItsShadow) {
    const Scene s = boxModel();
    const Bounds b = s.bounds();
    const Mesh g = groundPlane(b);
    ASSERT_EQ(g.indices.size(), 6u);
    const float largest = std::max({b.extent().x, b.extent().y, b.extent().z});
    for (const glm::vec3& p : g.positions) EXPECT_NEAR(p.y, b.min.y - kGroundDrop * largest, 1e-5f);
    for (size_t t = 0; t < g.indices.size(); t += 3) {
        const glm::vec3 a = g.positions[g.indices[t]], c = g.positions[g.indices[t + 1]],
                        d = g.positions[g.indices[t + 2]];
        EXPECT_GT(glm::cross(c - a, d - a).y, 0.0f);  // counter-clockwise from above: faces up
    }
    for (const glm::vec3& n : g.normals) EXPECT_EQ(n, glm::vec3(0.0f, 1.0f, 0.0f));
    Bounds ground;
    for (const glm::vec3& p : g.positions) ground.extend(p);
    // The shadow of every top corner, for a 35-degree sun from every azimuth, falls on it.
    for (int az = 0; az < 360; az += 15) {
        const double a = az * kPi / 180.0, el = kStageSunElevationDeg * kPi / 180.0;
        const glm::dvec3 dir(std::cos(a) * std::cos(el), -std::sin(el), std::sin(a) * std::cos(el));
        for (int corner = 0; corner < 4; ++corner) {
            const glm::dvec3 top((corner & 1) ? b.max.x : b.min.x, b.max.y,
                                 (corner & 2) ? b.max.z : b.min.z);
            const glm::dvec3 hit = top + dir * ((top.y - ground.min.y) / -dir.y);
            EXPECT_GE(hit.x, ground.min.x - 1e-4);
            EXPECT_LE(hit.x, ground.max.x + 1e-4);
            EXPECT_GE(hit.z, ground.min.z - 1e-4);
            EXPECT_LE(hit.z, ground.max.z + 1e-4);
        }
    }
}

TEST(ModelStage, StageAddsTheGroundAndKeepsItInTheClipRange) {
    Scene s = boxModel();
    const view::Camera alone = frameModel(s, 16.0f / 9.0f);
    stageModel(s, 16.0f / 9.0f, GroundChoice::SceneDefault);
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.meshes[1].name, "ground");
    EXPECT_EQ(s.materials[s.meshes[1].material].name, "ground");
    EXPECT_FALSE(alphaTested(s.materials[s.meshes[1].material]));
    ASSERT_TRUE(s.camera);
    ASSERT_EQ(s.lights.size(), 1u);
    // Framed on the model alone; the clip planes take the ground in.
    EXPECT_EQ(s.camera->position, alone.position);
    EXPECT_EQ(s.camera->forward, alone.forward);
    for (const glm::vec3& p : s.meshes[1].positions) {
        const Projected q = project(*s.camera, 16.0f / 9.0f, s.origin + glm::dvec3(p));
        EXPECT_LT(q.depth, s.camera->farPlane);
    }
    EXPECT_LE(s.camera->nearPlane, alone.nearPlane);
    EXPECT_EQ(s.lights[0], sideSun(*s.camera));

    Scene bare = boxModel();
    stageModel(bare, 1.0f, GroundChoice::Off);
    EXPECT_EQ(bare.meshes.size(), 1u);
    EXPECT_TRUE(bare.camera);
}

TEST(ModelStage, GroundChoiceSpellings) {
    for (const char* on : {"on", "ON", "true", "yes", "1"})
        EXPECT_EQ(parseGroundChoice(on), GroundChoice::On) << on;
    for (const char* off : {"off", "false", "No", "0"})
        EXPECT_EQ(parseGroundChoice(off), GroundChoice::Off) << off;
    for (const char* bad : {"maybe", "", "2", "auto"}) EXPECT_FALSE(parseGroundChoice(bad)) << bad;
}

TEST(ModelStage, SceneFilesAskForAGroundByKey) {
    test::TempDir dir;
    const nlohmann::json boxes = {{"procedural", {{{"type", "hairball"}, {"triangles", 2000}}}}};
    nlohmann::json with = boxes;
    with["ground"] = true;
    EXPECT_TRUE(loadScene(dir.write("with.json", with.dump())).ground);
    EXPECT_FALSE(loadScene(dir.write("without.json", boxes.dump())).ground);
    nlohmann::json bad = boxes;
    bad["ground"] = "maybe";
    try {
        loadScene(dir.write("bad.json", bad.dump()));
        ADD_FAILURE() << "\"ground\": \"maybe\" was accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("ground: expected true or false"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace shadowlab::scene
