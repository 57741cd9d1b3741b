// Bare models as a user gives them (`--scene model.glb`): with the stage of
// framework/scene/model_stage.h (ground, tight framing, side sun) every model of
// ../shared/assets-external, the Stanford bunny among them, shows its shadows: at least 5 % of
// its covered pixels face the sun and are in cast shadow (the exact Embree reference decides).
// And a base-colour texture reaches the lit image (a textured glTF made here).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/shadowlab/render_command.h"
#include "apps/shadowlab/scene_setup.h"
#include "framework/metrics/image_io.h"
#include "framework/render/gpu_scene.h"
#include "framework/scene/framing.h"
#include "framework/scene/load.h"
#include "framework/shadow/frame_runner.h"
#include "framework/shadow/registry.h"
#include "tests/external_assets.h"
#include "tests/gpu/gpu_test_env.h"

namespace shadowlab::test {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kWidth = 320, kHeight = 180;
constexpr double kMinShadowedShare = 0.05;  // the acceptance bound

struct Share {
    size_t covered = 0, shadowed = 0;
    double value() const { return covered ? double(shadowed) / double(covered) : 0.0; }
};

// Covered pixels whose shading normal faces the light and whose reference visibility is below
// one half: cast shadow, not a surface merely turned away from the sun.
Share castShadowShare(gpu::Device& device, const scene::Scene& scene, const view::Camera& camera,
                      const view::Light& light) {
    render::GpuScene gpuScene(device, scene);
    shadow::FrameRunner runner(device, gpuScene, kWidth, kHeight);
    const render::FrameView view =
        render::FrameView::make(camera, light, scene.origin, kWidth, kHeight);
    shadow::ParamSet p = shadow::Registry::instance().defaults("reference");
    p.assign("reference.spp=1");
    auto reference = shadow::Registry::instance().get("reference").create(device, p);
    shadow::FrameOutputs out;
    out.visibility = out.gbuffer = true;
    const shadow::FrameResult r = runner.run(view, reference.get(), out);
    const glm::vec3 toLight = -glm::normalize(light.direction);
    Share s;
    for (size_t i = 0; i < r.visibility.pixelCount(); ++i) {
        const float* g = &r.gbuffer.data[i * 8];
        if (!(g[3] > 0.0f)) continue;  // view depth 0: background
        ++s.covered;
        s.shadowed +=
            glm::dot(glm::vec3(g[4], g[5], g[6]), toLight) > 0.0f && r.visibility.data[i] < 0.5f;
    }
    return s;
}

std::vector<fs::path> bareModels(const fs::path& root) {
    std::vector<fs::path> models;
    for (const auto& e : fs::recursive_directory_iterator(root))
        if (e.is_regular_file() && scene::isModelFile(e.path())) models.push_back(e.path());
    std::sort(models.begin(), models.end());
    return models;
}

class BareModelTest : public GpuTest {};

TEST_F(BareModelTest, EveryExternalModelShowsItsShadows) {
    const fs::path root = externalAssetsRoot();
    if (root.empty()) GTEST_SKIP() << "no ../shared/assets-external here";
    const std::vector<fs::path> models = bareModels(root);
    ASSERT_GE(models.size(), 3u) << "the acceptance test needs at least three models";
    bool bunny = false;
    for (const fs::path& file : models) {
        SCOPED_TRACE(file.string());
        bunny |= file.filename() == "stanford-bunny.obj";
        const app::SceneSetup setup = app::loadSceneSetup(file, float(kWidth) / float(kHeight));
        const Share after = castShadowShare(device(), setup.scene, setup.camera, setup.light);
        // What the model got before its stage (scene files still do): the bounding-sphere
        // framing, the default sun, no ground; printed for comparison only.
        const scene::Scene bare = scene::loadScene(file);
        const Share before = castShadowShare(
            device(), bare, scene::frameCamera(bare, float(kWidth) / float(kHeight)),
            scene::defaultSun(bare));
        std::printf(
            "[ INFO     ] %s: cast shadow on %.1f %% of %zu covered pixels (before: %.1f "
            "%% of %zu)\n",
            fs::relative(file, root).c_str(), 100.0 * after.value(), after.covered,
            100.0 * before.value(), before.covered);
        EXPECT_GT(after.covered, size_t(kWidth) * kHeight / 4) << "the model should fill the frame";
        EXPECT_GE(after.value(), kMinShadowedShare);
    }
    EXPECT_TRUE(bunny) << "the Stanford bunny is one of the models";
}

// A quad (the XZ unit square) whose base-colour texture is red on its left half and blue on its
// right, written as a .gltf with the texture as a PNG beside it.
fs::path writeTexturedQuad(const fs::path& dir, const std::vector<double>& factor) {
    fs::create_directories(dir);
    metrics::ImageF tex(8, 8, 3);
    for (uint32_t y = 0; y < 8; ++y)
        for (uint32_t x = 0; x < 8; ++x) {
            tex.at(x, y, 0) = x < 4 ? 1.0f : 0.0f;
            tex.at(x, y, 2) = x < 4 ? 0.0f : 1.0f;
        }
    metrics::writePng8(dir / "tex.png", tex);
    const float data[] = {0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 1,  // positions
                          0, 0, 0, 1, 1, 0, 1, 1};             // uvs
    const uint32_t indices[] = {0, 1, 2, 2, 1, 3};
    std::ofstream(dir / "quad.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(data), sizeof data)
        .write(reinterpret_cast<const char*>(indices), sizeof indices);
    using nlohmann::json;
    json doc = {{"asset", {{"version", "2.0"}}},
                {"scenes", {{{"nodes", {0}}}}},
                {"nodes", {{{"mesh", 0}}}},
                {"meshes",
                 {{{"primitives",
                    {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}},
                      {"indices", 2},
                      {"material", 0}}}}}}},
                {"materials",
                 {{{"pbrMetallicRoughness",
                    {{"baseColorTexture", {{"index", 0}}}, {"baseColorFactor", factor}}}}}},
                {"textures", {{{"source", 0}}}},
                {"images", {{{"uri", "tex.png"}}}},
                {"buffers", {{{"uri", "quad.bin"}, {"byteLength", sizeof data + sizeof indices}}}},
                {"bufferViews",
                 {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
                  {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 32}},
                  {{"buffer", 0}, {"byteOffset", 80}, {"byteLength", 24}}}},
                {"accessors",
                 {{{"bufferView", 0},
                   {"componentType", 5126},
                   {"count", 4},
                   {"type", "VEC3"},
                   {"min", {0, 0, 0}},
                   {"max", {1, 0, 1}}},
                  {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
                  {{"bufferView", 2}, {"componentType", 5125}, {"count", 6}, {"type", "SCALAR"}}}}};
    std::ofstream(dir / "quad.gltf") << doc.dump();
    return dir / "quad.gltf";
}

