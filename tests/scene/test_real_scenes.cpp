// Real scenes from ../shared/assets-external (tests/external_assets.h: skipped without the
// folder, failed when it lacks one). Triangle counts are
// checked against an independent count: the glTF JSON is walked here with nlohmann (node
// graph of the default scene, index or vertex counts per primitive), the OBJ's face lines are
// counted; the loader's result plus what it reports as dropped must match exactly.

#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "framework/scene/load.h"
#include "tests/external_assets.h"

namespace shadowlab::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::externalAsset;

json gltfJson(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.compare(0, 4, "glTF") == 0) {
        uint32_t length = 0;
        std::memcpy(&length, bytes.data() + 12, 4);
        return json::parse(bytes.substr(20, length));
    }
    return json::parse(bytes);
}

size_t countNode(const json& doc, size_t node) {
    const json& n = doc["nodes"][node];
    size_t triangles = 0;
    if (n.contains("mesh")) {
        for (const json& p : doc["meshes"][n["mesh"].get<size_t>()]["primitives"]) {
            const int mode = p.value("mode", 4);
            const size_t count =
                p.contains("indices")
                    ? doc["accessors"][p["indices"].get<size_t>()]["count"].get<size_t>()
                    : doc["accessors"][p["attributes"]["POSITION"].get<size_t>()]["count"]
                          .get<size_t>();
            if (mode == 4) triangles += count / 3;
            if ((mode == 5 || mode == 6) && count >= 3) triangles += count - 2;
        }
    }
    if (n.contains("children"))
        for (const json& c : n["children"]) triangles += countNode(doc, c.get<size_t>());
    return triangles;
}

size_t independentGltfTriangles(const fs::path& file) {
    const json doc = gltfJson(file);
    const size_t scene = doc.value("scene", 0);
    size_t triangles = 0;
    for (const json& root : doc["scenes"][scene]["nodes"])
        triangles += countNode(doc, root.get<size_t>());
    return triangles;
}

size_t independentObjTriangles(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    size_t triangles = 0;
    while (std::getline(in, line)) {
        if (line.rfind("f ", 0) != 0) continue;
        std::istringstream words(line.substr(2));
        std::string w;
        size_t corners = 0;
        while (words >> w) ++corners;
        if (corners >= 3) triangles += corners - 2;
    }
    return triangles;
}

void checkScene(const fs::path& file, size_t expectedBeforeDrops) {
    SCOPED_TRACE(file.string());
    const Scene s = loadScene(file);
    const size_t dropped = s.stats.degenerateDropped + s.stats.nonFiniteDropped;
    EXPECT_GT(expectedBeforeDrops, 1000u);
    EXPECT_EQ(s.triangleCount() + dropped, expectedBeforeDrops);
    EXPECT_LT(dropped, expectedBeforeDrops / 100) << "more than 1% dropped";
    const Bounds b = s.bounds();
    ASSERT_FALSE(b.empty());
    EXPECT_GT(glm::length(b.extent()), 0.0f);
    for (const Mesh& m : s.meshes) {
        ASSERT_EQ(m.normals.size(), m.positions.size());
        for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
    }
}

// The scene's path (tests/external_assets.h); skipped without the folder, failed without the
// scene in it.
#define REQUIRE_ASSET(name, relative)                                    \
    const std::optional<fs::path> name##Found = externalAsset(relative); \
    if (!name##Found) GTEST_SKIP() << relative << " is not available";   \
    const fs::path name = *name##Found

TEST(RealScenes, SponzaGltf) {
    REQUIRE_ASSET(f, "sponza-intel-lod4/sponza_lod4_normals.gltf");
    checkScene(f, independentGltfTriangles(f));
}

TEST(RealScenes, SponzaGlb) {
    REQUIRE_ASSET(f, "sponza-intel-lod4/sponza_s_lod4.glb");
    checkScene(f, independentGltfTriangles(f));
}

TEST(RealScenes, StanfordBunnyObj) {
    REQUIRE_ASSET(f, "stanford-bunny/stanford-bunny.obj");
    checkScene(f, independentObjTriangles(f));
}

TEST(RealScenes, MacrossCityDiorama) {
    REQUIRE_ASSET(f, "sd-macross-city-diorama/scene.gltf");
    checkScene(f, independentGltfTriangles(f));
}

TEST(RealScenes, VinoScooterHasMaskedSticker) {
    REQUIRE_ASSET(f, "vino-scooter/scene.gltf");
    checkScene(f, independentGltfTriangles(f));
    const Scene s = loadScene(f);
    ASSERT_TRUE(s.hasAlphaMasked());
    ASSERT_FALSE(s.alphaTextures.empty());  // only alpha-tested base-colour images are decoded
    for (const AlphaTexture& t : s.alphaTextures) {
        EXPECT_GT(t.width, 0u);
        EXPECT_EQ(t.alpha.size(), size_t(t.width) * t.height);
    }
    for (const Mesh& m : s.meshes) {
        const Material& mat = s.materials[m.material];
        if (mat.alphaTexture >= 0) {
            EXPECT_TRUE(alphaTested(mat));  // MASK, or BLEND (alpha-tested at 0.5)
            EXPECT_EQ(m.uvs.size(), m.positions.size());
        } else {
            EXPECT_TRUE(m.uvs.empty());
        }
    }
}

}  // namespace
}  // namespace shadowlab::scene
