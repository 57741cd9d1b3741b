#include "framework/metrics/visibility_error.h"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

namespace shadowlab::metrics {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Lit (1) for x < edgeColumn, shadowed (0) from edgeColumn on: a vertical shadow edge.
ImageF halfPlane(uint32_t w, uint32_t h, uint32_t edgeColumn) {
    ImageF img(w, h, 1, 1.0f);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = edgeColumn; x < w; ++x) img.at(x, y) = 0.0f;
    return img;
}

ImageF dot(uint32_t w, uint32_t h, uint32_t dx, uint32_t dy) {
    ImageF img(w, h, 1, 1.0f);
    img.at(dx, dy) = 0.0f;
    return img;
}

// The mask as rows of '#' (edge) and '.', for readable failures.
std::string picture(const PixelMask& mask, uint32_t w) {
    std::string s;
    for (size_t i = 0; i < mask.size(); ++i) {
        s += mask[i] ? '#' : '.';
        if ((i + 1) % w == 0) s += '\n';
    }
    return s;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "<no exception>";
}

TEST(VisibilityError, AllLitAgainstAllLitIsExact) {
    const ImageF lit(8, 6, 1, 1.0f);
    const VisibilityError e = compareVisibility(lit, lit);
    EXPECT_EQ(e.all.pixels, 48u);
    EXPECT_EQ(e.all.mae, 0.0);
    EXPECT_EQ(e.all.rmse, 0.0);
    EXPECT_EQ(e.all.maxAbs, 0.0);
    EXPECT_EQ(e.all.wrongPixels, 0u);
    EXPECT_EQ(e.all.wrongFraction, 0.0);
    // A uniform reference has no edges.
    EXPECT_EQ(e.edge.pixels, 0u);
    EXPECT_EQ(e.interior.pixels, 48u);
}

TEST(VisibilityError, AllShadowedAgainstAllLitIsFullyFalseShadowed) {
    const VisibilityError e = compareVisibility(ImageF(5, 4, 1, 0.0f), ImageF(5, 4, 1, 1.0f));
    EXPECT_EQ(e.all.mae, 1.0);
    EXPECT_EQ(e.all.rmse, 1.0);
    EXPECT_EQ(e.all.maxAbs, 1.0);
    EXPECT_EQ(e.all.wrongFraction, 1.0);
    EXPECT_EQ(e.all.falseShadowedFraction, 1.0);
    EXPECT_EQ(e.all.falseLitFraction, 0.0);
    EXPECT_EQ(e.all.wrongPixels, 20u);
    // And the other way round: light leaking everywhere.
    const VisibilityError leak = compareVisibility(ImageF(5, 4, 1, 1.0f), ImageF(5, 4, 1, 0.0f));
    EXPECT_EQ(leak.all.falseLitFraction, 1.0);
    EXPECT_EQ(leak.all.falseShadowedFraction, 0.0);
}

TEST(VisibilityError, ShiftedEdgeIsWrongInOneEdgeColumnOnly) {
    const uint32_t w = 12, h = 7;
    const ImageF reference = halfPlane(w, h, 6);
    // Reference crack between columns 5 and 6: the edge region is exactly those two columns.
    const PixelMask edges = edgeMask(reference);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            EXPECT_EQ(edges[y * w + x], (x == 5 || x == 6) ? 1 : 0) << picture(edges, w);

    for (uint32_t shifted : {7u, 5u}) {
        // 7: column 6 lit by mistake (false-lit); 5: column 5 shadowed by mistake.
        const VisibilityError e = compareVisibility(halfPlane(w, h, shifted), reference);
        EXPECT_EQ(e.all.wrongPixels, h) << shifted;
        EXPECT_EQ(e.edge.wrongPixels, h);
        EXPECT_EQ(e.edge.pixels, 2u * h);
        EXPECT_EQ(e.edge.wrongFraction, 0.5);
        EXPECT_EQ(e.interior.pixels, (w - 2) * h);
        EXPECT_EQ(e.interior.wrongPixels, 0u);
        EXPECT_EQ(e.interior.mae, 0.0);
        EXPECT_EQ(e.interior.maxAbs, 0.0);
        EXPECT_DOUBLE_EQ(e.all.mae, 1.0 / w);
        EXPECT_EQ(e.all.falseLitFraction, shifted == 7 ? 1.0 / w : 0.0);
        EXPECT_EQ(e.all.falseShadowedFraction, shifted == 5 ? 1.0 / w : 0.0);
    }
}

