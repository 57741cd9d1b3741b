// OBJ alpha textures (obj_loader.h): map_d read with its first channel as the alpha, texcoords
// with v flipped on the meshes that need them, and the fallbacks when a map_d cannot be used.
// The PNGs are written by the project's own writer (framework/metrics/image_io.h).

#include <functional>

#include <gtest/gtest.h>

#include "framework/metrics/image_io.h"
#include "framework/scene/load.h"
#include "tests/scene/test_util.h"

namespace shadowlab::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::TempDir;

// A w x h PNG of `channels` (1, 2, 3 or 4) whose first channel is first(x, y) and whose other
// channels are something else, so that a reader of the wrong channel is caught.
void writePng(const fs::path& path, uint32_t w, uint32_t h, uint32_t channels,
              const std::function<uint8_t(uint32_t, uint32_t)>& first) {
    metrics::ImageF image(w, h, channels);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            image.at(x, y, 0) = float(first(x, y)) / 255.0f;
            for (uint32_t c = 1; c < channels; ++c)
                image.at(x, y, c) = float(255 - first(x, y)) / 255.0f;
        }
    fs::create_directories(path.parent_path());
    metrics::writePng8(path, image);
}

uint8_t ramp(uint32_t x, uint32_t y) {
    return uint8_t(30 * x + y);
}

// A 2 x 2 m quad in y = 0 with texcoords (x / 2, z / 2), material `leaf` from m.mtl.
const char* kQuadObj = R"(mtllib m.mtl
v 0 0 0
v 2 0 0
v 2 0 2
v 0 0 2
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl leaf
f 1/1 4/4 3/3 2/2
)";

Scene loadQuad(const TempDir& dir, const std::string& mtl) {
    dir.write("m.mtl", mtl);
    return loadScene(dir.write("quad.obj", kQuadObj));
}

// Every vertex keeps the uv its position implies, after the loader's spatial sort.
void expectQuadUvs(const Mesh& m) {
    ASSERT_EQ(m.uvs.size(), m.positions.size());
    for (size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_FLOAT_EQ(m.uvs[i].x, m.positions[i].x / 2.0f);
        EXPECT_FLOAT_EQ(m.uvs[i].y, 1.0f - m.positions[i].z / 2.0f);  // v flipped
    }
}

TEST(ObjAlpha, GreyMapDIsTheAlphaTexture) {
    TempDir dir;
    writePng(dir.path() / "leaf.png", 8, 4, 1, ramp);
    const Scene s = loadQuad(dir, "newmtl leaf\nKd 0.2 0.6 0.2\nmap_d leaf.png\n");
    EXPECT_EQ(s.stats.texturesMissing, 0u);
    ASSERT_EQ(s.alphaTextures.size(), 1u);
    const AlphaTexture& t = s.alphaTextures[0];
    ASSERT_EQ(t.width, 8u);
    ASSERT_EQ(t.height, 4u);
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 8; ++x) EXPECT_EQ(t.alpha[y * 8 + x], ramp(x, y));  // row 0 first
    ASSERT_EQ(s.meshes.size(), 1u);
    const Material& mat = s.materials[s.meshes[0].material];
    EXPECT_EQ(mat.alphaMode, AlphaMode::Mask);
    EXPECT_EQ(mat.alphaCutoff, 0.5f);
    EXPECT_EQ(mat.baseAlpha, 1.0f);
    EXPECT_EQ(mat.alphaTexture, 0);
    EXPECT_EQ(mat.wrapU, AlphaWrap::Repeat);
    EXPECT_EQ(mat.wrapV, AlphaWrap::Repeat);
    EXPECT_TRUE(s.hasAlphaMasked());
    expectQuadUvs(s.meshes[0]);
}

TEST(ObjAlpha, TheFirstChannelOfAnRgbaOrGreyAlphaImage) {
    for (uint32_t channels : {2u, 3u, 4u}) {
        SCOPED_TRACE(channels);
        TempDir dir;
        writePng(dir.path() / "tex/leaf.png", 5, 3, channels, ramp);
        // d multiplies the texture; -clamp on clamps; a Windows separator is accepted.
        const Scene s = loadQuad(dir, "newmtl leaf\nd 0.5\nmap_d -clamp on tex\\leaf.png\n");
        ASSERT_EQ(s.alphaTextures.size(), 1u);
        for (uint32_t y = 0; y < 3; ++y)
            for (uint32_t x = 0; x < 5; ++x)
                EXPECT_EQ(s.alphaTextures[0].alpha[y * 5 + x], ramp(x, y));
        const Material& mat = s.materials[s.meshes[0].material];
        EXPECT_EQ(mat.alphaMode, AlphaMode::Mask);
        EXPECT_EQ(mat.baseAlpha, 0.5f);
        EXPECT_EQ(mat.wrapU, AlphaWrap::Clamp);
        EXPECT_EQ(mat.wrapV, AlphaWrap::Clamp);
    }
}

