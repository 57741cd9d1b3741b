#include "framework/metrics/temporal.h"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace shadowlab::metrics {
namespace {

// n frames of w x h, frame t filled with values[t % values.size()].
std::vector<ImageF> cycle(size_t n, const std::vector<float>& values, uint32_t w = 4,
                          uint32_t h = 3) {
    std::vector<ImageF> frames;
    for (size_t t = 0; t < n; ++t) frames.emplace_back(w, h, 1, values[t % values.size()]);
    return frames;
}

TEST(Temporal, StaticFramesDoNotChange) {
    EXPECT_EQ(meanFrameChange(cycle(5, {0.3f})), 0.0);
}

TEST(Temporal, AlternatingFramesChangeFully) {
    EXPECT_EQ(meanFrameChange(cycle(6, {0.0f, 1.0f})), 1.0);
    EXPECT_EQ(meanFrameChange(cycle(2, {1.0f, 0.0f})), 1.0);
}

TEST(Temporal, MeanIsPerPairThenOverPairs) {
    // Pair 1: one pixel of 4 changes by 1 (0.25); pair 2: every pixel by 0.5 (0.5).
    std::vector<ImageF> frames = cycle(3, {0.0f}, 2, 2);
    frames[1].at(1, 1) = 1.0f;
    frames[2] = ImageF(2, 2, 1, 0.5f);
    frames[2].at(1, 1) = 0.5f;
    // Pair 2: |0.5-0|*3 + |0.5-1| = 2.0 over 4 = 0.5.
    EXPECT_DOUBLE_EQ(meanFrameChange(frames), (0.25 + 0.5) / 2);
    // The valid mask keeps only pixel (1,1): changes 1 then 0.5.
    const PixelMask valid = {0, 0, 0, 1};
    EXPECT_DOUBLE_EQ(meanFrameChange(frames, &valid), 0.75);
    const PixelMask none(4, 0);
    EXPECT_EQ(meanFrameChange(frames, &none), 0.0);
}

TEST(Temporal, NonFiniteCountsAsFullChange) {
    std::vector<ImageF> frames = cycle(2, {0.5f}, 2, 1);
    frames[1].at(0, 0) = std::numeric_limits<float>::quiet_NaN();
    EXPECT_DOUBLE_EQ(meanFrameChange(frames), 0.5);
}

TEST(Temporal, FewerThanTwoFramesIsZero) {
    EXPECT_EQ(meanFrameChange({}), 0.0);
    EXPECT_EQ(meanFrameChange(cycle(1, {1.0f})), 0.0);
    const FlickerStats s = flicker(cycle(1, {1.0f}), cycle(1, {0.0f}));
    EXPECT_EQ(s.technique, 0.0);
    EXPECT_EQ(s.reference, 0.0);
    EXPECT_EQ(s.excess, 0.0);
}

TEST(Temporal, FlickerExcessIsWhatTheTruthDoesNotHave) {
    // Technique flips every frame; the truth changes by 0.25 per frame.
    const FlickerStats s = flicker(cycle(4, {0.0f, 1.0f}), cycle(4, {0.25f, 0.5f}));
    EXPECT_EQ(s.technique, 1.0);
    EXPECT_EQ(s.reference, 0.25);
    EXPECT_EQ(s.excess, 0.75);
    // A technique steadier than the truth has no excess (never negative).
    const FlickerStats steady = flicker(cycle(4, {0.5f}), cycle(4, {0.0f, 1.0f}));
    EXPECT_EQ(steady.technique, 0.0);
    EXPECT_EQ(steady.reference, 1.0);
    EXPECT_EQ(steady.excess, 0.0);
}

TEST(Temporal, MismatchesThrow) {
    EXPECT_THROW(flicker(cycle(3, {0.0f}), cycle(4, {0.0f})), std::invalid_argument);
    EXPECT_THROW(flicker(cycle(3, {0.0f}, 4, 3), cycle(3, {0.0f}, 3, 4)), std::invalid_argument);
    std::vector<ImageF> frames = cycle(3, {0.0f});
    frames[2] = ImageF(4, 2, 1);
    EXPECT_THROW(meanFrameChange(frames), std::invalid_argument);
    frames[2] = ImageF(4, 3, 2);
    EXPECT_THROW(meanFrameChange(frames), std::invalid_argument);
    const PixelMask shortMask(11, 1);
    EXPECT_THROW(meanFrameChange(cycle(3, {0.0f}), &shortMask), std::invalid_argument);
    // Counts mismatch is checked even below two frames.
    EXPECT_THROW(flicker(cycle(1, {0.0f}), {}), std::invalid_argument);
}

// A technique equal to the reference, or off it by a constant bias, has no excess flicker at
// any pixel, whatever the reference does; a still sequence has none either.
TEST(Temporal, ExcessFlickerIsZeroForTheReferenceAndAConstantBias) {
    std::vector<ImageF> reference = cycle(5, {0.0f, 1.0f, 0.25f}, 6, 4);
    for (size_t t = 0; t < reference.size(); ++t) reference[t].at(t % 6, 1) = 0.5f;
    EXPECT_EQ(excessFlicker(reference, reference).all, 0.0);
    std::vector<ImageF> biased = reference;
    for (ImageF& f : biased)
        for (float& v : f.data) v += 0.125f;
    const ExcessFlicker e = excessFlicker(biased, reference);
    EXPECT_EQ(e.all, 0.0);
    EXPECT_EQ(e.flickering, 0.0);
    for (float v : e.perPixel.data) EXPECT_EQ(v, 0.0f);
    const std::vector<ImageF> still = cycle(4, {0.5f});
    EXPECT_EQ(excessFlicker(still, still).all, 0.0);
}

// One pixel that the technique toggles every frame while the reference stays: the sum over the
// 3 pairs is 3 at that pixel, it is an edge pixel of nobody (the reference is flat), so all and
// interior are 3 / 12 pixels / 3 pairs, and 1 pixel of 12 flickers. Unlike flicker(), a change
// elsewhere in the reference does not hide it.
TEST(Temporal, ExcessFlickerCountsEachPixelsOwnChange) {
    std::vector<ImageF> reference = cycle(4, {0.0f}, 4, 3);
    std::vector<ImageF> technique = reference;
    for (size_t t = 0; t < technique.size(); ++t) technique[t].at(2, 1) = float(t % 2);
    ExcessFlicker e = excessFlicker(technique, reference);
    EXPECT_FLOAT_EQ(e.perPixel.at(2, 1), 3.0f);
    EXPECT_DOUBLE_EQ(e.all, 3.0 / 12.0 / 3.0);
    EXPECT_DOUBLE_EQ(e.interior, e.all);
    EXPECT_EQ(e.edgePixels, 0u);
    EXPECT_DOUBLE_EQ(e.flickering, 1.0 / 12.0);
    // The reference flickers at another pixel by the same amount: flicker() sees no excess.
    for (size_t t = 0; t < reference.size(); ++t) reference[t].at(0, 0) = float(t % 2);
    for (size_t t = 0; t < technique.size(); ++t) technique[t].at(0, 0) = 0.0f;
    EXPECT_EQ(flicker(technique, reference).excess, 0.0);
    e = excessFlicker(technique, reference);
    EXPECT_FLOAT_EQ(e.perPixel.at(0, 0), 3.0f);
    EXPECT_FLOAT_EQ(e.perPixel.at(2, 1), 3.0f);
    EXPECT_GT(e.edge, 0.0);  // (0, 0) and its neighbours are edge pixels of frames 1 and 3
    EXPECT_THROW(excessFlicker(cycle(3, {0.0f}), cycle(2, {0.0f})), std::invalid_argument);
}

// The map alone is excessFlicker's perPixel, and it adds up over the pairs: the map of frames
// 0..4 is that of 0..2 plus that of 2..4 at every pixel (what the viewer's flicker window sums).
TEST(Temporal, ExcessFlickerMapIsPerPixelAndAddsUpOverPairs) {
    std::vector<ImageF> reference = cycle(5, {0.0f, 1.0f}, 5, 3);
    std::vector<ImageF> technique = cycle(5, {0.25f}, 5, 3);
    for (size_t t = 0; t < technique.size(); ++t) technique[t].at(t % 5, 2) = 0.75f;
    const ImageF map = excessFlickerMap(technique, reference);
    EXPECT_EQ(map.data, excessFlicker(technique, reference).perPixel.data);
    const auto part = [](const std::vector<ImageF>& v, size_t from, size_t to) {
        return std::vector<ImageF>(v.begin() + long(from), v.begin() + long(to));
    };
    const ImageF a = excessFlickerMap(part(technique, 0, 3), part(reference, 0, 3));
    const ImageF b = excessFlickerMap(part(technique, 2, 5), part(reference, 2, 5));
    for (size_t i = 0; i < map.pixelCount(); ++i)
        EXPECT_FLOAT_EQ(map.data[i], a.data[i] + b.data[i]) << "pixel " << i;
    // A static technique against a reference that flips 4 times: 4. At (1, 2) the technique's
    // own +0.5, -0.5 goes with the flips (0.5 + 0.5 + 1 + 1); at (2, 2) against them (1 + 1.5
    // + 1.5 + 1).
    EXPECT_FLOAT_EQ(map.at(0, 0), 4.0f);
    EXPECT_FLOAT_EQ(map.at(1, 2), 3.0f);
    EXPECT_FLOAT_EQ(map.at(2, 2), 5.0f);
    EXPECT_TRUE(excessFlickerMap({}, {}).empty());
    EXPECT_EQ(excessFlickerMap(cycle(1, {0.0f}), cycle(1, {1.0f})).data,
              std::vector<float>(12, 0.0f));
    EXPECT_THROW(excessFlickerMap(cycle(2, {0.0f}), cycle(2, {0.0f}, 3, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace shadowlab::metrics
