// Mutated inputs: truncated GLBs and glTFs whose numbers are replaced by hostile values must
// load or be refused with a SceneError; under ASan/UBSan this also proves no invalid access.

#include <fstream>

#include <gtest/gtest.h>

#include "framework/scene/load.h"
#include "framework/scene/scene_error.h"
#include "tests/scene/test_util.h"

namespace shadowlab::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void loadOrRefuse(const fs::path& file) {
    try {
        loadScene(file);
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos)
            << e.what();
    }
}

TEST(Robustness, TruncatedGlb) {
    const fs::path source =
        "/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb";
    if (!fs::exists(source)) GTEST_SKIP() << source << " is absent";
    std::ifstream in(source, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    test::TempDir dir;
    for (size_t length = 0; length < bytes.size(); length += 97) {
        SCOPED_TRACE(length);
        loadOrRefuse(dir.write("cut.glb", bytes.substr(0, length)));
    }
    // Corrupt the chunk length fields.
    for (size_t at : {8u, 12u}) {
        std::string bad = bytes;
        bad[at + 3] = char(0x7f);
        loadOrRefuse(dir.write("len.glb", bad));
    }
}

TEST(Robustness, HostileNumbers) {
    const json base = test::tinyGltf(test::quadPositions(), test::quadIndices());
    const std::vector<json> hostile = {-1, 0, 1, 3, 4294967295ull, 9007199254740993ull, 1e300, "x"};
    test::TempDir dir;
    size_t cases = 0;
    for (const char* array : {"accessors", "bufferViews", "buffers"}) {
        for (size_t i = 0; i < base[array].size(); ++i) {
            for (const auto& [key, value] : base[array][i].items()) {
                if (!value.is_number()) continue;
                for (const json& h : hostile) {
                    json doc = base;
                    doc[array][i][key] = h;
                    SCOPED_TRACE(std::string(array) + "[" + std::to_string(i) + "]." + key + " = " +
                                 h.dump());
                    loadOrRefuse(dir.write("hostile.gltf", doc.dump()));
                    ++cases;
                }
            }
        }
    }
    for (const json& h : hostile) {
        json doc = base;
        doc["nodes"][0]["mesh"] = h;
        loadOrRefuse(dir.write("node.gltf", doc.dump()));
        doc = base;
        doc["scenes"][0]["nodes"] = {h};
        loadOrRefuse(dir.write("scene.gltf", doc.dump()));
        doc = base;
        doc["scene"] = h;
        loadOrRefuse(dir.write("default.gltf", doc.dump()));
        doc = base;
        doc["meshes"][0]["primitives"][0]["mode"] = h;
        loadOrRefuse(dir.write("mode.gltf", doc.dump()));
    }
    EXPECT_GT(cases, 50u);
}

}  // namespace
}  // namespace shadowlab::scene
