// The malformed and unusual glTF corpus shipped with assimp's test models: every file either
// loads or is refused with a SceneError naming it; nothing crashes, hangs or leaks (ASan).

#include <chrono>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "framework/scene/load.h"
#include "framework/scene/scene_error.h"

namespace shadowlab::scene {
namespace {

namespace fs = std::filesystem;
const fs::path kCorpus = "/usr/share/assimp/models/glTF2";

// The files under `dir` with one of `extensions`, sorted.
std::vector<fs::path> corpusFiles(const fs::path& dir,
                                  std::initializer_list<const char*> extensions) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        const std::string ext = e.path().extension().string();
        for (const char* x : extensions)
            if (e.is_regular_file() && ext == x) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// Every file loads (a usable scene) or is refused with one sentence naming it, quickly.
// Returns how many loaded.
size_t expectLoadedOrRefusedCleanly(const std::vector<fs::path>& files) {
    size_t loaded = 0;
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        const auto start = std::chrono::steady_clock::now();
        try {
            const Scene s = loadScene(file);
            ++loaded;
            EXPECT_GT(s.triangleCount(), 0u);
            EXPECT_FALSE(s.materials.empty());
            for (const Mesh& m : s.meshes) {
                EXPECT_EQ(m.normals.size(), m.positions.size());
                EXPECT_LT(m.material, s.materials.size());
                for (uint32_t i : m.indices) EXPECT_LT(i, m.positions.size());
            }
        } catch (const SceneError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(file.filename().string()), std::string::npos) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
            EXPECT_EQ(what.back(), '.') << what;
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_LT(seconds, 20.0) << "loading took too long (hang?)";
    }
    return loaded;
}

TEST(GltfCorpus, EveryFileLoadsOrIsRefusedCleanly) {
    if (!fs::is_directory(kCorpus)) GTEST_SKIP() << kCorpus << " is absent";
    const std::vector<fs::path> files = corpusFiles(kCorpus, {".gltf", ".glb"});
    ASSERT_GT(files.size(), 10u);
    EXPECT_GT(expectLoadedOrRefusedCleanly(files), 10u);
}

// assimp's OBJ models: odd encodings (UTF-16), long lines, spaces in material names, quads
// and polygons, missing material libraries.
TEST(ObjCorpus, EveryFileLoadsOrIsRefusedCleanly) {
    const fs::path dir = "/usr/share/assimp/models/OBJ";
    if (!fs::is_directory(dir)) GTEST_SKIP() << dir << " is absent";
    const std::vector<fs::path> files = corpusFiles(dir, {".obj"});
    ASSERT_GT(files.size(), 10u);
    EXPECT_GT(expectLoadedOrRefusedCleanly(files), 10u);
}

void expectRefused(const fs::path& file, const std::string& fragment) {
    SCOPED_TRACE(file.string());
    try {
        loadScene(file);
        ADD_FAILURE() << "loaded but should have been refused";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(file.filename().string()), std::string::npos) << what;
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
}

TEST(GltfCorpus, KnownBadFilesAreRefused) {
    if (!fs::is_directory(kCorpus)) GTEST_SKIP() << kCorpus << " is absent";
    expectRefused(kCorpus / "IndexOutOfRange/IndexOutOfRange.gltf", "out of range for 24 vertices");
    expectRefused(kCorpus / "IndexOutOfRange/AllIndicesOutOfRange.gltf", "out of range");
    expectRefused(kCorpus / "RecursiveNodes/RecursiveNodes.gltf", "recursive");
    expectRefused(kCorpus / "MissingBin/BoxTextured.gltf", "BoxTextured0.bin");
    // Every vertex of the box is infinite: all triangles are dropped, nothing is left.
    expectRefused(kCorpus / "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
                  "contains no triangles");
    expectRefused(kCorpus / "draco/2CylinderEngine.gltf", "KHR_draco_mesh_compression");
    expectRefused(kCorpus / "TestNoRootNode/SceneWithoutNodes.gltf", "contains no triangles");
}

TEST(GltfCorpus, ValidFilesHaveExactTriangleCounts) {
    if (!fs::is_directory(kCorpus)) GTEST_SKIP() << kCorpus << " is absent";
    // Counts from the files' JSON: the Box models are 36 indices = 12 triangles; the
    // primitive-mode quads are 2 triangles whether lists, strips or fans; Cube.gltf has two
    // 36-vertex and two 35-vertex triangle lists (35 / 3 = 11) plus four skipped line primitives.
    const std::map<std::string, size_t> expected = {
        {"BoxTextured-glTF/BoxTextured.gltf", 12},
        {"BoxTextured-glTF-Binary/BoxTextured.glb", 12},
        {"BoxTextured-glTF-Embedded/BoxTextured.gltf", 12},
        {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb", 12},
        {"BoxTexcoords-glTF/boxTexcoords.gltf", 12},
        {"glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf", 12},
        {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf", 2},
        {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_05.gltf", 2},
        {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_06.gltf", 2},
        {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_12.gltf", 2},
        {"IncorrectVertexArrays/Cube.gltf", 46},
    };
    for (const auto& [name, triangles] : expected) {
        SCOPED_TRACE(name);
        const Scene s = loadScene(kCorpus / name);
        EXPECT_EQ(s.triangleCount(), triangles);
        EXPECT_EQ(s.stats.degenerateDropped + s.stats.nonFiniteDropped, 0u);
    }
    EXPECT_EQ(loadScene(kCorpus / "IncorrectVertexArrays/Cube.gltf").stats.primitivesSkipped, 4u);
}

}  // namespace
}  // namespace shadowlab::scene
