// Pictures of data keep the background apart (framework/metrics/data_picture.h): transparent in
// the visibility PNG, transparent white in colour-mapped debug images, whose map never starts
// at black (cascade 0 and an empty list read apart from the background).

#include "framework/metrics/data_picture.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace shadowlab::metrics {
namespace {

TEST(DataPicture, ViridisRunsFromVioletToYellowAndNeverTouchesBlackOrWhite) {
    const std::array<float, 3> low = viridis(0.0f), high = viridis(1.0f);
    EXPECT_NEAR(low[0], 0.267f, 0.02f);  // matplotlib's first entry: (0.267, 0.005, 0.329)
    EXPECT_NEAR(low[2], 0.329f, 0.02f);
    EXPECT_NEAR(high[0], 0.993f, 0.02f);  // its last: (0.993, 0.906, 0.144)
    EXPECT_NEAR(high[1], 0.906f, 0.02f);
    for (int i = 0; i <= 100; ++i) {
        const std::array<float, 3> c = viridis(float(i) / 100.0f);
        EXPECT_GT(c[0] + c[1] + c[2], 0.5f) << i;            // far from black
        EXPECT_LT(std::min({c[0], c[1], c[2]}), 0.5f) << i;  // far from white
    }
    EXPECT_EQ(viridis(-3.0f), low);
    EXPECT_EQ(viridis(std::numeric_limits<float>::quiet_NaN()), high);
}

TEST(DataPicture, BackgroundIsTransparentAndZeroIsNotBlack) {
    ImageF values(3, 1, 1);
    values.data = {0.0f, 2.0f, 0.0f};  // e.g. cascade 0, cascade 2, and the background's 0
    const PixelMask covered = {1, 1, 0};
    const ImageF rgba = colourMapped(values, covered);
    ASSERT_EQ(rgba.channels, 4u);
    EXPECT_EQ(rgba.at(0, 0, 3), 1.0f);
    EXPECT_EQ(rgba.at(2, 0, 3), 0.0f);
    for (uint32_t c = 0; c < 3; ++c) {
        EXPECT_EQ(rgba.at(0, 0, c), viridis(0.0f)[c]);
        EXPECT_EQ(rgba.at(1, 0, c), viridis(1.0f)[c]);  // scaled by the largest covered value
        EXPECT_EQ(rgba.at(2, 0, c), 1.0f);
    }
    const ImageF vis = visibilityWithAlpha(values, covered);
    ASSERT_EQ(vis.channels, 2u);
    EXPECT_EQ(vis.at(1, 0, 0), 2.0f);
    EXPECT_EQ(vis.at(1, 0, 1), 1.0f);
    EXPECT_EQ(vis.at(2, 0, 1), 0.0f);
    ImageF gbuffer(2, 1, 8);
    gbuffer.at(1, 0, 3) = 4.5f;  // view depth: drawn
    EXPECT_EQ(coveredPixels(gbuffer), (PixelMask{0, 1}));
    EXPECT_THROW(colourMapped(values, PixelMask{1}), std::invalid_argument);
}

}  // namespace
}  // namespace shadowlab::metrics
