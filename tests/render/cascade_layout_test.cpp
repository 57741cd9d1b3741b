// The host side of cascaded shadow maps (framework/render/cascade_layout.h), no device: the
// split schemes, the scene-clamped depth range, the slice corners and the two host fits (the
// stable fit's texel grid stays fixed in the world, the tight fit's does not).

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "framework/render/cascade_layout.h"
#include "framework/render/frame_view.h"
#include "framework/scene/scene.h"
#include "framework/view/camera.h"
#include "framework/view/light.h"

namespace shadowlab::test {

namespace {

using render::CascadeFit;
using render::SplitScheme;

constexpr uint32_t kW = 320, kH = 180;

view::Light sunLight() {
    view::Light l;
    l.type = view::LightType::Directional;
    l.direction = glm::normalize(glm::vec3(-0.6f, -0.65f, -0.45f));
    return l;
}

// A camera at `position` looking along `forward` (normalised), up orthogonal in the plane of
// forward and world +Y.
view::Camera lookAlong(glm::dvec3 position, glm::vec3 forward, float nearPlane = 0.1f,
                       float farPlane = 100.0f) {
    view::Camera c;
    c.position = position;
    c.forward = glm::normalize(forward);
    const glm::vec3 right = glm::normalize(glm::cross(c.forward, glm::vec3(0.0f, 1.0f, 0.0f)));
    c.up = glm::cross(right, c.forward);
    c.nearPlane = nearPlane;
    c.farPlane = farPlane;
    return c;
}

scene::Bounds box(glm::vec3 lo, glm::vec3 hi) {
    scene::Bounds b;
    b.extend(lo);
    b.extend(hi);
    return b;
}

// A scene far larger than any slice below: the tight fit is never clipped to it.
const scene::Bounds kHugeScene = box({-500.0f, -5.0f, -500.0f}, {500.0f, 30.0f, 500.0f});

double fract(double v) {
    return v - std::floor(v);
}

// Difference of two fractional parts on the circle, in [-0.5, 0.5].
double fractDelta(double a, double b) {
    double d = fract(a) - fract(b);
    return d - std::round(d);
}

// The light-map texel coordinates (x, y) of a fixed world point: light clip x, y times
// resolution / 2 (whole texels from the map's edge plus resolution / 2).
glm::dvec2 texelOf(const view::LightSpace& ls, const view::Camera& camera, glm::dvec3 world,
                   uint32_t resolution) {
    const glm::vec3 rel = glm::vec3(world - camera.position);
    const glm::vec4 clip = ls.viewProj * glm::vec4(rel, 1.0f);
    return glm::dvec2(clip.x / clip.w, clip.y / clip.w) * (double(resolution) / 2.0);
}

double orthoWidth(const view::LightSpace& ls) {
    return 2.0 / double(ls.proj[0][0]);
}
double orthoHeight(const view::LightSpace& ls) {
    return -2.0 / double(ls.proj[1][1]);
}

void expectCoversCorners(const view::LightSpace& ls, const std::array<glm::vec3, 8>& corners,
                         const char* what) {
    for (size_t i = 0; i < corners.size(); ++i) {
        const glm::vec4 h = ls.viewProj * glm::vec4(corners[i], 1.0f);
        const float x = h.x / h.w, y = h.y / h.w;
        EXPECT_LE(std::abs(x), 1.0f + 1e-5f) << what << " corner " << i;
        EXPECT_LE(std::abs(y), 1.0f + 1e-5f) << what << " corner " << i;
    }
}

}  // namespace

// Every scheme gives count + 1 strictly increasing depths with the exact near and far ends.
TEST(CascadeLayout, SplitsHaveExactEndsAndIncrease) {
    for (SplitScheme s : {SplitScheme::Uniform, SplitScheme::Logarithmic, SplitScheme::Practical,
                          SplitScheme::Sdsm}) {
        for (int n = 1; n <= render::kMaxCascades; ++n) {
            for (auto [near, far] : {std::pair{0.1f, 100.0f}, std::pair{0.05f, 500.0f},
                                     std::pair{3.7f, 3.9f}, std::pair{1.0f, 1e5f}}) {
                const std::vector<float> d = render::splitDistances(s, n, near, far, 0.7f);
                ASSERT_EQ(d.size(), size_t(n) + 1);
                EXPECT_EQ(d.front(), near);
                EXPECT_EQ(d.back(), far);
                for (int i = 0; i < n; ++i)
                    EXPECT_LT(d[size_t(i)], d[size_t(i) + 1])
                        << "scheme " << int(s) << " n " << n << " i " << i;
            }
        }
    }
}

// Uniform steps are equal, logarithmic ratios are equal, and practical lies between them,
// equal to logarithmic at lambda 1 and to uniform at lambda 0 (SDSM on the host = practical).
TEST(CascadeLayout, SchemesFollowTheirFormulas) {
    const float near = 0.2f, far = 250.0f;
    for (int n = 1; n <= render::kMaxCascades; ++n) {
        const auto uni = render::splitDistances(SplitScheme::Uniform, n, near, far, 0.5f);
        const auto lg = render::splitDistances(SplitScheme::Logarithmic, n, near, far, 0.5f);
        const double step = (double(far) - near) / n;
        const double ratio = std::pow(double(far) / near, 1.0 / n);
        for (int i = 0; i <= n; ++i) {
            EXPECT_NEAR(uni[size_t(i)], near + step * i, 1e-5 * far) << "n " << n << " i " << i;
            EXPECT_NEAR(lg[size_t(i)], near * std::pow(ratio, i), 1e-5 * lg[size_t(i)]);
        }
        for (int i = 0; i < n; ++i) {
            EXPECT_NEAR(double(uni[size_t(i) + 1]) - uni[size_t(i)], step, 1e-5 * far);
            EXPECT_NEAR(double(lg[size_t(i) + 1]) / lg[size_t(i)], ratio, 1e-5 * ratio);
        }
        for (float lambda : {0.0f, 0.3f, 0.7f, 1.0f}) {
            const auto pr = render::splitDistances(SplitScheme::Practical, n, near, far, lambda);
            const auto sd = render::splitDistances(SplitScheme::Sdsm, n, near, far, lambda);
            EXPECT_EQ(pr, sd) << "host sdsm splits like practical";
            for (int i = 0; i <= n; ++i) {
                const float lo = lg[size_t(i)], hi = uni[size_t(i)];
                EXPECT_LE(lo, hi) << "log is never above uniform";
                EXPECT_GE(pr[size_t(i)], lo * (1.0f - 1e-6f)) << "lambda " << lambda;
                EXPECT_LE(pr[size_t(i)], hi * (1.0f + 1e-6f)) << "lambda " << lambda;
                const double expect = lambda * double(lo) + (1.0 - lambda) * double(hi);
                EXPECT_NEAR(pr[size_t(i)], expect, 1e-5 * hi);
            }
        }
        EXPECT_EQ(render::splitDistances(SplitScheme::Practical, n, near, far, 1.0f), lg);
        EXPECT_EQ(render::splitDistances(SplitScheme::Practical, n, near, far, 0.0f), uni);
    }
}

// Out-of-range counts, lambdas and depth ranges are refused.
TEST(CascadeLayout, InvalidSplitArgumentsThrow) {
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (SplitScheme s : {SplitScheme::Uniform, SplitScheme::Logarithmic, SplitScheme::Practical,
                          SplitScheme::Sdsm}) {
        EXPECT_THROW(render::splitDistances(s, 0, 0.1f, 100.0f, 0.5f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 9, 0.1f, 100.0f, 0.5f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, -1, 0.1f, 100.0f, 0.5f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 4, 0.1f, 100.0f, -0.1f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 4, 0.1f, 100.0f, 1.5f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 4, 0.1f, 100.0f, nan), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 4, 0.0f, 100.0f, 0.5f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 4, -1.0f, 100.0f, 0.5f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 4, 5.0f, 5.0f, 0.5f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 4, 5.0f, 2.0f, 0.5f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 4, 0.1f, inf, 0.5f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 4, nan, 100.0f, 0.5f), std::invalid_argument);
        EXPECT_THROW(render::splitDistances(s, 4, 0.1f, nan, 0.5f), std::invalid_argument);
        EXPECT_NO_THROW(render::splitDistances(s, 1, 0.1f, 100.0f, 0.0f));
        EXPECT_NO_THROW(render::splitDistances(s, 8, 0.1f, 100.0f, 1.0f));
    }
}

