// A pane's flicker view on lavapipe: every rendered frame judged against the same-samples
// reference of that frame, accumulated over the frames of a turning sun. The IZB is exact on
// its samples, so its map is black everywhere; a coarse hard shadow map shimmers, so its map is
// not. A parameter or size change, or a frame rendered while the pane shows something else,
// restarts the window; a new light (the next frame) adds to it. With the animated scene's
// moving object the viewer makes its panes again every frame: the timing history and the
// window follow the animation across that.

#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "apps/shadowlab/scene_setup.h"
#include "apps/viewer/composition.h"
#include "apps/viewer/pane.h"
#include "apps/viewer/viewer_state.h"
#include "framework/render/gpu_scene.h"
#include "framework/scene/animation.h"
#include "tests/gpu/gpu_test_env.h"

namespace shadowlab::viewer {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 90;  // small: a reference is traced every frame
constexpr int kFrames = 8;
constexpr float kDegreesPerFrame = 0.5f;  // the sun's turn about +Y between frames

// The default scene, its camera, and its sun turned by kDegreesPerFrame per frame.
class TurningSun {
  public:
    explicit TurningSun(gpu::Device& device)
        : m_setup(app::loadSceneSetup("default", float(kWidth) / float(kHeight))),
          m_gpuScene(device, m_setup.scene) {
        m_turn.lightRotationSpeed = glm::radians(kDegreesPerFrame);  // per "second" = frame
    }
    render::FrameView view(int frame, uint32_t w = kWidth, uint32_t h = kHeight) const {
        return render::FrameView::make(m_setup.camera, scene::lightAt(m_turn, m_setup.light, frame),
                                       m_setup.scene.origin, w, h);
    }
    // The pane renders frames [from, from + count), each a new light, as the animation plays.
    void play(Pane& pane, int from, int count) const {
        for (int f = from; f < from + count; ++f) {
            pane.invalidate();
            ASSERT_TRUE(pane.render(view(f)));
            ASSERT_EQ(pane.error(), "") << "frame " << f;
        }
    }
    const scene::Scene& scene() const { return m_setup.scene; }
    const render::GpuScene& gpuScene() const { return m_gpuScene; }