TEST(VisibilityError, DotEdgeRegionIsItsThreeByThreeBlock) {
    const uint32_t w = 7, h = 6;
    const PixelMask edges = edgeMask(dot(w, h, 3, 2));
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const bool inBlock = x >= 2 && x <= 4 && y >= 1 && y <= 3;
            EXPECT_EQ(edges[y * w + x], inBlock ? 1 : 0) << x << "," << y << "\n"
                                                         << picture(edges, w);
        }
}

TEST(VisibilityError, EdgeRegionIsClippedAtImageBorders) {
    const uint32_t w = 5, h = 4;
    // Corner dot: 2x2 block.
    const PixelMask corner = edgeMask(dot(w, h, 0, 0));
    EXPECT_EQ(picture(corner, w), "##...\n##...\n.....\n.....\n");
    // Dot on the right border: 2 columns x 3 rows.
    const PixelMask side = edgeMask(dot(w, h, 4, 2));
    EXPECT_EQ(picture(side, w), ".....\n...##\n...##\n...##\n");
    // Dot on the bottom-right corner.
    EXPECT_EQ(picture(edgeMask(dot(w, h, 4, 3)), w), ".....\n.....\n...##\n...##\n");
}

TEST(VisibilityError, ThresholdIsStrictlyAboveOneSixtyFourth) {
    const ImageF reference(4, 4, 1, 0.5f);
    // 0.5 +- 1/64 is exact in float: not wrong.
    const float atThreshold = 0.5f + float(kWrongThreshold);
    ASSERT_EQ(double(atThreshold) - 0.5, kWrongThreshold);
    ImageF t(4, 4, 1, 0.5f);
    t.at(1, 1) = atThreshold;
    t.at(2, 2) = 0.5f - float(kWrongThreshold);
    VisibilityError e = compareVisibility(t, reference);
    EXPECT_EQ(e.all.wrongPixels, 0u);
    EXPECT_DOUBLE_EQ(e.all.maxAbs, kWrongThreshold);
    // The next float up (and down) is wrong, on the right side.
    t.at(1, 1) = std::nextafter(atThreshold, 1.0f);
    t.at(2, 2) = std::nextafter(0.5f - float(kWrongThreshold), 0.0f);
    e = compareVisibility(t, reference);
    EXPECT_EQ(e.all.wrongPixels, 2u);
    EXPECT_EQ(e.all.falseLitFraction, 1.0 / 16);
    EXPECT_EQ(e.all.falseShadowedFraction, 1.0 / 16);
    // Same rule for discontinuities of the reference.
    ImageF ref2(3, 1, 1, 0.5f);
    ref2.at(2, 0) = atThreshold;
    EXPECT_EQ(picture(edgeMask(ref2), 3), "...\n");
    ref2.at(2, 0) = std::nextafter(atThreshold, 1.0f);
    EXPECT_EQ(picture(edgeMask(ref2), 3), ".##\n");
}

TEST(VisibilityError, ValidMaskExcludesPixels) {
    const ImageF reference(4, 2, 1, 1.0f);
    ImageF t(4, 2, 1, 1.0f);
    t.at(0, 0) = 0.0f;  // wrong, but excluded
    t.at(3, 1) = 0.5f;  // wrong, included
    PixelMask valid(8, 1);
    valid[0] = 0;
    valid[1] = 0;
    const VisibilityError e = compareVisibility(t, reference, &valid);
    EXPECT_EQ(e.all.pixels, 6u);
    EXPECT_EQ(e.all.wrongPixels, 1u);
    EXPECT_DOUBLE_EQ(e.all.mae, 0.5 / 6);
    EXPECT_EQ(e.all.maxAbs, 0.5);
    // Nothing included: every statistic is 0.
    const PixelMask none(8, 0);
    const VisibilityError empty = compareVisibility(t, reference, &none);
    EXPECT_EQ(empty.all.pixels, 0u);
    EXPECT_EQ(empty.all.mae, 0.0);
    EXPECT_EQ(empty.all.wrongFraction, 0.0);
}

TEST(VisibilityError, RmseAndMaxMatchAHandComputedExample) {
    // d = {0.5, -0.25, 0, 0.125}: mae = 0.875/4, rmse = sqrt((0.25+0.0625+0.015625)/4).
    ImageF reference(2, 2, 1, 0.5f);
    ImageF t(2, 2, 1, 0.5f);
    t.data = {1.0f, 0.25f, 0.5f, 0.625f};
    const VisibilityError e = compareVisibility(t, reference);
    EXPECT_DOUBLE_EQ(e.all.mae, 0.875 / 4);
    EXPECT_DOUBLE_EQ(e.all.rmse, std::sqrt(0.328125 / 4));
    EXPECT_EQ(e.all.maxAbs, 0.5);
    EXPECT_EQ(e.all.wrongPixels, 3u);
    EXPECT_EQ(e.all.falseLitFraction, 0.5);
    EXPECT_EQ(e.all.falseShadowedFraction, 0.25);
}