// The depth range the host splits lies within the camera's planes and within the view depths
// the scene's corners reach (with the scene far from the world origin: sceneOffset is used);
// a scene behind the camera keeps the camera's range.
TEST(CascadeLayout, SceneDepthRangeStaysInsideCameraAndScene) {
    const glm::dvec3 origin(1000.0, 0.0, -2000.0);
    const scene::Bounds local = box({-20.0f, 0.0f, -20.0f}, {20.0f, 10.0f, 20.0f});
    struct Case {
        view::Camera camera;
        const char* what;
    };
    const std::vector<Case> cases = {
        {lookAlong(origin + glm::dvec3(40, 25, 40), {-1.0f, -0.8f, -1.0f}, 0.1f, 200.0f),
         "outside, whole scene in range"},
        {lookAlong(origin + glm::dvec3(40, 25, 40), {-1.0f, -0.8f, -1.0f}, 0.1f, 45.0f),
         "far plane cuts the scene"},
        {lookAlong(origin + glm::dvec3(40, 25, 40), {-1.0f, -0.8f, -1.0f}, 50.0f, 200.0f),
         "near plane cuts the scene"},
        {lookAlong(origin + glm::dvec3(6, 5, 9), {-6.0f, -5.0f, -9.0f}, 0.05f, 300.0f),
         "inside the scene"},
    };
    for (const Case& c : cases) {
        const render::FrameView v = render::FrameView::make(c.camera, sunLight(), origin, kW, kH);
        const glm::vec2 r = render::sceneDepthRange(v, local);
        double lo = 1e30, hi = -1e30;
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 p = origin + glm::dvec3((i & 1) ? local.max.x : local.min.x,
                                                     (i & 2) ? local.max.y : local.min.y,
                                                     (i & 4) ? local.max.z : local.min.z);
            const double d = glm::dot(p - c.camera.position, glm::dvec3(c.camera.forward));
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
        std::printf("[ INFO     ] %s: range %.4f..%.4f, camera %.2f..%.2f, scene %.4f..%.4f\n",
                    c.what, r.x, r.y, c.camera.nearPlane, c.camera.farPlane, lo, hi);
        EXPECT_GT(r.x, 0.0f) << c.what;
        EXPECT_LT(r.x, r.y) << c.what;
        EXPECT_GE(r.x, c.camera.nearPlane) << c.what;
        EXPECT_LE(r.y, c.camera.farPlane) << c.what;
        EXPECT_GE(r.x, lo - 1e-3) << c.what;
        EXPECT_LE(r.y, hi + 1e-3) << c.what;
        // Tight where the planes do not cut: the range is the scene's (or the plane's).
        EXPECT_NEAR(r.x, std::max(lo, double(c.camera.nearPlane)), 1e-3) << c.what;
        EXPECT_NEAR(r.y, std::min(hi, double(c.camera.farPlane)), 1e-3) << c.what;
    }
    // Behind the camera: nothing to clamp to, the camera's own range.
    view::Camera away = lookAlong(origin + glm::dvec3(60, 5, 60), {1.0f, 0.0f, 1.0f}, 0.1f, 90.0f);
    const glm::vec2 r =
        render::sceneDepthRange(render::FrameView::make(away, sunLight(), origin, kW, kH), local);
    EXPECT_EQ(r.x, 0.1f);
    EXPECT_EQ(r.y, 90.0f);
}

