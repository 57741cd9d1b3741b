// The reference's alpha test (Embree filter functions applying framework/shadow/alpha.h) against
// closed forms: a card with a checkerboard alpha over a ground plane. Its shadow has holes exactly
// where the checkerboard is transparent, primary rays pass through the same holes, and the wrap
// modes extend the pattern as glTF defines them.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "framework/scene/alpha_surface.h"
#include "tests/reference/reference_scenes.h"

namespace shadowlab::test {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kDeg = float(kPi / 180.0);
constexpr int kSquares = kCheckerSquares;
constexpr double kCardHeight = kCheckerCardHeight;

// Closed form of the pattern at a texture coordinate: +1 opaque, -1 transparent, 0 within
// `margin` (texture units) of a square's boundary, where rounding may decide either way.
int checkerAt(glm::dvec2 uv, scene::AlphaWrap wrap, double margin) {
    auto wrapped = [&](double u) {
        if (wrap == scene::AlphaWrap::Clamp) return std::clamp(u, 0.0, 1.0);
        if (wrap == scene::AlphaWrap::Mirror) {
            const double m = u - 2.0 * std::floor(u / 2.0);
            return m <= 1.0 ? m : 2.0 - m;
        }
        return u - std::floor(u);
    };
    int parity = 0;
    for (double raw : {uv.x, uv.y}) {
        const double u = wrapped(raw);
        // The squares' boundaries, in texture units: multiples of 1 / kSquares of the coordinate
        // as given (repeat and mirror: every period's too), or of the clamped one, whose ends
        // are no boundary.
        const double lines = (wrap == scene::AlphaWrap::Clamp ? u : raw) * kSquares;
        const bool clampedEnd =
            wrap == scene::AlphaWrap::Clamp && (lines <= 0.0 || lines >= kSquares);
        if (!clampedEnd && std::abs(lines - std::round(lines)) / kSquares < margin) return 0;
        parity += std::min(int(std::floor(u * kSquares)), kSquares - 1);
    }
    return parity % 2 == 0 ? 1 : -1;
}

struct Mismatches {
    size_t wrong = 0, opaqueCells = 0, holeCells = 0;
};

// Samples on the ground under the sun: shadowed exactly where the card point the light ray
// passes is opaque.
Mismatches checkShadow(scene::AlphaWrap wrap, double uvScale, double uvOffset, float theta,
                       float phi) {
    scene::Scene s = checkerCardScene(wrap, uvScale, uvOffset);
    reference::EmbreeScene es(s);
    EXPECT_EQ(es.alphaTestedMeshes(), 1u);
    const double cell = 0.01, x0 = -1.5, z0 = -1.5;
    const uint32_t n = 300;
    const glm::dvec3 camera(0.3, 4.0, 5.0);
    reference::HostGBuffer g = planeGrid(camera, x0, z0, 0.0, n, n, cell);
    const view::Light sun = sunFrom(theta, phi);
    reference::SameSamplesResult r =
        reference::traceSameSamples(es, g, lookAtView(s, camera, {0, 0, 0}, sun, n, n), 1);
    const glm::dvec2 offset =
        -std::tan(double(theta)) * kCardHeight * glm::dvec2(std::cos(phi), std::sin(phi));
    Mismatches m;
    for (uint32_t j = 0; j < n; ++j) {
        for (uint32_t i = 0; i < n; ++i) {
            const glm::dvec2 q = glm::dvec2(x0 + (i + 0.5) * cell, z0 + (j + 0.5) * cell) - offset;
            const double inside = 0.5 - std::max(std::abs(q.x), std::abs(q.y));
            if (std::abs(inside) < 1e-3) continue;  // the card's outline: analytic_test's margin
            const bool shadowed = r.visibility.at(i, j) == 0.0f;
            if (inside < 0) {
                m.wrong += shadowed;
                continue;
            }
            const glm::dvec2 uv = uvScale * (q + 0.5) + uvOffset;
            const int c = checkerAt(uv, wrap, 1e-3 * uvScale);
            if (c == 0) continue;
            (c > 0 ? m.opaqueCells : m.holeCells) += 1;
            m.wrong += shadowed != (c > 0);
        }
    }
    return m;
}

}  // namespace

TEST(ReferenceAlpha, CheckerCardShadowHasHolesWhereTheAlphaIsBelowTheCutoff) {
    for (float theta : {0.0f, 35.0f})
        for (float phi : {0.0f, 120.0f}) {
            const Mismatches m =
                checkShadow(scene::AlphaWrap::Repeat, 1.0, 0.0, theta * kDeg, phi * kDeg);
            EXPECT_EQ(m.wrong, 0u) << theta << " " << phi;
            // Half the card's 10^4 samples are holes (less the margin's few hundred).
            EXPECT_GT(m.holeCells, 4500u);
            EXPECT_GT(m.opaqueCells, 4500u);
        }
}

