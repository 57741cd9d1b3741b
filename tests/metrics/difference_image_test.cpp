#include "framework/metrics/difference_image.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "framework/metrics/image_io.h"
#include "test_dir.h"

namespace shadowlab::metrics {
namespace {

using DifferenceFiles = testing::TempDirTest;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Technique and reference of 5 pixels in a row: d = +1, -1, 0, NaN, +1/64.
void makePair(ImageF& technique, ImageF& reference) {
    reference = ImageF(5, 1, 1);
    technique = ImageF(5, 1, 1);
    reference.data = {0.0f, 1.0f, 0.5f, 0.5f, 0.5f};
    technique.data = {1.0f, 0.0f, 0.5f, kNaN, 0.5f + 1.0f / 64.0f};
}

void expectRgb(const ImageF& img, uint32_t x, float r, float g, float b) {
    EXPECT_FLOAT_EQ(img.at(x, 0, 0), r) << "pixel " << x;
    EXPECT_FLOAT_EQ(img.at(x, 0, 1), g) << "pixel " << x;
    EXPECT_FLOAT_EQ(img.at(x, 0, 2), b) << "pixel " << x;
}

TEST(DifferenceImage, SignedDifferenceIsTechniqueMinusReference) {
    ImageF t, r;
    makePair(t, r);
    const ImageF d = signedDifference(t, r);
    ASSERT_EQ(d.channels, 1u);
    ASSERT_EQ(d.width, 5u);
    EXPECT_EQ(d.data[0], 1.0f);
    EXPECT_EQ(d.data[1], -1.0f);
    EXPECT_EQ(d.data[2], 0.0f);
    EXPECT_TRUE(std::isnan(d.data[3]));
    EXPECT_EQ(d.data[4], 1.0f / 64.0f);
}

TEST(DifferenceImage, HeatMapColours) {
    ImageF t, r;
    makePair(t, r);
    const ImageF heat = differenceHeatMap(t, r);
    ASSERT_EQ(heat.channels, 3u);
    expectRgb(heat, 0, 1.0f, 0.0f, 0.0f);                 // +1: red (false-lit)
    expectRgb(heat, 1, 0.0f, 0.0f, 1.0f);                 // -1: blue (false-shadowed)
    expectRgb(heat, 2, kHeatZero, kHeatZero, kHeatZero);  // 0: light grey
    expectRgb(heat, 3, 1.0f, 0.0f, 1.0f);                 // NaN: magenta
    EXPECT_GT(kHeatZero, 0.85f);
    EXPECT_LT(kHeatZero, 1.0f);
    // +1/64: sqrt ramp, an eighth of the way from grey to red; visibly reddish.
    const float g = kHeatZero * (1.0f - 0.125f);
    expectRgb(heat, 4, kHeatZero + 0.125f * (1.0f - kHeatZero), g, g);
    EXPECT_LT(heat.at(4, 0, 1), kHeatZero - 0.1f);
}

TEST(DifferenceImage, HeatMapGrowsWithMagnitudeAndClampsBeyondOne) {
    ImageF r(4, 1, 1, 0.0f), t(4, 1, 1);
    t.data = {0.25f, 0.5f, 1.0f, 3.0f};
    const ImageF heat = differenceHeatMap(t, r);
    for (uint32_t x = 1; x < 3; ++x) {
        EXPECT_LT(heat.at(x, 0, 1), heat.at(x - 1, 0, 1));  // less green, redder
        EXPECT_GE(heat.at(x, 0, 0), heat.at(x - 1, 0, 0));
    }
    expectRgb(heat, 3, 1.0f, 0.0f, 0.0f);
    ImageF neg(1, 1, 1, -2.0f);
    expectRgb(differenceHeatMap(neg, ImageF(1, 1, 1, 0.0f)), 0, 0.0f, 0.0f, 1.0f);
}

TEST(DifferenceImage, MismatchedInputsThrow) {
    EXPECT_THROW(signedDifference(ImageF(2, 2, 1), ImageF(2, 3, 1)), std::invalid_argument);
    EXPECT_THROW(differenceHeatMap(ImageF(2, 2, 3), ImageF(2, 2, 3)), std::invalid_argument);
}

TEST_F(DifferenceFiles, WritesExrAndPngThatReadBack) {
    ImageF t, r;
    makePair(t, r);
    const auto stem = m_dir / "shot.001";
    writeDifference(stem, t, r);
    EXPECT_EQ(listFiles(), (std::vector<std::string>{"shot.001.exr", "shot.001.png"}));

    const ImageF exr = readExr(m_dir / "shot.001.exr");
    ASSERT_EQ(exr.channels, 1u);
    ASSERT_EQ(exr.width, 5u);
    const ImageF d = signedDifference(t, r);
    for (size_t i = 0; i < d.data.size(); ++i) {
        if (std::isnan(d.data[i]))
            EXPECT_TRUE(std::isnan(exr.data[i]));
        else
            EXPECT_EQ(exr.data[i], d.data[i]) << i;
    }

    uint32_t depth = 0;
    const ImageF png = readPng(m_dir / "shot.001.png", &depth);
    EXPECT_EQ(depth, 8u);
    ASSERT_EQ(png.channels, 3u);
    ASSERT_EQ(png.width, 5u);
    const ImageF heat = differenceHeatMap(t, r);
    for (size_t i = 0; i < heat.data.size(); ++i)
        EXPECT_NEAR(png.data[i], heat.data[i], 0.5 / 255 + 1e-6) << i;
    expectRgb(png, 0, 1.0f, 0.0f, 0.0f);
    expectRgb(png, 3, 1.0f, 0.0f, 1.0f);
}

TEST_F(DifferenceFiles, BadArgumentsWriteNothing) {
    EXPECT_THROW(writeDifference(m_dir / "x", ImageF(2, 2, 1), ImageF(3, 2, 1)),
                 std::invalid_argument);
    EXPECT_TRUE(listFiles().empty());
}

}  // namespace
}  // namespace shadowlab::metrics
