// Hand-written glTF / OBJ files, each exercising one validation rule of the loaders.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "framework/scene/load.h"
#include "framework/scene/mesh_validation.h"
#include "framework/scene/scene_error.h"
#include "tests/scene/test_util.h"

namespace shadowlab::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::TempDir;

// Loads `file` expecting a refusal whose message names the file and contains `fragment`.
void expectRefused(const fs::path& file, const std::string& fragment) {
    try {
        loadScene(file);
        ADD_FAILURE() << file << " loaded but should have been refused (" << fragment << ")";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(file.filename().string()), std::string::npos) << what;
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
}

TEST(Validation, TinyValidFileLoads) {
    TempDir dir;
    const fs::path f =
        dir.write("quad.gltf", test::tinyGltf(test::quadPositions(), test::quadIndices()).dump());
    const Scene s = loadScene(f);
    EXPECT_EQ(s.triangleCount(), 2u);
    EXPECT_EQ(s.vertexCount(), 4u);
    ASSERT_EQ(s.meshes.size(), 1u);
    for (const glm::vec3& n : s.meshes[0].normals) EXPECT_NEAR(n.y, 1.0f, 1e-6f);  // generated
}

TEST(Validation, IndexOutOfRangeIsRefused) {
    TempDir dir;
    const fs::path f =
        dir.write("scene.gltf", test::tinyGltf(test::quadPositions(), {0, 1, 7}).dump());
    expectRefused(f, "accessor 1 index 7 is out of range for 4 vertices");
}

TEST(Validation, NonFiniteTrianglesAreDroppedAndCounted) {
    TempDir dir;
    std::vector<glm::vec3> p = test::quadPositions();
    p.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f);
    p.emplace_back(0.0f, std::numeric_limits<float>::infinity(), 0.0f);
    std::vector<uint32_t> idx = test::quadIndices();
    idx.insert(idx.end(), {0, 1, 4, 4, 5, 0});
    const Scene s = loadScene(dir.write("nan.gltf", test::tinyGltf(p, idx).dump()));
    EXPECT_EQ(s.triangleCount(), 2u);
    EXPECT_EQ(s.stats.nonFiniteDropped, 2u);
    EXPECT_EQ(s.vertexCount(), 4u);  // unreferenced vertices are compacted away
}

TEST(Validation, AllNonFiniteIsRefused) {
    TempDir dir;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const fs::path f = dir.write(
        "allnan.gltf", test::tinyGltf({{nan, 0, 0}, {0, 0, 1}, {1, 0, 0}}, {0, 1, 2}).dump());
    expectRefused(f, "contains no triangles");
}

TEST(Validation, DegenerateTrianglesAreDroppedAndCounted) {
    TempDir dir;
    std::vector<glm::vec3> p = test::quadPositions();
    p.emplace_back(2.0f, 0.0f, 0.0f);          // collinear with 0 and 2
    p.emplace_back(1.0f, 0.0f, 1.0f + 1e-9f);  // same as 3 in fp32
    std::vector<uint32_t> idx = test::quadIndices();
    idx.insert(idx.end(), {0, 1, 1, 0, 2, 4, 1, 3, 5});
    const Scene s = loadScene(dir.write("degen.gltf", test::tinyGltf(p, idx).dump()));
    EXPECT_EQ(s.triangleCount(), 2u);
    EXPECT_EQ(s.stats.degenerateDropped, 3u);
}

TEST(Validation, ThinButValidSliverIsKept) {
    TempDir dir;
    // 1 mm high over 10 m: a sliver, not a degenerate triangle.
    const Scene s = loadScene(dir.write(
        "sliver.gltf", test::tinyGltf({{0, 0, 0}, {10, 0, 0}, {5, 0.001f, 0}}, {0, 1, 2}).dump()));
    EXPECT_EQ(s.triangleCount(), 1u);
}