// The slice corners at depth d lie on the frustum's corner rays: they project to NDC (+-1, +-1)
// (bit 0 of the index = +x, bit 1 = +y) and have view depth d.
TEST(CascadeLayout, SliceCornersAreOnTheFrustumEdgesAtTheirDepths) {
    for (glm::vec3 forward : {glm::vec3(-0.3f, -0.4f, -1.0f), glm::vec3(1.0f, -0.2f, 0.1f),
                              glm::vec3(0.0f, -0.9f, 0.3f)}) {
        const view::Camera cam = lookAlong({3.0, 4.0, 12.0}, forward, 0.1f, 300.0f);
        const render::FrameView v = render::FrameView::make(cam, sunLight(), {}, kW, kH);
        for (auto [d0, d1] :
             {std::pair{0.1f, 2.0f}, std::pair{7.5f, 42.0f}, std::pair{100.0f, 300.0f}}) {
            const std::array<glm::vec3, 8> c = render::sliceCorners(v, d0, d1);
            for (int i = 0; i < 8; ++i) {
                const float d = i < 4 ? d0 : d1;
                const glm::vec4 h = v.viewProj * glm::vec4(c[size_t(i)], 1.0f);
                EXPECT_NEAR(h.x / h.w, (i & 1) ? 1.0f : -1.0f, 1e-4f) << "corner " << i;
                EXPECT_NEAR(h.y / h.w, (i & 2) ? 1.0f : -1.0f, 1e-4f) << "corner " << i;
                EXPECT_NEAR(glm::dot(c[size_t(i)], cam.forward), d, 1e-5f * d) << "corner " << i;
            }
        }
    }
}

