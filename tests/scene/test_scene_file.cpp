// Scene description files: every key parsed, unknown keys refused by name, and the files
// shipped in assets/scenes all load.

#include <cmath>

#include <gtest/gtest.h>

#include "framework/scene/load.h"
#include "framework/scene/scene_error.h"
#include "tests/scene/test_util.h"

namespace shadowlab::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::TempDir;

json boxesOnly() {
    return {{"procedural", json::array({{{"type", "groundWithBoxes"}, {"seed", 3}}})}};
}

void expectRefused(const fs::path& file, const std::string& fragment) {
    try {
        loadScene(file);
        ADD_FAILURE() << "loaded but should have been refused (" << fragment << ")";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(file.filename().string()), std::string::npos) << what;
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
}

TEST(SceneFile, FullDescription) {
    TempDir dir;
    dir.write("models/quad.gltf",
              test::tinyGltf(test::quadPositions(), test::quadIndices()).dump());
    const json desc = {
        {"name", "test scene"},
        {"origin", {1000, 0, 0}},
        {"models", json::array({{{"path", "models/quad.gltf"},
                                 {"name", "quad"},
                                 {"transform",
                                  {{"translate", {1000, 2, 0}},
                                   {"rotate", {{"axis", {0, 1, 0}}, {"degrees", 90}}},
                                   {"scale", 2}}}}})},
        {"procedural",
         json::array(
             {{{"type", "groundWithBoxes"},
               {"name", "boxes"},
               {"seed", 7},
               {"triangles", 5000},
               {"size", 20},
               {"count", 10},
               {"thickness", 0.1},
               {"transform", {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1000, 0, 0, 1}}}}}})},
        {"camera",
         {{"position", {1010, 5, 10}},
          {"target", {1000, 0, 0}},
          {"up", {0, 1, 0}},
          {"fovY", 60},
          {"near", 0.1},
          {"far", 100}}},
        {"lights", json::array({{{"type", "directional"},
                                 {"direction", {0, -2, 0}},
                                 {"color", {1, 0.5, 0.5}},
                                 {"intensity", 2}},
                                {{"type", "spot"},
                                 {"position", {1000, 10, 0}},
                                 {"direction", {0, -1, 0}},
                                 {"coneAngle", 30}}})},
        {"animation",
         {{"cameraPath", json::array({{{"position", {1000, 5, 5}}, {"forward", {0, 0, -1}}}})},
          {"lightRotationSpeed", 90},
          {"movingObject", {{"object", "quad"}, {"axis", {0, 1, 0}}}}}},
    };
    const Scene s = loadScene(dir.write("scene.json", desc.dump()));
    EXPECT_EQ(s.name, "test scene");
    EXPECT_EQ(s.origin.x, 1000.0);
    ASSERT_GE(s.meshes.size(), 2u);
    // The quad: 2x scale, rotated 90 degrees about Y (x -> -z), translated by (1000, 2, 0),
    // stored relative to the origin (1000, 0, 0).
    const Mesh& quad = s.meshes[0];
    EXPECT_EQ(quad.indices.size(), 6u);
    for (const glm::vec3& p : quad.positions) {
        EXPECT_NEAR(p.y, 2.0f, 1e-5f);
        EXPECT_LE(p.z, 1e-5f);
        EXPECT_GE(p.z, -2.0f - 1e-5f);
    }
    const size_t boxes = s.triangleCount() - 2;
    EXPECT_NEAR(double(boxes), 5000.0, 500.0);
    EXPECT_LT(s.bounds().max.x, 11.0f);  // 20 m ground around local 0, not at 1000
    ASSERT_TRUE(s.camera.has_value());
    EXPECT_NEAR(s.camera->fovY, 60.0f * 3.14159265f / 180.0f, 1e-5f);
    EXPECT_NEAR(glm::length(s.camera->forward), 1.0f, 1e-5f);
    EXPECT_LT(s.camera->forward.x, 0.0f);
    EXPECT_NEAR(glm::dot(s.camera->forward, s.camera->up), 0.0f, 1e-5f);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].type, view::LightType::Directional);
    EXPECT_NEAR(s.lights[0].direction.y, -1.0f, 1e-6f);
    EXPECT_EQ(s.lights[1].type, view::LightType::Spot);
    EXPECT_NEAR(s.lights[1].coneAngle, 30.0f * 3.14159265f / 180.0f, 1e-5f);
    ASSERT_TRUE(s.animation.has_value());
    EXPECT_EQ(s.animation->cameraPath.size(), 1u);
    EXPECT_NEAR(s.animation->lightRotationSpeed, 3.14159265f / 2.0f, 1e-5f);
    EXPECT_EQ(s.animation->movingMesh, 0);
    EXPECT_EQ(s.animation->movingMeshCount, 1);
}

