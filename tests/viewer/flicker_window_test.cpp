// The flicker view's window: the per-pixel excess flicker of the last kFlickerFrames frames,
// equal to metrics::excessFlickerMap over those frames; zero where the technique follows the
// reference (however the reference moves); restarted by a frame of another size; a bad frame
// leaves it as it was.

#include "apps/viewer/flicker_window.h"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "framework/metrics/temporal.h"

namespace shadowlab::viewer {
namespace {

constexpr uint32_t kW = 6, kH = 4;

// Frame t of a reference whose shadow edge sweeps one column per frame (columns < t % kW lit).
metrics::ImageF sweep(size_t t) {
    metrics::ImageF f(kW, kH, 1, 0.0f);
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) f.at(x, y) = x < t % kW ? 1.0f : 0.0f;
    return f;
}

float maxOf(const metrics::ImageF& im) {
    float top = 0.0f;
    for (float v : im.data) top = std::max(top, v);
    return top;
}

TEST(FlickerWindow, ATechniqueThatFollowsTheReferenceIsBlack) {
    FlickerWindow w;
    EXPECT_EQ(w.frames(), 0u);
    EXPECT_TRUE(w.map().empty());
    for (size_t t = 0; t < 2 * kFlickerFrames; ++t) {
        metrics::ImageF biased = sweep(t);  // a constant bias is not flicker
        for (float& v : biased.data) v += 0.125f;
        w.add(biased, sweep(t));
        EXPECT_EQ(w.frames(), std::min(t + 1, kFlickerFrames));
    }
    ASSERT_EQ(w.map().width, kW);
    EXPECT_EQ(maxOf(w.map()), 0.0f);
    EXPECT_EQ(w.flickeringShare(), 0.0);
}

// One pixel the technique toggles every frame against a still reference: one unit per pair,
// so n frames give n - 1 there, up to the window's kFlickerFrames - 1 pairs.
TEST(FlickerWindow, AToggledPixelCountsEachPairInTheWindow) {
    FlickerWindow w;
    const metrics::ImageF still(kW, kH, 1, 0.0f);
    for (size_t t = 0; t < kFlickerFrames + 5; ++t) {
        metrics::ImageF technique = still;
        technique.at(2, 1) = float(t % 2);
        w.add(technique, still);
        EXPECT_FLOAT_EQ(w.map().at(2, 1), float(std::min(t, kFlickerFrames - 1)));
    }
    EXPECT_EQ(maxOf(w.map()), w.map().at(2, 1));
    EXPECT_DOUBLE_EQ(w.flickeringShare(), 1.0 / (kW * kH));
    metrics::PixelMask valid(kW * kH, 1);
    valid[1 * kW + 2] = 0;
    EXPECT_EQ(w.flickeringShare(&valid), 0.0);
    w.restart();
    EXPECT_EQ(w.frames(), 0u);
    EXPECT_TRUE(w.map().empty());
}

// Whatever the frames, the window's map is excessFlickerMap of its last kFlickerFrames frames.
TEST(FlickerWindow, TheMapIsThatOfTheLastFrames) {
    FlickerWindow w;
    std::vector<metrics::ImageF> technique, reference;
    for (size_t t = 0; t < kFlickerFrames + 7; ++t) {
        technique.push_back(sweep(t / 2));  // a step behind every other frame
        technique.back().at(uint32_t(t % kW), uint32_t(t % kH)) = 0.5f;
        reference.push_back(sweep(t));
        w.add(technique.back(), reference.back());
    }
    const size_t from = technique.size() - kFlickerFrames;
    const metrics::ImageF expected =
        metrics::excessFlickerMap({technique.begin() + long(from), technique.end()},
                                  {reference.begin() + long(from), reference.end()});
    ASSERT_EQ(w.map().data.size(), expected.data.size());
    for (size_t i = 0; i < expected.data.size(); ++i)
        EXPECT_FLOAT_EQ(w.map().data[i], expected.data[i]) << "pixel " << i;
    EXPECT_GT(maxOf(expected), 0.0f);
}

TEST(FlickerWindow, ANewSizeRestartsAndABadFrameChangesNothing) {
    FlickerWindow w;
    metrics::ImageF toggled = sweep(0);
    toggled.at(0, 0) = 1.0f;
    w.add(sweep(0), sweep(0));
    w.add(toggled, sweep(0));
    ASSERT_EQ(w.frames(), 2u);
    EXPECT_THROW(w.add(sweep(1), metrics::ImageF(kW + 1, kH, 1, 0.0f)), std::invalid_argument);
    EXPECT_THROW(w.add(sweep(1), metrics::ImageF(kW, kH, 3, 0.0f)), std::invalid_argument);
    EXPECT_EQ(w.frames(), 2u);
    EXPECT_FLOAT_EQ(w.map().at(0, 0), 1.0f);
    const metrics::ImageF small(3, 2, 1, 1.0f);
    w.add(small, small);
    EXPECT_EQ(w.frames(), 1u);
    EXPECT_EQ(w.map().width, 3u);
    EXPECT_EQ(maxOf(w.map()), 0.0f);
}

}  // namespace
}  // namespace shadowlab::viewer