TEST(Validation, UrisMayNotLeaveTheModelFolder) {
    TempDir dir;
    const auto p = test::quadPositions();
    const auto i = test::quadIndices();
    const std::vector<unsigned char> bytes = test::packBuffer(p, i);
    dir.write("outside.bin", std::string(bytes.begin(), bytes.end()));
    dir.write("model/inside.bin", std::string(bytes.begin(), bytes.end()));
    expectRefused(dir.write("model/up.gltf", test::tinyGltf(p, i, "../outside.bin").dump()),
                  "leaves the model's folder");
    expectRefused(dir.write("model/pct.gltf", test::tinyGltf(p, i, "%2e%2e/outside.bin").dump()),
                  "leaves the model's folder");
    expectRefused(dir.write("model/deep.gltf", test::tinyGltf(p, i, "a/../../outside.bin").dump()),
                  "leaves the model's folder");
    expectRefused(dir.write("model/abs.gltf",
                            test::tinyGltf(p, i, (dir.path() / "outside.bin").string()).dump()),
                  "absolute");
    expectRefused(dir.write("model/file.gltf", test::tinyGltf(p, i, "file:///etc/passwd").dump()),
                  "scheme");
    json withImage = test::tinyGltf(p, i, "inside.bin");
    withImage["images"] = json::array({{{"uri", "../../secret.png"}}});
    expectRefused(dir.write("model/image.gltf", withImage.dump()), "image 0 URI");
    // Staying inside (in a sub-folder, or through one and back) is fine.
    dir.write("model/sub/deeper.bin", std::string(bytes.begin(), bytes.end()));
    EXPECT_EQ(
        loadScene(dir.write("model/ok.gltf", test::tinyGltf(p, i, "sub/../inside.bin").dump()))
            .triangleCount(),
        2u);
    EXPECT_EQ(loadScene(dir.write("model/ok2.gltf", test::tinyGltf(p, i, "sub/deeper.bin").dump()))
                  .triangleCount(),
              2u);
}

TEST(Validation, MissingBufferFileIsRefused) {
    TempDir dir;
    expectRefused(
        dir.write("m.gltf",
                  test::tinyGltf(test::quadPositions(), test::quadIndices(), "gone.bin").dump()),
        "gone.bin");
}

TEST(Validation, CyclicNodeGraphIsRefused) {
    TempDir dir;
    json doc = test::tinyGltf(test::quadPositions(), test::quadIndices());
    doc["nodes"] =
        json::array({{{"mesh", 0}, {"children", {1}}}, {{"children", {2}}}, {{"children", {0}}}});
    expectRefused(dir.write("cycle.gltf", doc.dump()), "recursive");
    doc.erase("scenes");
    doc.erase("scene");  // no scene: roots are nodes without parents, and there are none
    expectRefused(dir.write("cycle2.gltf", doc.dump()), "cycle2.gltf");
}

TEST(Validation, SharedSubtreesAreInstanced) {
    TempDir dir;
    json doc = test::tinyGltf(test::quadPositions(), test::quadIndices());
    doc["nodes"] = json::array(
        {{{"children", {2}}, {"translation", {5, 0, 0}}}, {{"children", {2}}}, {{"mesh", 0}}});
    doc["scenes"] = json::array({{{"nodes", {0, 1}}}});
    const Scene s = loadScene(dir.write("dag.gltf", doc.dump()));
    EXPECT_EQ(s.triangleCount(), 4u);
    EXPECT_NEAR(s.bounds().max.x, 6.0f, 1e-5f);
}

TEST(Validation, MissingFileIsRefused) {
    TempDir dir;
    expectRefused(dir.path() / "nope.gltf", "does not exist");
    expectRefused(dir.path() / "nope.obj", "does not exist");
    expectRefused(dir.path() / "nope.json", "does not exist");
    expectRefused(dir.path() / "nope.txt", "does not exist");  // not "extension not supported"
}

// What a user gets wrong is said as it is, not as what a parser made of it.
TEST(Validation, EmptyFilesAndFoldersAreNamedAsSuch) {
    TempDir dir;
    expectRefused(dir.write("empty.glb", ""), "the file is empty");
    expectRefused(dir.write("empty.gltf", ""), "the file is empty");
    expectRefused(dir.write("text.glb", "{\"asset\": {\"version\": \"2.0\"}}"),
                  "not a GLB container");
    fs::create_directories(dir.path() / "models");
    for (const fs::path folder : {dir.path() / "models", dir.path() / "models/"}) {
        try {
            loadScene(folder);
            ADD_FAILURE() << "a folder loaded";
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find("is a folder, not a scene file"),
                      std::string::npos)
                << e.what();
        }
    }
}

// OBJ numbers faces and vertices from 1; so does the refusal.
TEST(Validation, ObjIndicesAreReportedAsTheFileNumbersThem) {
    TempDir dir;
    expectRefused(dir.write("bad.obj", "v 0 0 0\nv 0 0 1\nv 1 0 1\nf 1 2 3\nf 1 2 9\n"),
                  "face 2 of shape '' uses vertex 9, which is out of range for 3 vertices");
}

