// msm.h against closed forms: the quantisation's round trip and 16-bit range, and Hamburger
// 4MSM on depth distributions whose lit fraction is known (one depth, two depths, a uniform
// spread), through the 16-bit quantisation the map stores.
#include "techniques/shadowmap/msm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace shadowlab::shadowmap {
namespace {

// The filtered quantised moments of depths zs with weights ws, each channel rounded to 16 bits
// (RGBA16_UNORM) as the map stores them, then dequantised.
glm::vec4 storedMoments(const std::vector<float>& zs, const std::vector<float>& ws) {
    glm::vec4 q(0.0f);
    for (size_t i = 0; i < zs.size(); ++i) q += ws[i] * msmQuantise(zs[i]);
    for (int c = 0; c < 4; ++c) q[c] = std::round(q[c] * 65535.0f) / 65535.0f;
    return msmDequantise(q);
}

constexpr float kAlpha = 6e-5f;  // the technique's default moment bias

// The round trip in fp32 loses at most 4.1e-6 (measured over these depths; the matrix's
// entries reach 82): bound 8e-6, about half of one 16-bit step (1.5e-5), so the stored
// precision, not the transform, limits the moments.
TEST(MsmTest, QuantisationRoundTripsAndStaysInRange) {
    float worst = 0.0f;
    for (int i = 0; i <= 1000; ++i) {
        const float z = float(i) / 1000.0f;
        const glm::vec4 q = msmQuantise(z);
        for (int c = 0; c < 4; ++c) {
            EXPECT_GE(q[c], 0.0f);
            EXPECT_LE(q[c], 1.0f);
        }
        const glm::vec4 b = msmDequantise(q);
        const glm::vec4 exact(z, z * z, z * z * z, z * z * z * z);
        for (int c = 0; c < 4; ++c) {
            EXPECT_NEAR(b[c], exact[c], 8e-6f) << "z " << z << " c " << c;
            worst = std::max(worst, std::abs(b[c] - exact[c]));
        }
    }
    std::printf("[ INFO     ] worst round-trip error %.3g\n", worst);
}

TEST(MsmTest, OneDepthLitInFrontShadowedBehind) {
    for (float z0 : {0.1f, 0.35f, 0.6f, 0.9f}) {
        const glm::vec4 b = storedMoments({z0}, {1.0f});
        std::printf("[ INFO     ] z0 %.2f: lit at z0 - 0.01 %.4f, at z0 + 0.02 %.4f\n", z0,
                    msmLit(b, z0 - 0.01f, kAlpha), msmLit(b, z0 + 0.02f, kAlpha));
        EXPECT_GT(msmLit(b, z0 - 0.01f, kAlpha), 0.99f) << z0;
        EXPECT_LT(msmLit(b, z0 + 0.02f, kAlpha), 0.05f) << z0;
    }
}

TEST(MsmTest, TwoDepthsGiveTheNearWeightBetweenThem) {
    // A filter region partly covered (weight w) by an occluder at 0.3 over a receiver plane at
    // 0.7: four moments determine a two-depth distribution, so just in front of the plane the
    // estimate is the exact 1 - w up to the bias and the 16 bits (measured within 3e-4).
    for (float w : {0.25f, 0.5f, 0.75f}) {
        const glm::vec4 b = storedMoments({0.3f, 0.7f}, {w, 1.0f - w});
        std::printf(
            "[ INFO     ] w %.2f: lit at 0.69 %.4f (exact %.2f), at 0.29 %.4f, at 0.75 %.4f\n", w,
            msmLit(b, 0.69f, kAlpha), 1.0f - w, msmLit(b, 0.29f, kAlpha), msmLit(b, 0.75f, kAlpha));
        EXPECT_NEAR(msmLit(b, 0.69f, kAlpha), 1.0f - w, 2e-3f) << w;
        EXPECT_GT(msmLit(b, 0.29f, kAlpha), 0.98f) << w;
        EXPECT_LT(msmLit(b, 0.75f, kAlpha), 0.05f) << w;
    }
}

TEST(MsmTest, LitFractionFallsWithDepthAcrossASpread) {
    // 64 depths spread uniformly over [0.4, 0.6]: the lit estimate never rises with depth and
    // brackets the true fraction in front (the 4-moment bounds are loose inside the spread).
    std::vector<float> zs, ws;
    for (int i = 0; i < 64; ++i) {
        zs.push_back(0.4f + 0.2f * (float(i) + 0.5f) / 64.0f);
        ws.push_back(1.0f / 64.0f);
    }
    const glm::vec4 b = storedMoments(zs, ws);
    float previous = 1.0f;
    for (int i = 0; i <= 40; ++i) {
        const float z = 0.35f + 0.3f * float(i) / 40.0f;
        const float lit = msmLit(b, z, kAlpha);
        EXPECT_LE(lit, previous + 1e-4f) << z;
        previous = lit;
    }
    std::printf("[ INFO     ] spread: lit at 0.38 %.4f, 0.5 %.4f, 0.65 %.4f\n",
                msmLit(b, 0.38f, kAlpha), msmLit(b, 0.5f, kAlpha), msmLit(b, 0.65f, kAlpha));
    EXPECT_GT(msmLit(b, 0.38f, kAlpha), 0.97f);
    EXPECT_LT(msmLit(b, 0.65f, kAlpha), 0.05f);
}

}  // namespace
}  // namespace shadowlab::shadowmap