  private:
    app::SceneSetup m_setup;
    render::GpuScene m_gpuScene;
    scene::Animation m_turn;
};

struct MapStats {
    float max = 0.0f;
    size_t nonzero = 0, valid = 0;
};

// Over the pixels with a sample; the pane's image there is the map's colour.
MapStats mapStats(const Pane& pane) {
    MapStats s;
    const metrics::ImageF& map = pane.flicker().map();
    const metrics::PixelMask& valid = pane.flickerValid();
    EXPECT_EQ(valid.size(), map.pixelCount());
    for (size_t i = 0; i < map.pixelCount() && i < valid.size(); ++i) {
        if (!valid[i]) continue;
        ++s.valid;
        s.max = std::max(s.max, map.data[i]);
        s.nonzero += map.data[i] > 0.0f ? 1 : 0;
    }
    return s;
}

class PaneFlicker : public test::GpuTest {};

TEST_F(PaneFlicker, TheIzbIsBlackAndACoarseShadowMapIsNot) {
    const TurningSun sun(device());
    Pane izb(device(), sun.gpuScene(), sun.scene(), "izb");
    izb.show = "flicker";
    sun.play(izb, 0, kFrames);
    EXPECT_EQ(izb.flicker().frames(), size_t(kFrames));
    EXPECT_EQ(izb.history().size(), size_t(kFrames)) << "every frame's time is in the history";
    const MapStats exact = mapStats(izb);
    ASSERT_GT(exact.valid, 1000u) << "the view shows the scene";  // 1884 of 14400 pixels
    EXPECT_EQ(exact.max, 0.0f);
    // Black where there is a sample: the heat map's zero.
    const metrics::ImageF& image = izb.image();
    for (size_t i = 0; i < image.pixelCount(); ++i) {
        if (!izb.flickerValid()[i]) continue;
        ASSERT_EQ(image.data[i * 3] + image.data[i * 3 + 1] + image.data[i * 3 + 2], 0.0f)
            << "pixel " << i;
    }

    Pane map(device(), sun.gpuScene(), sun.scene(), "shadowmap");
    map.params().assign("shadowmap.resolution=256");
    map.params().assign("shadowmap.filter=hard");
    map.changed();
    map.show = "flicker";
    sun.play(map, 0, kFrames);
    const MapStats coarse = mapStats(map);
    std::printf("[ INFO     ] shadowmap 256 hard, %d frames: %zu of %zu pixels flicker, max %.3g\n",
                kFrames, coarse.nonzero, coarse.valid, coarse.max);
    EXPECT_GT(coarse.nonzero, 0u);
    EXPECT_GT(coarse.max, 0.5f) << "whole shadow-edge steps, not rounding";
    EXPECT_GT(map.flicker().flickeringShare(&map.flickerValid()), 0.0);
}

TEST_F(PaneFlicker, ChangesRestartTheWindowAndNewFramesAddToIt) {
    const TurningSun sun(device());
    Pane pane(device(), sun.gpuScene(), sun.scene(), "shadowmap");
    pane.show = "flicker";
    sun.play(pane, 0, 3);
    EXPECT_EQ(pane.flicker().frames(), 3u);
    // A parameter change: the frames were another configuration's.
    pane.params().assign("shadowmap.resolution=512");
    pane.changed();
    sun.play(pane, 3, 2);
    EXPECT_EQ(pane.flicker().frames(), 2u);
    // Another size (as while the camera is dragged): a new window.
    pane.invalidate();
    ASSERT_TRUE(pane.render(sun.view(5, kWidth / 2, kHeight / 2)));
    EXPECT_EQ(pane.flicker().frames(), 1u);
    EXPECT_EQ(pane.flicker().map().width, kWidth / 2);
    sun.play(pane, 6, 2);
    EXPECT_EQ(pane.flicker().frames(), 2u);
    // A frame rendered while the pane shows its lit image is not judged: the window restarts,
    // and on a still view the flicker view renders once to have its first frame.
    pane.show = "lit";
    sun.play(pane, 8, 1);
    EXPECT_EQ(pane.flicker().frames(), 0u);
    pane.show = "flicker";
    EXPECT_TRUE(pane.render(sun.view(8)));
    EXPECT_EQ(pane.flicker().frames(), 1u);
    EXPECT_FALSE(pane.render(sun.view(8))) << "a still view costs nothing";
    EXPECT_EQ(pane.flicker().frames(), 1u);
}

// The animated scene moves an object: advance() uploads the scene again and makes the panes
// again each frame. What they recorded stays with them.
TEST_F(PaneFlicker, TheRecordFollowsAnAnimationThatMovesAnObject) {
    ViewerConfig config;
    config.scene = std::string(SHADOWLAB_SOURCE_DIR) + "/assets/scenes/animated.json";
    config.layout = Layout::One;
    config.width = uint32_t(kPanelWidth) + kWidth;
    config.height = kHeight;
    PaneConfig pane;
    pane.technique = "izb";
    pane.show = "flicker";
    config.panes = {pane};
    ViewerState state;
    initState(state, device(), config);
    ASSERT_TRUE(hasMovingObject(state.scene.setup->scene));
    setPlaying(state, true);
    const int w = int(config.width), h = int(config.height);
    for (int f = 0; f < 4; ++f) {
        advance(state, 1.0f / 30.0f);
        renderPanes(state, w, h);
        const Pane& p = *state.panes.all.front();
        ASSERT_EQ(p.error(), "");
        EXPECT_EQ(p.history().size(), size_t(f + 1));
        EXPECT_EQ(p.flicker().frames(), size_t(f + 1));
        EXPECT_EQ(p.flicker().map().width, kWidth);
    }
}

}  // namespace
}  // namespace shadowlab::viewer