// An unusable map_d: the material keeps its d alpha (BLEND below 1, else opaque), no texture,
// no UVs, and the texture is counted missing once per path.
TEST(ObjAlpha, UnusableMapDFallsBackToDissolve) {
    TempDir outer;
    writePng(outer.path() / "outside.png", 4, 4, 1, ramp);  // exists, but outside the model
    const fs::path model = outer.path() / "model";
    writePng(model / "inside.png", 4, 4, 1, ramp);
    std::ofstream(model / "garbage.png") << "not a PNG at all";
    const std::string absolute = (outer.path() / "outside.png").string();
    struct Case {
        std::string map;
        float d;
    };
    const Case cases[] = {{"missing.png", 0.5f},           {"garbage.png", 1.0f},
                          {"../outside.png", 0.25f},       {absolute, 1.0f},
                          {"sub/../../outside.png", 1.0f}, {"file:outside.png", 1.0f}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.map);
        std::ofstream(model / "m.mtl") << "newmtl leaf\nd " << c.d << "\nmap_d " << c.map << "\n";
        std::ofstream(model / "quad.obj") << kQuadObj;
        const Scene s = loadScene(model / "quad.obj");
        EXPECT_EQ(s.stats.texturesMissing, 1u);
        EXPECT_TRUE(s.alphaTextures.empty());
        const Material& mat = s.materials[s.meshes[0].material];
        EXPECT_EQ(mat.alphaTexture, -1);
        EXPECT_EQ(mat.baseAlpha, c.d);
        EXPECT_EQ(mat.alphaMode, c.d < 1.0f ? AlphaMode::Blend : AlphaMode::Opaque);
        EXPECT_TRUE(s.meshes[0].uvs.empty());
    }
    // A path that stays inside the folder is read.
    std::ofstream(model / "m.mtl") << "newmtl leaf\nmap_d ./inside.png\n";
    EXPECT_EQ(loadScene(model / "quad.obj").alphaTextures.size(), 1u);
}

TEST(ObjAlpha, SharedMapsAreReadOnceAndOnlyTexturedMeshesGetUvs) {
    TempDir dir;
    writePng(dir.path() / "leaf.png", 4, 4, 1, ramp);
    dir.write("m.mtl",
              "newmtl a\nmap_d leaf.png\nnewmtl b\nmap_d leaf.png\nnewmtl c\nmap_d gone.png\n"
              "newmtl d\nmap_d gone.png\nnewmtl plain\nKd 1 0 0\n");
    // Five triangles, one per material; the last two corners share a position with different
    // texcoords (a seam: two vertices); the 'a' triangle has no texcoords at all.
    const Scene s = loadScene(dir.write("tris.obj", R"(mtllib m.mtl
v 0 0 0
v 1 0 0
v 0 0 1
v 1 0 1
vt 0 0
vt 1 0
vt 0 1
vt 0.5 0.5
usemtl a
f 1 2 3
usemtl b
f 1/1 3/3 2/2 2/4 3/3 4/4
usemtl c
f 1/1 3/3 2/2
usemtl d
f 1/1 3/3 2/2
usemtl plain
f 1/1 3/3 2/2
)"));
    EXPECT_EQ(s.alphaTextures.size(), 1u);
    EXPECT_EQ(s.stats.texturesMissing, 1u);
    ASSERT_EQ(s.meshes.size(), 5u);
    for (const Mesh& m : s.meshes) {
        SCOPED_TRACE(s.materials[m.material].name);
        const Material& mat = s.materials[m.material];
        EXPECT_EQ(m.uvs.size(), mat.alphaTexture >= 0 ? m.positions.size() : 0u);
        if (mat.name == "a") {
            for (const glm::vec2& uv : m.uvs) EXPECT_EQ(uv, glm::vec2(0.0f));
        }
        if (mat.name == "b") {
            EXPECT_EQ(m.positions.size(), 5u);  // vertex 2 twice: vt 2 and vt 4
            EXPECT_EQ(mat.alphaTexture, 0);
        }
        if (mat.name == "c" || mat.name == "d") {
            EXPECT_EQ(mat.alphaMode, AlphaMode::Opaque);
        }
    }
}

// A scene file with an OBJ model and a generated card: both textures kept, indices renumbered.
TEST(ObjAlpha, SceneFileKeepsModelAndProceduralTextures) {
    TempDir dir;
    writePng(dir.path() / "models/leaf.png", 8, 4, 1, ramp);
    dir.write("models/m.mtl", "newmtl leaf\nmap_d leaf.png\n");
    dir.write("models/quad.obj", kQuadObj);
    const json desc = {
        {"models",
         json::array({{{"path", "models/quad.obj"}, {"transform", {{"translate", {0, 3, 0}}}}}})},
        {"procedural", json::array({{{"type", "checkerCard"}}})}};
    const Scene s = loadScene(dir.write("scene.json", desc.dump()));
    ASSERT_EQ(s.alphaTextures.size(), 2u);
    size_t textured = 0;
    for (const Mesh& m : s.meshes) {
        const Material& mat = s.materials[m.material];
        if (mat.alphaTexture < 0) continue;
        ++textured;
        const AlphaTexture& t = s.alphaTextures[size_t(mat.alphaTexture)];
        EXPECT_EQ(t.width, mat.name == "leaf" ? 8u : 256u);
        EXPECT_EQ(m.uvs.size(), m.positions.size());
    }
    EXPECT_EQ(textured, 2u);
}

}  // namespace
}  // namespace shadowlab::scene
