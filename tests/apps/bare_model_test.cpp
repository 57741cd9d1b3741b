// Bare models as a user gives them (`--scene model.glb`): with the stage of
// framework/scene/model_stage.h (ground, tight framing, side sun) every model of
// ../shared/assets-external, the Stanford bunny among them, shows its shadows: at least 5 % of
// its covered pixels face the sun and are in cast shadow (the exact Embree reference decides).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "apps/shadowlab/scene_setup.h"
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

}  // namespace
}  // namespace shadowlab::test