TEST(Validation, BadRangesAndTypesAreRefused) {
    TempDir dir;
    json doc = test::tinyGltf(test::quadPositions(), test::quadIndices());
    json big = doc;
    big["bufferViews"][0]["byteLength"] = 4096;
    expectRefused(dir.write("view.gltf", big.dump()), "runs past the end of buffer");
    json count = doc;
    count["accessors"][0]["count"] = 1000;
    expectRefused(dir.write("count.gltf", count.dump()), "runs past the end of its bufferView");
    json offset = doc;
    offset["accessors"][1]["byteOffset"] = 4000000000ull;
    expectRefused(dir.write("offset.gltf", offset.dump()), "accessor 1");
    json type = doc;
    type["accessors"][0]["componentType"] = 5123;
    expectRefused(dir.write("type.gltf", type.dump()), "must be VEC3 of FLOAT");
    json itype = doc;
    itype["accessors"][1]["componentType"] = 5126;
    expectRefused(dir.write("itype.gltf", itype.dump()), "unsigned integers");
    json noAcc = doc;
    noAcc["meshes"][0]["primitives"][0]["indices"] = 9;
    expectRefused(dir.write("noacc.gltf", noAcc.dump()), "accessor");
    expectRefused(dir.write("garbage.gltf", "{ not json"), "not valid JSON");
    expectRefused(dir.write("v1.gltf", R"({"asset":{"version":"1.0"}})"), "only glTF 2.0");
    expectRefused(dir.write("short.glb", "glTF\x02"), "truncated");
}

TEST(Validation, TransformsStripsAndMirroring) {
    TempDir dir;
    json doc = test::tinyGltf(test::quadPositions(), {0, 1, 2, 3});  // 4 indices as a strip
    doc["meshes"][0]["primitives"][0]["mode"] = 5;
    doc["nodes"][0]["translation"] = {10, 0, 0};
    doc["nodes"][0]["scale"] = {-1, 1, 1};  // mirrored: winding must be flipped back
    const Scene s = loadScene(dir.write("strip.gltf", doc.dump()));
    ASSERT_EQ(s.triangleCount(), 2u);
    EXPECT_NEAR(s.bounds().min.x, 9.0f, 1e-5f);
    EXPECT_NEAR(s.bounds().max.x, 10.0f, 1e-5f);
    const Mesh& m = s.meshes[0];
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 n = glm::cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                                       m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]);
        EXPECT_GT(n.y, 0.0f) << "triangle " << t / 3 << " faces down";
    }
    for (const glm::vec3& n : m.normals) EXPECT_NEAR(n.y, 1.0f, 1e-5f);
}

TEST(Validation, ObjLoadsAndGeneratesNormals) {
    TempDir dir;
    const fs::path f = dir.write("quad.obj", "v 0 0 0\nv 0 0 1\nv 1 0 1\nv 1 0 0\nf 1 2 3 4\n");
    const Scene s = loadScene(f);
    EXPECT_EQ(s.triangleCount(), 2u);
    for (const glm::vec3& n : s.meshes[0].normals) EXPECT_NEAR(std::abs(n.y), 1.0f, 1e-6f);
    expectRefused(dir.write("bad.obj", "v 0 0 0\nv 0 0 1\nv 1 0 1\nf 1 2 9\n"), "bad.obj");
    expectRefused(dir.write("empty.obj", "# nothing\n"), "contains no triangles");
}

// Found by fuzz_gltf: a normal whose squared length overflows float (1e20) was "usable" and
// normalised to zero; one whose squared length underflows (1e-23) was regenerated. Every
// given normal that is finite and non-zero now normalises to unit length.
TEST(Validation, ExtremeNormalsNormaliseToUnitLength) {
    TempDir dir;
    const fs::path f = dir.write("normals.obj",
                                 "v 0 0 0\nv 1 0 0\nv 0 0 1\nvn 1e20 0 0\nvn 0 1e-23 0\n"
                                 "vn 0 0 3e38\nf 1//1 3//2 2//3\n");
    const Scene s = loadScene(f);
    ASSERT_EQ(s.meshes.size(), 1u);
    for (const glm::vec3& n : s.meshes[0].normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
    m.indices = {0, 2, 1};
    m.normals = {{1e20f, 0, 0}, {0, 1e-23f, 0}, {0, 0, -3e38f}};
    ensureNormals(m);
    EXPECT_EQ(m.normals[0], glm::vec3(1, 0, 0));  // kept, normalised: not regenerated
    EXPECT_EQ(m.normals[1], glm::vec3(0, 1, 0));
    EXPECT_EQ(m.normals[2], glm::vec3(0, 0, -1));
}

}  // namespace
}  // namespace shadowlab::scene