TEST(VisibilityError, NonFiniteTechniqueIsMaximallyWrong) {
    ImageF reference(3, 1, 1, 1.0f);
    reference.at(0, 0) = 0.0f;  // shadowed: NaN there is false-lit
    reference.at(1, 0) = 0.25f;
    // Lit at (2,0): NaN there is false-shadowed.
    ImageF t = reference;
    t.at(0, 0) = kNaN;
    VisibilityError e = compareVisibility(t, reference);
    EXPECT_EQ(e.all.wrongPixels, 1u);
    EXPECT_DOUBLE_EQ(e.all.mae, 1.0 / 3);
    EXPECT_DOUBLE_EQ(e.all.rmse, std::sqrt(1.0 / 3));
    EXPECT_EQ(e.all.maxAbs, 1.0);
    EXPECT_DOUBLE_EQ(e.all.falseLitFraction, 1.0 / 3);
    EXPECT_EQ(e.all.falseShadowedFraction, 0.0);
    t = reference;
    t.at(2, 0) = kNaN;
    e = compareVisibility(t, reference);
    EXPECT_EQ(e.all.falseLitFraction, 0.0);
    EXPECT_DOUBLE_EQ(e.all.falseShadowedFraction, 1.0 / 3);
    EXPECT_EQ(e.all.maxAbs, 1.0);
    // +-Inf is no usable value either: same rule (here: lit reference, false-shadowed).
    t.at(2, 0) = std::numeric_limits<float>::infinity();
    e = compareVisibility(t, reference);
    EXPECT_EQ(e.all.maxAbs, 1.0);
    EXPECT_DOUBLE_EQ(e.all.mae, 1.0 / 3);
    EXPECT_DOUBLE_EQ(e.all.falseShadowedFraction, 1.0 / 3);
    // A non-finite reference is a broken truth, unless it is excluded.
    ImageF badRef = reference;
    badRef.at(1, 0) = kNaN;
    EXPECT_THROW(compareVisibility(reference, badRef), std::invalid_argument);
    const PixelMask valid = {1, 0, 1};
    EXPECT_NO_THROW(compareVisibility(reference, badRef, &valid));
}

TEST(VisibilityError, MismatchedInputsThrowOneSentence) {
    const ImageF a(4, 4, 1), b(4, 3, 1), rgb(4, 4, 3);
    const std::string m = messageOf([&] { compareVisibility(a, b); });
    EXPECT_EQ(m,
              "compareVisibility: the technique image is 4x4x1 but the reference image is "
              "4x3x1.");
    EXPECT_THROW(compareVisibility(rgb, rgb), std::invalid_argument);
    EXPECT_THROW(compareVisibility(ImageF(), ImageF()), std::invalid_argument);
    const PixelMask shortMask(15, 1);
    EXPECT_THROW(compareVisibility(a, a, &shortMask), std::invalid_argument);
    EXPECT_THROW(edgeMask(rgb), std::invalid_argument);
}

TEST(VisibilityError, JsonHasStableKeys) {
    const VisibilityError e = compareVisibility(halfPlane(6, 2, 4), halfPlane(6, 2, 3));
    const nlohmann::json j = toJson(e);
    for (const char* subset : {"all", "edge", "interior"}) {
        ASSERT_TRUE(j.contains(subset)) << subset;
        EXPECT_EQ(j[subset].size(), 8u);
        for (const char* key : {"mae", "rmse", "max", "wrong_fraction", "false_lit_fraction",
                                "false_shadowed_fraction", "pixels", "wrong_pixels"})
            EXPECT_TRUE(j[subset].contains(key)) << subset << "." << key;
    }
    EXPECT_EQ(j.size(), 3u);
    EXPECT_EQ(j["all"]["pixels"].get<size_t>(), 12u);
    EXPECT_TRUE(j["all"]["pixels"].is_number_unsigned());
    EXPECT_EQ(j["all"]["wrong_pixels"].get<size_t>(), 2u);
    EXPECT_EQ(j["edge"]["wrong_pixels"].get<size_t>(), 2u);
    EXPECT_DOUBLE_EQ(j["all"]["false_lit_fraction"].get<double>(), 2.0 / 12);
    EXPECT_EQ(j["interior"]["max"].get<double>(), 0.0);
}

}  // namespace
}  // namespace shadowlab::metrics