TEST(SceneFile, UnknownKeysAreRefusedAtEveryLevel) {
    TempDir dir;
    json top = boxesOnly();
    top["lightz"] = json::array();
    expectRefused(dir.write("top.json", top.dump()), "unknown key 'lightz'");
    json proc = boxesOnly();
    proc["procedural"][0]["colour"] = 1;
    expectRefused(dir.write("proc.json", proc.dump()), "unknown key 'colour'");
    json tr = boxesOnly();
    tr["procedural"][0]["transform"] = {{"rotate", {{"axis", {0, 1, 0}}, {"degree", 5}}}};
    expectRefused(dir.write("tr.json", tr.dump()), "unknown key 'degree'");
    json cam = boxesOnly();
    cam["camera"] = {
        {"position", {0, 1, 0}}, {"target", {0, 0, 0}}, {"up", {1, 0, 0}}, {"fov", 40}};
    expectRefused(dir.write("cam.json", cam.dump()), "unknown key 'fov'");
    json anim = boxesOnly();
    anim["animation"] = {{"movingObject", {{"object", "x"}, {"axis", {1, 0, 0}}, {"speed", 1}}}};
    expectRefused(dir.write("anim.json", anim.dump()), "unknown key 'speed'");
}

TEST(SceneFile, BadValuesAreRefused) {
    TempDir dir;
    json t = boxesOnly();
    t["procedural"][0]["type"] = "teapot";
    expectRefused(dir.write("type.json", t.dump()), "teapot");
    json l = boxesOnly();
    l["lights"] = json::array({{{"type", "spot"}, {"direction", {0, -1, 0}}}});
    expectRefused(dir.write("spot.json", l.dump()), "position");
    json c = boxesOnly();
    c["camera"] = {{"position", {0, 1, 0}}, {"target", {0, 0, 0}}};  // up parallel to view
    expectRefused(dir.write("up.json", c.dump()), "parallel");
    json m = boxesOnly();
    m["models"] = json::array({{{"path", "missing.glb"}}});
    expectRefused(dir.write("models.json", m.dump()), "missing.glb");
    json moving = boxesOnly();
    moving["animation"] = {{"movingObject", {{"object", "nobody"}, {"axis", {1, 0, 0}}}}};
    expectRefused(dir.write("moving.json", moving.dump()), "nobody");
    expectRefused(dir.write("empty.json", "{}"), "no triangles");
    expectRefused(dir.write("broken.json", "{\"procedural\": ["), "not valid JSON");
    json s = boxesOnly();
    s["procedural"][0]["seed"] = -1;
    expectRefused(dir.write("seed.json", s.dump()), "procedural[0].seed");
}

// "alpha": "opaque" turns every alpha test off (and drops the UVs only it used); a value other
// than test or opaque is refused by name.
TEST(SceneFile, AlphaOpaqueMakesEveryMaterialOpaque) {
    TempDir dir;
    json card = {{"procedural", json::array({{{"type", "checkerCard"}}})}};
    EXPECT_TRUE(loadScene(dir.write("tested.json", card.dump())).hasAlphaMasked());
    card["alpha"] = "opaque";
    const Scene opaque = loadScene(dir.write("opaque.json", card.dump()));
    EXPECT_FALSE(opaque.hasAlphaMasked());
    for (const Mesh& m : opaque.meshes) EXPECT_TRUE(m.uvs.empty()) << m.name;
    card["alpha"] = "translucent";
    expectRefused(dir.write("bad.json", card.dump()), "translucent");
}

TEST(SceneFile, ShippedScenesLoad) {
    const fs::path folder = fs::path(SHADOWLAB_SOURCE_DIR) / "assets/scenes";
    if (!fs::is_directory(folder)) GTEST_SKIP() << folder << " is absent";
    size_t loaded = 0;
    for (const auto& e : fs::directory_iterator(folder)) {
        if (e.path().extension() != ".json") continue;
        SCOPED_TRACE(e.path().string());
        std::ifstream in(e.path());
        const json desc = json::parse(in);
        bool missing = false;  // scenes of external assets are skipped where those are absent
        if (desc.contains("models"))
            for (const json& m : desc["models"])
                missing =
                    missing || !fs::exists(e.path().parent_path() / m["path"].get<std::string>());
        if (missing) continue;
        const Scene s = loadScene(e.path());
        EXPECT_GT(s.triangleCount(), 0u);
        ++loaded;
    }
    EXPECT_GT(loaded, 0u);
}

}  // namespace
}  // namespace shadowlab::scene