struct Tally {
    size_t reddish = 0, bluish = 0, greenish = 0;
};
Tally tally(const fs::path& png) {
    const metrics::ImageF lit = metrics::readPng(png);
    Tally t;
    for (size_t i = 0; i < lit.pixelCount(); ++i) {
        const float r = lit.data[i * lit.channels], g = lit.data[i * lit.channels + 1],
                    b = lit.data[i * lit.channels + 2];
        t.reddish += r > 0.3f && r > 3.0f * std::max(g, b);
        t.bluish += b > 0.3f && b > 3.0f * std::max(r, g);
        t.greenish += g > 0.3f && g > 3.0f * std::max(r, b);
    }
    return t;
}

TEST_F(BareModelTest, BaseColourTexturesAndFactorsReachTheLitImage) {
    const fs::path dir =
        fs::temp_directory_path() /
        ("shadowlab_textured_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::remove_all(dir);
    app::RenderOptions opt;
    opt.width = 160;
    opt.height = 90;
    opt.frames = 1;
    opt.warmup = 0;
    opt.technique = "none";
    opt.ground = scene::GroundChoice::Off;  // the quad alone, framed to fill the image
    opt.scenePath = writeTexturedQuad(dir / "white", {1.0, 1.0, 1.0, 1.0});
    opt.outDir = dir / "white-out";
    app::runRender(opt);
    const Tally white = tally(opt.outDir / "lit.png");
    std::printf("[ INFO     ] lit.png: %zu red, %zu blue, %zu green pixels\n", white.reddish,
                white.bluish, white.greenish);
    // Both halves of the texture show, each on a share of the 160 x 90 pixels (the far one
    // smaller in perspective: 933 red and 2638 blue pixels measured).
    EXPECT_GT(white.reddish, 400u);
    EXPECT_GT(white.bluish, 1200u);
    EXPECT_EQ(white.greenish, 0u);
    const nlohmann::json stats = nlohmann::json::parse(std::ifstream(opt.outDir / "stats.json"));
    EXPECT_EQ(stats["color_textures"]["uploaded"], 1);

    // The factor multiplies the texture: a green factor leaves nothing red or blue.
    opt.scenePath = writeTexturedQuad(dir / "green", {0.0, 1.0, 0.0, 1.0});
    opt.outDir = dir / "green-out";
    app::runRender(opt);
    const Tally green = tally(opt.outDir / "lit.png");
    EXPECT_EQ(green.reddish + green.bluish, 0u);
    fs::remove_all(dir);
}

TEST(BareModelSetup, TexturesAreLoadedOnlyForImagesAndSizedToThem) {
    const fs::path dir = fs::temp_directory_path() / "shadowlab_textured_setup";
    const fs::path model = writeTexturedQuad(dir, {1.0, 1.0, 1.0, 1.0});
    const app::SceneSetup none = app::loadSceneSetup(model, 1.0f);
    EXPECT_TRUE(none.scene.colorTextures.empty()) << "no image asked for, no texture decoded";
    app::SceneSetupOptions withImage;
    withImage.imageSide = 32;
    const app::SceneSetup small = app::loadSceneSetup(model, 1.0f, withImage);
    ASSERT_EQ(small.scene.colorTextures.size(), 1u);
    EXPECT_EQ(small.scene.colorTextures[0].width, 8u);  // under the 64-texel floor: kept
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadowlab::test
