// Base-colour textures (scene.h's ColorTexture): decoded only when asked for, sized to need
// (area-averaged in linear light), and all of a scene's held to a byte budget.

#include <gtest/gtest.h>

#include "framework/metrics/image_io.h"
#include "framework/scene/color_texture.h"
#include "framework/scene/load.h"
#include "tests/scene/test_util.h"

namespace shadowlab::scene {
namespace {

TEST(ColorTexture, ResizingKeepsTheAspectAndAveragesInLinearLight) {
    // A black and white checker of single texels: its average is half the light, which is
    // sRGB code 188, not the 128 that averaging the codes would give.
    std::vector<uint8_t> checker(256 * 128 * 4);
    for (uint32_t y = 0; y < 128; ++y)
        for (uint32_t x = 0; x < 256; ++x) {
            uint8_t* p = &checker[(size_t(y) * 256 + x) * 4];
            p[0] = p[1] = p[2] = (x + y) % 2 ? 255 : 0;
            p[3] = 200;
        }
    const ColorTexture t = resizedColorTexture(checker.data(), 256, 128, 64);
    EXPECT_EQ(t.width, 64u);
    EXPECT_EQ(t.height, 32u);
    ASSERT_EQ(t.rgba.size(), 64u * 32u * 4u);
    for (size_t i = 0; i < t.rgba.size(); i += 4) {
        EXPECT_NEAR(t.rgba[i], 188, 1);
        EXPECT_EQ(t.rgba[i + 3], 200);
    }
    const ColorTexture same = resizedColorTexture(checker.data(), 256, 128, 256);
    EXPECT_EQ(same.width, 256u);
    EXPECT_EQ(same.rgba, checker);
}

TEST(ColorTexture, ScenesFitTheBudget) {
    Scene s;
    for (uint32_t side : {1024u, 512u, 1024u}) {
        const std::vector<uint8_t> grey(size_t(side) * side * 4, 100);
        s.colorTextures.push_back(resizedColorTexture(grey.data(), side, side, side));
    }
    fitColorTextures(s, size_t(3) << 20);  // 3 MiB for 9 MiB of texels
    size_t total = 0;
    for (const ColorTexture& t : s.colorTextures) total += t.rgba.size();
    EXPECT_LE(total, size_t(3) << 20);
    EXPECT_EQ(s.colorTextures[1].width, 512u) << "the smaller one is kept while larger ones exist";
    EXPECT_EQ(s.colorTextures[0].width, 512u);
    EXPECT_EQ(s.colorTextures[2].width, 512u);
    EXPECT_EQ(colorTextureSideFor(0), 64u);
    EXPECT_EQ(colorTextureSideFor(320), 512u);
    EXPECT_EQ(colorTextureSideFor(1920), 2048u);
    EXPECT_EQ(colorTextureSideFor(16384), 2048u);
}

// An opaque quad whose base-colour texture (a PNG beside it, 128 x 64, red) has UVs.
std::filesystem::path texturedQuad(const test::TempDir& dir) {
    metrics::ImageF red(128, 64, 3);
    for (size_t i = 0; i < red.pixelCount(); ++i) red.data[i * 3] = 1.0f;
    metrics::writePng8(dir.path() / "red.png", red);
    nlohmann::json doc = test::tinyGltf(test::quadPositions(), test::quadIndices());
    const std::vector<float> uv = {0, 0, 0, 1, 1, 0, 1, 1};
    std::vector<unsigned char> bytes(uv.size() * 4);
    std::memcpy(bytes.data(), uv.data(), bytes.size());
    doc["buffers"].push_back(
        {{"byteLength", bytes.size()},
         {"uri", "data:application/octet-stream;base64," + test::base64(bytes)}});
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteLength", bytes.size()}});
    doc["accessors"].push_back(
        {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
    doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2;
    doc["meshes"][0]["primitives"][0]["material"] = 0;
    doc["materials"] = {
        {{"pbrMetallicRoughness",
          {{"baseColorTexture", {{"index", 0}}}, {"baseColorFactor", {0.5, 1, 1, 1}}}}}};
    doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
    doc["samplers"] = {{{"wrapS", 33071}, {"wrapT", 33648}}};
    doc["images"] = {{{"uri", "red.png"}}};
    return dir.write("quad.gltf", doc.dump());
}

TEST(ColorTexture, GltfBaseColourTexturesLoadOnlyWhenAskedFor) {
    test::TempDir dir;
    const std::filesystem::path file = texturedQuad(dir);
    const Scene plain = loadScene(file);
    EXPECT_TRUE(plain.colorTextures.empty());
    EXPECT_TRUE(plain.alphaTextures.empty()) << "an opaque material needs no alpha";
    EXPECT_TRUE(plain.meshes[0].uvs.empty());
    EXPECT_EQ(plain.materials[1].colorTexture, -1);

    LoadOptions options;
    options.colorTextureSide = 64;
    const Scene lit = loadScene(file, options);
    ASSERT_EQ(lit.colorTextures.size(), 1u);
    EXPECT_TRUE(lit.alphaTextures.empty());
    const Material& m = lit.materials[1];
    EXPECT_EQ(m.colorTexture, 0);
    EXPECT_EQ(m.baseColor, glm::vec3(0.5f, 1.0f, 1.0f));
    EXPECT_EQ(m.wrapU, AlphaWrap::Clamp);
    EXPECT_EQ(m.wrapV, AlphaWrap::Mirror);
    const ColorTexture& t = lit.colorTextures[0];
    EXPECT_EQ(t.width, 64u);
    EXPECT_EQ(t.height, 32u);
    EXPECT_EQ(t.rgba[0], 255);
    EXPECT_EQ(t.rgba[1], 0);
    EXPECT_EQ(lit.meshes[0].uvs.size(), lit.meshes[0].positions.size());
    EXPECT_EQ(lit.stats.colorTexturesMissing, 0u);

    std::filesystem::remove(dir.path() / "red.png");
    EXPECT_EQ(loadScene(file, options).stats.colorTexturesMissing, 1u);
}

TEST(ColorTexture, ObjMapKdIsTheBaseColourTexture) {
    test::TempDir dir;
    metrics::ImageF green(32, 16, 3);
    for (size_t i = 0; i < green.pixelCount(); ++i) green.data[i * 3 + 1] = 1.0f;
    metrics::writePng8(dir.path() / "green.png", green);
    dir.write("quad.mtl", "newmtl painted\nKd 1 0.5 1\nmap_Kd -clamp on green.png\n");
    const std::filesystem::path file =
        dir.write("quad.obj",
                  "mtllib quad.mtl\nv 0 0 0\nv 0 0 1\nv 1 0 1\nv 1 0 0\nvt 0 0\nvt 0 1\n"
                  "vt 1 1\nvt 1 0\nusemtl painted\nf 1/1 2/2 3/3 4/4\n");
    EXPECT_TRUE(loadScene(file).colorTextures.empty());
    LoadOptions options;
    options.colorTextureSide = 64;
    const Scene s = loadScene(file, options);
    ASSERT_EQ(s.colorTextures.size(), 1u);
    EXPECT_EQ(s.colorTextures[0].width, 32u);
    EXPECT_EQ(s.colorTextures[0].rgba[1], 255);
    const Material& m = s.materials[s.meshes[0].material];
    EXPECT_EQ(m.colorTexture, 0);
    EXPECT_EQ(m.baseColor, glm::vec3(1.0f, 0.5f, 1.0f));
    EXPECT_EQ(m.wrapU, AlphaWrap::Clamp);
    EXPECT_FALSE(alphaTested(m));
    EXPECT_EQ(s.meshes[0].uvs.size(), s.meshes[0].positions.size());
}

}  // namespace
}  // namespace shadowlab::scene
