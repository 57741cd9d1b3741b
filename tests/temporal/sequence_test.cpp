// Shadows in motion (metrics::excessFlicker, per pixel against the reference of each frame):
//   - the IZB at 1 and 32 spp adds no flicker on any sequence beyond the few pixels and bits
//     where it disagrees with the reference in a still frame (bounds measured, below), and the
//     reference against itself none; one technique instance renders every frame, so nothing
//     computed for one frame may leak into the next;
//   - a still sequence (no animation) gives 0 for every registered technique;
//   - a shadow map under a turning sun shimmers: its excess flicker is above 0.
// The sequences: the animated scene (camera path, light rotation, a moving object, so the
// scene's GPU copy is rebuilt each frame), and the grass and the wires under a sun turning by a
// fraction of a degree per frame (the paper's sub-pixel case).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include <gtest/gtest.h>

#include "apps/shadowlab/scene_setup.h"
#include "framework/metrics/temporal.h"
#include "framework/render/gpu_scene.h"
#include "framework/scene/animation.h"
#include "framework/shadow/frame_runner.h"
#include "framework/shadow/registry.h"
#include "tests/gpu/gpu_test_env.h"

namespace shadowlab::test {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 90;
constexpr int kFrames = 6;
constexpr double kFrameSeconds = 1.0 / 30.0;

struct Sequence {
    const char* name;
    const char* scene;          // under assets/scenes
    float sunDegreesPerSecond;  // added to the scene's own light rotation; 0: the scene's
    bool still = false;         // no animation at all: every frame is frame 0
};

constexpr Sequence kSequences[] = {
    {"animated", "animated.json", 0.0f},
    {"grass, turning sun", "grass.json", 6.0f},
    {"wires, turning sun", "wires_sun.json", 6.0f},
};

// Every frame of a sequence, rendered by one technique instance (or the unshadowed frame).
class SequenceRun {
  public:
    SequenceRun(gpu::Device& device, const Sequence& s) : m_device(device), m_sequence(s) {
        const std::filesystem::path path =
            std::filesystem::path(SHADOWLAB_SOURCE_DIR) / "assets/scenes" / s.scene;
        m_setup = app::loadSceneSetup(path, float(kWidth) / float(kHeight));
        m_animation = m_setup.scene.animation.value_or(scene::Animation{});
        m_animation.lightRotationSpeed += glm::radians(s.sunDegreesPerSecond);
    }

    // Visibility of every frame; `sets` as --set gives them.
    std::vector<metrics::ImageF> frames(const std::string& technique,
                                        const std::vector<std::string>& sets) {
        shadow::ParamSet p = shadow::Registry::instance().defaults(technique);
        for (const std::string& a : sets) p.assign(a);
        auto instance = shadow::Registry::instance().get(technique).create(m_device, p);
        std::vector<metrics::ImageF> out;
        for (int i = 0; i < kFrames; ++i) {
            const double t = m_sequence.still ? 0.0 : i * kFrameSeconds;
            // The moving object displaced: the scene's GPU copy is made again, as a player would.
            const scene::Scene scene = scene::animatedScene(m_setup.scene, t);
            render::GpuScene gpuScene(m_device, scene);
            shadow::FrameRunner runner(m_device, gpuScene, kWidth, kHeight);
            const view::Camera camera =
                m_animation.cameraPath.empty() ? m_setup.camera : scene::cameraAt(m_animation, t);
            const view::Light light = scene::lightAt(m_animation, m_setup.light, t);
            const render::FrameView view =
                render::FrameView::make(camera, light, scene.origin, kWidth, kHeight);
            shadow::FrameOutputs o;
            o.visibility = true;
            out.push_back(runner.run(view, instance.get(), o).visibility);
        }
        return out;
    }

    std::vector<metrics::ImageF> reference(int spp) {
        return frames(shadow::kJudgeTechnique,
                      {"reference.mode=same-samples", "reference.spp=" + std::to_string(spp)});
    }

