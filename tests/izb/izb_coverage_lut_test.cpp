// The 32 spp coverage table (CPU): lines that miss the footprint give full or empty masks,
// opposite lines give complementary masks, and the table's error against testing every sample
// is a few bits for lines across the footprint.

#include <bit>
#include <random>

#include <gtest/gtest.h>

#include "framework/shadow/sampling.h"
#include "techniques/izb/izb_coverage_lut.h"

namespace shadowlab::test {

TEST(CoverageLut, OppositeLinesAreComplementary) {
    auto lut = izb::makeCoverageLut();
    for (int a = 0; a < izb::kLutAngles; ++a) {
        for (int d = 0; d < izb::kLutDistances; ++d) {
            uint32_t m = lut[size_t(a) * izb::kLutDistances + size_t(d)];
            uint32_t opposite =
                lut[size_t((a + izb::kLutAngles / 2) % izb::kLutAngles) * izb::kLutDistances +
                    size_t(izb::kLutDistances - 1 - d)];
            EXPECT_EQ(m | opposite, ~0u) << a << " " << d;
            EXPECT_EQ(m & opposite, 0u) << a << " " << d;
        }
    }
}

TEST(CoverageLut, LinesMissingTheFootprintAreFullOrEmpty) {
    auto lut = izb::makeCoverageLut();
    // u >= -0.1: every sample; u <= -0.1 (i.e. -0.1 - u >= 0): none.
    EXPECT_EQ(izb::lutCoverage(lut, 0.1f, 1.0f, 0.0f), ~0u);
    EXPECT_EQ(izb::lutCoverage(lut, -1.1f, 1.0f, 0.0f), 0u);
    EXPECT_EQ(izb::lutCoverage(lut, 1.0f, 0.0f, 0.0f), ~0u);  // constant positive
    EXPECT_EQ(izb::lutCoverage(lut, -1.0f, 0.0f, 0.0f), 0u);  // constant negative
}

TEST(CoverageLut, FewBitsDifferFromExactForLinesAcrossTheFootprint) {
    auto lut = izb::makeCoverageLut();
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), offset(-0.7f, 0.7f);
    double differing = 0;
    int lines = 20000, worst = 0;
    for (int i = 0; i < lines; ++i) {
        float t = angle(rng), d = offset(rng);
        float b = std::cos(t), c = std::sin(t), a = d - 0.5f * b - 0.5f * c;
        uint32_t exact = 0;
        for (int k = 0; k < shadow::kSampleCount; ++k) {
            glm::vec2 s = shadow::samplePoint(k);
            if (a + b * s.x + c * s.y >= 0.0f) exact |= 1u << k;
        }
        int bits = std::popcount(exact ^ izb::lutCoverage(lut, a, b, c));
        differing += bits;
        worst = std::max(worst, bits);
    }
    double mean = differing / lines;
    std::printf(
        "[ INFO     ] coverage table vs exact: %.3f bits of 32 differ per line on "
        "average, at most %d\n",
        mean, worst);
    EXPECT_LT(mean, 1.0);
    EXPECT_LE(worst, 6);
}

}  // namespace shadowlab::test
