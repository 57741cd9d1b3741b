// LDR-FLIP against values derived by hand from the paper's definitions, with CIELAB values of
// the sRGB primaries as published (D65, e.g. Lindbloom's tables) rather than from flip.cpp.
#include "framework/metrics/flip.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace shadowlab::metrics {
namespace {

using detail::Lab;

// Published CIELAB (D65) of sRGB white, red, green and blue, to 4 decimals.
constexpr Lab kRed = {53.2408, 80.0925, 67.2032};
constexpr Lab kGreen = {87.7347, -86.1827, 83.1793};
constexpr Lab kBlue = {32.2970, 79.1875, -107.8602};

// The paper's colour error of two CIELAB colours, written out again here: Hunt, HyAB, power
// q_c = 0.7, compression with p_c = 0.4, p_t = 0.95 against c_max from green and blue.
double handColourError(Lab x, Lab y) {
    const auto huntOf = [](Lab c) { return Lab{c.l, c.l / 100 * c.a, c.l / 100 * c.b}; };
    const auto distance = [&](Lab p, Lab q) {
        p = huntOf(p);
        q = huntOf(q);
        return std::abs(p.l - q.l) +
               std::sqrt((p.a - q.a) * (p.a - q.a) + (p.b - q.b) * (p.b - q.b));
    };
    const double cMax = std::pow(distance(kGreen, kBlue), 0.7);
    const double e = std::pow(distance(x, y), 0.7);
    if (e < 0.4 * cMax) return 0.95 / (0.4 * cMax) * e;
    return 0.95 + (e - 0.4 * cMax) / (cMax - 0.4 * cMax) * 0.05;
}

// CIE lightness of an sRGB grey (the sRGB decoding, then L* = 116 Y^(1/3) - 16 above the
// linear segment).
double greyLightness(double encoded) {
    const double y = std::pow((encoded + 0.055) / 1.055, 2.4);
    return 116.0 * std::cbrt(y) - 16.0;
}

ImageF uniform(uint32_t w, uint32_t h, float r, float g, float b) {
    ImageF image(w, h, 3);
    for (size_t i = 0; i < image.pixelCount(); ++i) {
        image.data[i * 3] = r;
        image.data[i * 3 + 1] = g;
        image.data[i * 3 + 2] = b;
    }
    return image;
}

// A uniform pair: the CSF filters sum to 1 and the border is clamped, so every pixel keeps its
// colour; both images have no feature, so FLIP = dc everywhere. float maps: 1e-5 covers their
// rounding (values near 1 have a float ulp of 6e-8) and the 4 decimals of the published Lab
// values (an error of 5e-5 in L moves dc by less than 2e-6).
void expectUniformFlip(const ImageF& test, const ImageF& reference, double expected) {
    const ImageF map = flipMap(test, reference);
    ASSERT_EQ(map.channels, 1u);
    for (float v : map.data) ASSERT_NEAR(v, expected, 1e-5);
}

TEST(Flip, StandardViewingIs67PixelsPerDegree) {
    EXPECT_NEAR(FlipViewing{}.pixelsPerDegree(), 67.0206, 1e-4);
}

TEST(Flip, LabOfThePrimariesMatchesThePublishedValues) {
    for (auto [rgb, lab] :
         {std::pair{std::array{1.0, 0.0, 0.0}, kRed}, std::pair{std::array{0.0, 1.0, 0.0}, kGreen},
          std::pair{std::array{0.0, 0.0, 1.0}, kBlue}}) {
        const Lab got = detail::linearRgbToLab(rgb[0], rgb[1], rgb[2]);
        EXPECT_NEAR(got.l, lab.l, 2e-3);
        EXPECT_NEAR(got.a, lab.a, 2e-3);
        EXPECT_NEAR(got.b, lab.b, 2e-3);
    }
    const Lab white = detail::linearRgbToLab(1.0, 1.0, 1.0);
    EXPECT_NEAR(white.l, 100.0, 1e-9);
    EXPECT_NEAR(white.a, 0.0, 1e-9);
}

TEST(Flip, IdenticalImagesGiveZero) {
    ImageF image(48, 40, 3);
    for (size_t i = 0; i < image.data.size(); ++i) image.data[i] = float((i * 37) % 101) / 100.0f;
    const ImageF map = flipMap(image, image);
    for (float v : map.data) ASSERT_EQ(v, 0.0f);
}

TEST(Flip, UniformBlackAgainstWhite) {
    // HyAB = |100 - 0| = 100: above the knee, 0.95 + (100^0.7 - 16.51) / 24.76 * 0.05 = 0.9674.
    const double expected = handColourError({100.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    EXPECT_NEAR(expected, 0.9674, 1e-4);
    expectUniformFlip(uniform(40, 32, 0, 0, 0), uniform(40, 32, 1, 1, 1), expected);
}

TEST(Flip, UniformGreysBelowTheKnee) {
    // sRGB greys 0.5 and 0.6: L* 53.39 and 63.22, HyAB 9.83, on the linear segment: 0.2849.
    const double expected =
        handColourError({greyLightness(0.5), 0.0, 0.0}, {greyLightness(0.6), 0.0, 0.0});
    EXPECT_NEAR(expected, 0.2849, 1e-3);
    expectUniformFlip(uniform(40, 32, 0.5f, 0.5f, 0.5f), uniform(40, 32, 0.6f, 0.6f, 0.6f),
                      expected);
    // A grey image of 1 channel is the same grey in R, G and B.
    expectUniformFlip(ImageF(40, 32, 1, 0.5f), ImageF(40, 32, 1, 0.6f), expected);
}

TEST(Flip, UniformRedAgainstGreenUsesTheHuntAdjustment) {
    // Hunt-adjusted chroma: red (42.64, 35.78), green (-75.61, 72.98): HyAB 158.5, 0.9867.
    const double expected = handColourError(kRed, kGreen);
    EXPECT_NEAR(expected, 0.9867, 1e-3);
    expectUniformFlip(uniform(40, 32, 1, 0, 0), uniform(40, 32, 0, 1, 0), expected);
}

TEST(Flip, FeatureTermOfAUnitStepIsClosedForm) {
    // Reference: black left of column 20, white from it; test: black. The edge filter's
    // negative weights sum to -1 and its centre weight is 0, so on both columns beside the
    // step the reference's edge magnitude is exactly 1, the test's 0, and the point filter's
    // partial sums stay within [-1, 1]: df = (1 / sqrt 2)^0.5 = 0.8409 there.
    ImageF reference = uniform(40, 24, 0, 0, 0);
    for (uint32_t y = 0; y < 24; ++y)
        for (uint32_t x = 20; x < 40; ++x)
            for (uint32_t c = 0; c < 3; ++c) reference.at(x, y, c) = 1.0f;
    const ImageF test = uniform(40, 24, 0, 0, 0);
    const ImageF feature = detail::flipFeatureMap(test, reference, {});
    const double expected = std::pow(1.0 / std::sqrt(2.0), 0.5);
    for (uint32_t y = 0; y < 24; ++y) {
        EXPECT_NEAR(feature.at(19, y), expected, 1e-6);
        EXPECT_NEAR(feature.at(20, y), expected, 1e-6);
        // Far from the step (more than the 9-pixel filter radius): no feature at all.
        EXPECT_NEAR(feature.at(2, y), 0.0, 1e-6);
        EXPECT_NEAR(feature.at(37, y), 0.0, 1e-6);
    }
    // The feature term raises FLIP above the colour error where it is non-zero.
    const ImageF colour = detail::flipColourMap(test, reference, {});
    const ImageF flip = flipMap(test, reference);
    EXPECT_GT(flip.at(20, 10), colour.at(20, 10) + 0.01);
    EXPECT_NEAR(flip.at(37, 10), colour.at(37, 10), 1e-6);
}

TEST(Flip, ReferenceComputedOnceGivesTheSameMaps) {
    ImageF reference(40, 30, 3), a(40, 30, 3), b(40, 30, 3);
    for (size_t i = 0; i < reference.data.size(); ++i) {
        reference.data[i] = float((i * 37) % 101) / 100.0f;
        a.data[i] = float((i * 53) % 97) / 96.0f;
        b.data[i] = float((i * 11) % 89) / 88.0f;
    }
    const FlipReference once(reference);
    for (const ImageF* test : {&a, &b}) {
        const ImageF direct = flipMap(*test, reference);
        const ImageF reused = once.map(*test);
        ASSERT_EQ(direct.data.size(), reused.data.size());
        for (size_t i = 0; i < direct.data.size(); ++i) ASSERT_EQ(direct.data[i], reused.data[i]);
    }
    EXPECT_THROW(once.map(ImageF(40, 31, 3)), std::invalid_argument);
}

TEST(Flip, MeansSplitEdgeAndInterior) {
    ImageF map(2, 2, 1);
    map.data = {0.1f, 0.3f, 0.5f, 0.9f};
    const PixelMask edge = {1, 0, 0, 1}, valid = {1, 1, 1, 0};
    const FlipMeans m = flipMeans(map, edge, &valid);
    EXPECT_EQ(m.pixels, 3u);
    EXPECT_NEAR(m.all, 0.3, 1e-7);
    EXPECT_NEAR(m.edge, 0.1, 1e-7);
    EXPECT_NEAR(m.interior, 0.4, 1e-7);
}

TEST(Flip, BadInputIsRefusedWithOneSentence) {
    EXPECT_THROW(flipMap(ImageF(4, 4, 3), ImageF(4, 5, 3)), std::invalid_argument);
    EXPECT_THROW(flipMap(ImageF(4, 4, 2), ImageF(4, 4, 2)), std::invalid_argument);
    EXPECT_THROW(flipMap(ImageF(), ImageF()), std::invalid_argument);
    EXPECT_THROW(flipMeans(ImageF(2, 2, 1), PixelMask(3, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace shadowlab::metrics