  private:
    gpu::Device& m_device;
    Sequence m_sequence;
    app::SceneSetup m_setup;
    scene::Animation m_animation;
};

size_t shadowedPixels(const metrics::ImageF& v) {
    size_t n = 0;
    for (float x : v.data) n += x < 0.5f ? 1 : 0;
    return n;
}

class SequenceTest : public GpuTest {};

TEST_F(SequenceTest, TheIzbAddsNoFlickerAtOneAndThirtyTwoSamples) {
    for (const Sequence& s : kSequences) {
        SCOPED_TRACE(s.name);
        SequenceRun run(device(), s);
        const std::vector<metrics::ImageF> ref1 = run.reference(1);
        ASSERT_GT(shadowedPixels(ref1.front()), 100u) << "the view shows shadows";
        EXPECT_GT(metrics::meanFrameChange(ref1), 0.0) << "the shadows move";
        EXPECT_EQ(metrics::excessFlicker(ref1, ref1).all, 0.0);
        const metrics::ExcessFlicker izb1 = metrics::excessFlicker(run.frames("izb", {}), ref1);
        const std::vector<metrics::ImageF> ref32 = run.reference(32);
        const metrics::ExcessFlicker izb32 =
            metrics::excessFlicker(run.frames("izb", {"izb.spp=32"}), ref32);
        std::printf(
            "[ INFO     ] %s: reference change %.5f; IZB excess 1 spp %.3g (%.3g of pixels), "
            "32 spp %.3g (%.3g of pixels)\n",
            s.name, metrics::meanFrameChange(ref1), izb1.all, izb1.flickering, izb32.all,
            izb32.flickering);
        // Measured on lavapipe (6 frames, 160x90): 0 on the grass and the wires at 1 spp; on the
        // animated scene 3 pixels (0.021 %) where the IZB and the reference disagree in some
        // frame, 8.3e-5; at 32 spp single bits of 0.11-0.19 % of pixels, 0.95e-5 to 2.1e-5. A
        // 512^2 shadow map on the grass: 0.18, a third of the pixels. The bounds are the
        // measured values with headroom 2.5x, four orders of magnitude below a shadow map.
        EXPECT_LE(izb1.all, 2e-4);
        EXPECT_LE(izb1.flickering, 5e-4);
        EXPECT_LE(izb32.all, 5e-5);
        EXPECT_LE(izb32.flickering, 5e-3);
    }
}

TEST_F(SequenceTest, AStillSequenceGivesNoFlickerForAnyTechnique) {
    Sequence still = kSequences[0];
    still.still = true;
    SequenceRun run(device(), still);
    const std::vector<metrics::ImageF> ref = run.reference(1);
    for (const shadow::TechniqueInfo* info : shadow::Registry::instance().all()) {
        SCOPED_TRACE(info->name);
        const metrics::ExcessFlicker e = metrics::excessFlicker(run.frames(info->name, {}), ref);
        EXPECT_EQ(e.all, 0.0);
        EXPECT_EQ(e.flickering, 0.0);
    }
}

TEST_F(SequenceTest, AShadowMapShimmersUnderATurningSun) {
    SequenceRun run(device(), kSequences[1]);
    const std::vector<metrics::ImageF> ref = run.reference(1);
    const metrics::ExcessFlicker map = metrics::excessFlicker(
        run.frames("shadowmap", {"shadowmap.resolution=512", "shadowmap.filter=hard"}), ref);
    std::printf(
        "[ INFO     ] shadowmap 512 hard on the grass: excess %.4g (edge %.4g, interior "
        "%.4g), %.3g of pixels flicker\n",
        map.all, map.edge, map.interior, map.flickering);
    EXPECT_GT(map.all, 0.05);  // measured 0.18
    EXPECT_GT(map.edge, map.interior) << "shimmer is at the shadows' edges";
}

}  // namespace
}  // namespace shadowlab::test