TEST(ReferenceAlpha, WrapModesExtendThePatternAsGltfDefinesThem) {
    for (scene::AlphaWrap wrap :
         {scene::AlphaWrap::Repeat, scene::AlphaWrap::Clamp, scene::AlphaWrap::Mirror}) {
        // uv from -0.75 to 1.75: every mode reaches outside [0, 1] on both sides.
        const Mismatches m = checkShadow(wrap, 2.5, -0.75, 20.0f * kDeg, 30.0f * kDeg);
        EXPECT_EQ(m.wrong, 0u) << int(wrap);
        EXPECT_GT(m.holeCells, 2500u) << int(wrap);
        EXPECT_GT(m.opaqueCells, 2500u) << int(wrap);
    }
}

// Primary rays from above the card pass through the holes to the ground and stop on the opaque
// squares.
TEST(ReferenceAlpha, PrimaryRaysPassThroughTheHoles) {
    scene::Scene s = checkerCardScene(scene::AlphaWrap::Repeat);
    reference::EmbreeScene es(s);
    const uint32_t n = 200;
    const glm::dvec3 eye(0.5, 5.0, 2.0);
    const render::FrameView view = lookAtView(s, eye, {0, 0, 0}, sunFrom(0.0f, 0.0f), n, n);
    size_t holes = 0, opaque = 0, wrong = 0;
    for (uint32_t y = 0; y < n; ++y) {
        for (uint32_t x = 0; x < n; ++x) {
            const auto hit = primaryHit(es, view, glm::vec2(x + 0.5f, y + 0.5f));
            ASSERT_TRUE(hit.has_value());
            // Camera-relative hit to world; where the ray crosses the card's plane.
            const glm::dvec3 p = glm::dvec3(hit->position) + eye;
            const glm::dvec3 dir = glm::normalize(glm::dvec3(hit->position));
            const glm::dvec3 atCard = eye + dir * ((kCardHeight - eye.y) / dir.y);
            if (std::max(std::abs(atCard.x), std::abs(atCard.z)) > 0.499) continue;
            const int c = checkerAt(glm::dvec2(atCard.x + 0.5, atCard.z + 0.5),
                                    scene::AlphaWrap::Repeat, 1e-3);
            if (c == 0) continue;
            (c > 0 ? opaque : holes) += 1;
            const bool onCard = std::abs(p.y - kCardHeight) < 1e-3;
            wrong += onCard != (c > 0);
        }
    }
    EXPECT_EQ(wrong, 0u);
    EXPECT_GT(holes, 800u);  // measured 934 and 940 of the 40000 pixels
    EXPECT_GT(opaque, 800u);
}

// alpha.h's rule on the host, against values worked by hand.
TEST(ReferenceAlpha, BilinearLookupAndWrapping) {
    scene::AlphaTexture t;
    t.width = 2;
    t.height = 1;
    t.alpha = {0, 255};
    using scene::AlphaWrap;
    // Texel centres at u = 0.25 and 0.75: halfway between them alpha is 0.5.
    EXPECT_FLOAT_EQ(scene::textureAlpha(t, {0.5f, 0.5f}, AlphaWrap::Clamp, AlphaWrap::Clamp), 0.5f);
    EXPECT_FLOAT_EQ(scene::textureAlpha(t, {0.25f, 0.5f}, AlphaWrap::Clamp, AlphaWrap::Clamp),
                    0.0f);
    EXPECT_FLOAT_EQ(scene::textureAlpha(t, {0.0f, 0.5f}, AlphaWrap::Clamp, AlphaWrap::Clamp), 0.0f);
    // Repeat: u = 0 lies halfway between texel 1 (wrapped from -1) and texel 0.
    EXPECT_FLOAT_EQ(scene::textureAlpha(t, {0.0f, 0.5f}, AlphaWrap::Repeat, AlphaWrap::Repeat),
                    0.5f);
    // Mirror: u = -0.25 is u = 0.25 mirrored.
    EXPECT_FLOAT_EQ(scene::textureAlpha(t, {-0.25f, 0.5f}, AlphaWrap::Mirror, AlphaWrap::Mirror),
                    0.0f);
    EXPECT_FLOAT_EQ(scene::textureAlpha(t, {1.25f, 0.5f}, AlphaWrap::Mirror, AlphaWrap::Mirror),
                    1.0f);
    EXPECT_FLOAT_EQ(scene::textureAlpha(t, {-0.75f, 0.5f}, AlphaWrap::Repeat, AlphaWrap::Repeat),
                    0.0f);
}

}  // namespace shadowlab::test
