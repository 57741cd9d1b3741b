// What the viewer writes over its panes, without a window: the parameters that differ from the
// defaults (only those that apply), the colour bar of a debug heat map and its top value, the
// pixel inspector's readout at a window position (the same pixel compose() draws there), and
// the sentence a debug view gets when its technique does not draw it as configured.

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "apps/shadowlab/scene_setup.h"
#include "apps/viewer/pane.h"
#include "apps/viewer/pane_overlay.h"
#include "framework/render/gpu_scene.h"
#include "framework/shadow/registry.h"
#include "tests/gpu/gpu_test_env.h"

namespace shadowlab::viewer {
namespace {

constexpr uint32_t kWidth = 96, kHeight = 54;

class PaneOverlay : public test::GpuTest {
  protected:
    void SetUp() override {
        test::GpuTest::SetUp();
        m_setup = app::loadSceneSetup("default", float(kWidth) / float(kHeight));
        m_gpuScene.emplace(device(), m_setup.scene);
    }
    render::FrameView view() const {
        return render::FrameView::make(m_setup.camera, m_setup.light, m_setup.scene.origin, kWidth,
                                       kHeight);
    }
    app::SceneSetup m_setup;
    std::optional<render::GpuScene> m_gpuScene;
};

bool contains(const std::vector<std::string>& lines, const std::string& text) {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

}  // namespace

TEST(PaneOverlayText, DifferingParamsNameOnlyChangedParametersThatApply) {
    shadow::ParamSet map = shadow::Registry::instance().defaults("shadowmap");
    EXPECT_EQ(differingParams(map), "");
    map.assign("shadowmap.resolution=512");
    map.assign("shadowmap.filter=hard");
    EXPECT_EQ(differingParams(map), "resolution=512 filter=hard");
    map.assign("shadowmap.evsm_positive=30");  // kept, but it does not apply to hard
    EXPECT_EQ(differingParams(map), "resolution=512 filter=hard");
    map.assign("shadowmap.filter=evsm");
    EXPECT_EQ(differingParams(map), "resolution=512 filter=evsm evsm_positive=30");
}

TEST_F(PaneOverlay, DebugHeatMapHasAColourBarAndTheInspectorReadsItsPixels) {
    Pane pane(device(), *m_gpuScene, m_setup.scene, "izb");
    pane.params().assign("izb.stats=true");
    pane.changed();
    pane.show = "debug:pixel_list_length";
    ASSERT_TRUE(pane.render(view()));
    ASSERT_EQ(pane.error(), "");
    const std::vector<std::string> lines = overlayLines(pane, 1);
    EXPECT_EQ(lines.front(), "pane 2: izb (debug:pixel_list_length)");
    EXPECT_TRUE(contains(lines, "stats=true"));
    EXPECT_TRUE(contains(lines, " ms"));
    const std::optional<ColourBar> bar = colourBarOf(pane);
    ASSERT_TRUE(bar.has_value());
    EXPECT_EQ(bar->ramp, ColourBar::Ramp::Heat);
    const metrics::ImageF* lengths = nullptr;
    for (const auto& [name, image] : pane.debugImages())
        if (name == "pixel_list_length") lengths = &image;
    ASSERT_NE(lengths, nullptr);
    float top = 0.0f;
    for (float v : lengths->data) top = std::max(top, v);
    EXPECT_GT(top, 0.0f);
    EXPECT_EQ(bar->high, top);
    // A rectangle twice the image's size at (10, 20): window pixel (10 + 2x + 1, 20 + 2y) is
    // image pixel (x, y).
    const Rect rect{10, 20, int(2 * kWidth), int(2 * kHeight)};
    for (uint32_t y = 0; y < kHeight; y += 7) {
        for (uint32_t x = 0; x < kWidth; x += 5) {
            const auto r = pixelAt(pane, rect, 10.0 + 2 * x + 1, 20.0 + 2 * y);
            ASSERT_TRUE(r.has_value());
            EXPECT_EQ(r->x, x);
            EXPECT_EQ(r->y, y);
            ASSERT_GE(r->values.size(), 2u);
            EXPECT_EQ(r->values[0].first, "visibility");
            EXPECT_EQ(r->values[0].second, pane.visibility().at(x, y, 0));
            const auto length = std::find_if(r->values.begin(), r->values.end(), [](const auto& v) {
                return v.first == "pixel_list_length";
            });
            ASSERT_NE(length, r->values.end());
            EXPECT_EQ(length->second, lengths->at(x, y, 0));
        }
    }
    EXPECT_FALSE(pixelAt(pane, rect, 9.0, 30.0).has_value());  // left of the rectangle
    EXPECT_FALSE(pixelAt(pane, rect, 10.0 + 2 * kWidth, 30.0).has_value());
}

TEST_F(PaneOverlay, ADebugViewTheTechniqueDoesNotDrawSaysWhy) {
    Pane pane(device(), *m_gpuScene, m_setup.scene, "izb");
    pane.show = "debug:list_length";  // without izb.stats
    ASSERT_TRUE(pane.render(view()));
    EXPECT_EQ(pane.missingView(), "list_length needs izb.stats=true");
    EXPECT_TRUE(contains(overlayLines(pane, 0), "list_length needs izb.stats=true"));
    EXPECT_FALSE(colourBarOf(pane).has_value());
    // list_length is per light-space texel: the pane cannot show it per pixel, and says so.
    pane.params().assign("izb.stats=true");
    pane.changed();
    ASSERT_TRUE(pane.render(view()));
    EXPECT_NE(pane.missingView().find("list_length is "), std::string::npos) << pane.missingView();
    EXPECT_NE(pane.missingView().find("not per pixel"), std::string::npos);
    EXPECT_FALSE(colourBarOf(pane).has_value());
    pane.show = "lit";
    EXPECT_EQ(pane.missingView(), "");
    EXPECT_FALSE(colourBarOf(pane).has_value());  // no heat map
}

}  // namespace shadowlab::viewer