// Stable fit: the map's extent depends on neither the camera's yaw nor its position, and
// under sub-texel translations a fixed world point keeps its fractional texel coordinate (the
// grid is fixed in the world); the tight fit's grid moves with the camera. Both cover the slice.
TEST(CascadeLayout, StableFitKeepsExtentAndTexelGridTightDoesNot) {
    const uint32_t res = 1024;
    const float d0 = 1.0f, d1 = 12.0f;
    const glm::dvec3 start(3.0, 4.0, 12.0);
    const glm::vec3 baseForward(-0.3f, -0.4f, -1.0f);

    // Rotation only (yaw about world +Y).
    double refWidth = 0.0, refHeight = 0.0;
    for (float yaw : {0.0f, 0.4f, 1.1f, 2.3f, -0.7f, 3.0f}) {
        const float c = std::cos(yaw), s = std::sin(yaw);
        const glm::vec3 f(c * baseForward.x + s * baseForward.z, baseForward.y,
                          -s * baseForward.x + c * baseForward.z);
        const view::Camera cam = lookAlong(start, f);
        const render::FrameView v = render::FrameView::make(cam, sunLight(), {}, kW, kH);
        const auto corners = render::sliceCorners(v, d0, d1);
        const view::LightSpace ls =
            render::fitCascade(CascadeFit::Stable, v, corners, kHugeScene, res);
        if (refWidth == 0.0) {
            refWidth = orthoWidth(ls);
            refHeight = orthoHeight(ls);
            std::printf("[ INFO     ] stable extent %.6f x %.6f (texel %.6f)\n", refWidth,
                        refHeight, refWidth / res);
        }
        EXPECT_NEAR(orthoWidth(ls), refWidth, 1e-5 * refWidth) << "yaw " << yaw;
        EXPECT_NEAR(orthoHeight(ls), refHeight, 1e-5 * refHeight) << "yaw " << yaw;
        EXPECT_NEAR(refWidth, refHeight, 1e-5 * refWidth) << "square";
        expectCoversCorners(ls, corners, "stable, rotated");
        expectCoversCorners(render::fitCascade(CascadeFit::Tight, v, corners, kHugeScene, res),
                            corners, "tight, rotated");
    }

    // Translation by fractions of a texel (and a few whole texels), in every direction.
    const double texel = refWidth / res;
    const view::Camera cam0 = lookAlong(start, baseForward);
    const render::FrameView v0 = render::FrameView::make(cam0, sunLight(), {}, kW, kH);
    const auto corners0 = render::sliceCorners(v0, d0, d1);
    const view::LightSpace stable0 =
        render::fitCascade(CascadeFit::Stable, v0, corners0, kHugeScene, res);
    const view::LightSpace tight0 =
        render::fitCascade(CascadeFit::Tight, v0, corners0, kHugeScene, res);
    // Fixed world points inside the slice (its centre and two corners pulled inwards).
    std::vector<glm::dvec3> points;
    glm::vec3 centre(0.0f);
    for (const glm::vec3& c : corners0) centre += c / 8.0f;
    points.push_back(start + glm::dvec3(centre));
    points.push_back(start + glm::dvec3(glm::mix(centre, corners0[0], 0.8f)));
    points.push_back(start + glm::dvec3(glm::mix(centre, corners0[7], 0.8f)));

    double maxStableDrift = 0.0, maxTightDrift = 0.0;
    const glm::dvec3 dir = glm::normalize(glm::dvec3(0.37, 0.11, -0.23));
    for (double k : {0.13, 0.29, 0.5, 0.71, 0.93, 1.37, 3.61, 17.2}) {
        const view::Camera cam = lookAlong(start + dir * (k * texel), baseForward);
        const render::FrameView v = render::FrameView::make(cam, sunLight(), {}, kW, kH);
        const auto corners = render::sliceCorners(v, d0, d1);
        const view::LightSpace stable =
            render::fitCascade(CascadeFit::Stable, v, corners, kHugeScene, res);
        const view::LightSpace tight =
            render::fitCascade(CascadeFit::Tight, v, corners, kHugeScene, res);
        EXPECT_NEAR(orthoWidth(stable), refWidth, 1e-5 * refWidth) << "step " << k;
        EXPECT_NEAR(orthoHeight(stable), refHeight, 1e-5 * refHeight) << "step " << k;
        expectCoversCorners(stable, corners, "stable, translated");
        expectCoversCorners(tight, corners, "tight, translated");
        double tightDrift = 0.0;
        for (const glm::dvec3& p : points) {
            const glm::dvec2 s0 = texelOf(stable0, cam0, p, res), s = texelOf(stable, cam, p, res);
            const glm::dvec2 t0 = texelOf(tight0, cam0, p, res), t = texelOf(tight, cam, p, res);
            for (int a = 0; a < 2; ++a) {
                const double ds = std::abs(fractDelta(s[a], s0[a]));
                maxStableDrift = std::max(maxStableDrift, ds);
                EXPECT_LT(ds, 1e-3) << "stable, step " << k << " texels, axis " << a;
                tightDrift = std::max(tightDrift, std::abs(fractDelta(t[a], t0[a])));
            }
        }
        maxTightDrift = std::max(maxTightDrift, tightDrift);
        // A step of a non-integer number of texels moves the tight grid by a visible fraction.
        EXPECT_GT(tightDrift, 0.05) << "tight, step " << k << " texels";
    }
    std::printf(
        "[ INFO     ] fractional texel drift of fixed world points: stable %.2e, tight "
        "%.3f\n",
        maxStableDrift, maxTightDrift);
}

}  // namespace shadowlab::test
