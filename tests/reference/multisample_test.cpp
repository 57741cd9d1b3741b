// 32 spp same-samples masks and the truth mode, on CPU-built G-buffers (no GPU): per-sample
// correctness against the closed form, mask/visibility consistency, umbra and lit pixels, and
// truth N = 1 against same samples built from Embree's own primary hits.

#include <bit>
#include <cmath>

#include <gtest/gtest.h>

#include "framework/shadow/sampling.h"
#include "tests/reference/reference_scenes.h"

namespace shadowlab::test {

namespace {

constexpr float kDeg = 3.14159265f / 180.0f;

// A camera looking down at the ground (y = 0) under a unit square at height 1; the G-buffer
// is the exact ray-plane intersection at each pixel centre.
struct DownView {
    scene::Scene scene;
    render::FrameView view;
    reference::HostGBuffer gbuffer;
};

DownView downView(const view::Light& light, uint32_t w, uint32_t h) {
    DownView d;
    d.scene = emptyScene("square-over-plane");
    addMesh(d.scene, groundMesh(10.0f));
    scene::Mesh sq;
    addQuad(sq, {-0.5f, 1, -0.5f}, {-0.5f, 1, 0.5f}, {0.5f, 1, 0.5f}, {0.5f, 1, -0.5f});
    addMesh(d.scene, std::move(sq));
    const glm::dvec3 eye(0.2, 5.0, 0.9);
    d.view = lookAtView(d.scene, eye, {-0.3, 0.0, 0.0}, light, w, h);
    glm::mat4 inv = glm::inverse(d.view.viewProj);
    d.gbuffer.width = w;
    d.gbuffer.height = h;
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            glm::vec3 dir =
                shadow::pixelCornerDirection(inv, glm::vec2(x + 0.5f, y + 0.5f), glm::vec2(w, h));
            double t = -eye.y / double(dir.y);  // the plane y = 0, camera-relative y = -eye.y
            glm::vec3 p = glm::vec3(glm::dvec3(dir) * t);
            d.gbuffer.position.push_back(glm::vec4(p, glm::dot(p, d.view.camera.forward)));
            d.gbuffer.geoNormal.push_back({0, 1, 0});
        }
    }
    return d;
}

}  // namespace

TEST(ReferenceMultisample, MasksMatchTheClosedFormSampleBySample) {
    const float theta = 30.0f * kDeg, phi = 20.0f * kDeg;
    DownView d = downView(sunFrom(theta, phi), 64, 48);
    reference::EmbreeScene es(d.scene);
    auto r = reference::traceSameSamples(es, d.gbuffer, d.view, 32);
    ASSERT_EQ(r.masks.size(), size_t(64 * 48));
    const glm::dvec2 offset = -std::tan(double(theta)) * glm::dvec2(std::cos(phi), std::sin(phi));
    const glm::dvec2 eyeXZ(d.view.camera.position.x, d.view.camera.position.z);
    glm::mat4 inv = glm::inverse(d.view.viewProj);
    const glm::vec2 size(64, 48);
    size_t umbra = 0, lit = 0, partial = 0, wrongBits = 0;
    for (uint32_t y = 0; y < 48; ++y) {
        for (uint32_t x = 0; x < 64; ++x) {
            size_t i = size_t(y) * 64 + x;
            uint32_t m = r.masks[i];
            ASSERT_EQ(r.visibility.at(x, y), 1.0f - float(std::popcount(m)) / 32.0f)
                << x << "," << y;
            glm::vec3 p(d.gbuffer.position[i]), o, u, v;
            glm::vec2 px(x, y);
            shadow::pixelFootprint(p, {0, 1, 0}, shadow::pixelCornerDirection(inv, px, size),
                                   shadow::pixelCornerDirection(inv, px + glm::vec2(1, 0), size),
                                   shadow::pixelCornerDirection(inv, px + glm::vec2(0, 1), size), o,
                                   u, v);
            uint32_t expected = 0, ambiguous = 0;
            for (int k = 0; k < 32; ++k) {
                glm::vec3 q = shadow::footprintSample(o, u, v, k);
                glm::dvec2 w = glm::dvec2(q.x, q.z) + eyeXZ - offset;
                double inside = 0.5 - std::max(std::abs(w.x), std::abs(w.y));
                if (inside > 0) expected |= 1u << k;
                if (std::abs(inside) < 1e-3) ambiguous |= 1u << k;
            }
            wrongBits += std::popcount((m ^ expected) & ~ambiguous);
            if (m == 0xFFFFFFFFu)
                ++umbra;
            else if (m == 0u)
                ++lit;
            else
                ++partial;
            if (expected == 0xFFFFFFFFu && !ambiguous) {
                EXPECT_EQ(m, 0xFFFFFFFFu) << x << "," << y;
            }
            if (expected == 0u && !ambiguous) {
                EXPECT_EQ(m, 0u) << x << "," << y;
            }
        }
    }
    EXPECT_EQ(wrongBits, 0u);
    EXPECT_GT(umbra, 20u) << "the view should contain a solid umbra";
    EXPECT_GT(lit, 1000u);
    EXPECT_GT(partial, 20u) << "the shadow's edges should give partial masks";
}

TEST(ReferenceMultisample, CentreSampleOfOneSppAgreesWithMostMasks) {
    // 1 spp shades the footprint centre; 32 spp must agree wherever the mask is uniform.
    DownView d = downView(sunFrom(45.0f * kDeg, 200.0f * kDeg), 48, 32);
    reference::EmbreeScene es(d.scene);
    auto one = reference::traceSameSamples(es, d.gbuffer, d.view, 1);
    auto many = reference::traceSameSamples(es, d.gbuffer, d.view, 32);
    EXPECT_TRUE(one.masks.empty());
    size_t uniform = 0;
    for (uint32_t y = 0; y < 32; ++y) {
        for (uint32_t x = 0; x < 48; ++x) {
            float v = many.visibility.at(x, y);
            if (v != 0.0f && v != 1.0f) continue;
            ++uniform;
            EXPECT_EQ(one.visibility.at(x, y), v) << x << "," << y;
        }
    }
    EXPECT_GT(uniform, 48u * 32u / 2);
}

TEST(ReferenceTruth, OneRayEqualsSameSamplesOnItsOwnPrimaryHits) {
    scene::Scene s = emptyScene("boxes");
    addMesh(s, groundMesh(10.0f));
    scene::Mesh boxes;
    addBox(boxes, {-1, 0, -1}, {0, 1.5f, 0});
    addBox(boxes, {0.8f, 0.3f, 0.2f}, {1.6f, 0.9f, 1.1f});  // floating: a detached shadow
    addMesh(s, std::move(boxes));
    reference::EmbreeScene es(s);
    for (int light = 0; light < 2; ++light) {
        view::Light l = sunFrom(35.0f * kDeg, 240.0f * kDeg);  // shadows towards the camera
        if (light == 1) {
            l.type = view::LightType::Spot;
            l.position = {2.0, 4.0, 3.0};
            l.direction = glm::normalize(glm::vec3(-2.0f, -4.0f, -3.0f));
            l.coneAngle = 0.5f;
        }
        render::FrameView view = lookAtView(s, {3.0, 4.0, 6.0}, {0.0, 0.3, 0.0}, l, 80, 60);
        reference::HostGBuffer g;
        g.width = 80;
        g.height = 60;
        for (uint32_t y = 0; y < 60; ++y) {
            for (uint32_t x = 0; x < 80; ++x) {
                auto hit = primaryHit(es, view, glm::vec2(x + 0.5f, y + 0.5f));
                g.position.push_back(hit ? glm::vec4(hit->position, 1.0f) : glm::vec4(0.0f));
                g.geoNormal.push_back(hit ? hit->normal : glm::vec3(0.0f));
            }
        }
        metrics::ImageF truth = reference::traceTruth(es, view, 1);
        auto same = reference::traceSameSamples(es, g, view, 1);
        EXPECT_EQ(truth.data, same.visibility.data) << "light " << light;
        size_t shadowed = 0;
        for (float v : truth.data) shadowed += v == 0.0f;
        EXPECT_GT(shadowed, 200u) << "light " << light;
        EXPECT_LT(shadowed, 80u * 60u - 200u) << "light " << light;
    }
}

TEST(ReferenceTruth, SupersamplingIsDeterministicStratifiedAndConsistent) {
    for (int n : {1, 2, 5, 16, 256}) {
        for (int i = 0; i < n; ++i) {
            glm::vec2 o = reference::truthSampleOffset(i, n);
            ASSERT_GT(o.x, 0.0f);
            ASSERT_LT(o.x, 1.0f);
            ASSERT_GT(o.y, 0.0f);
            ASSERT_LT(o.y, 1.0f);
            ASSERT_EQ(int(o.x * n), i) << "one sample per column stratum";
        }
    }
    EXPECT_EQ(reference::truthSampleOffset(0, 1), glm::vec2(0.5f, 0.5f));

    DownView d = downView(sunFrom(30.0f * kDeg, 20.0f * kDeg), 48, 32);
    reference::EmbreeScene es(d.scene);
    metrics::ImageF one = reference::traceTruth(es, d.view, 1);
    metrics::ImageF a = reference::traceTruth(es, d.view, 16, {1, false});
    metrics::ImageF b = reference::traceTruth(es, d.view, 16, {2, false});
    EXPECT_EQ(a.data, b.data) << "the result must not depend on the thread count";
    double sumOne = 0, sumMany = 0;
    size_t fractional = 0;
    for (size_t i = 0; i < a.data.size(); ++i) {
        float v = a.data[i];
        ASSERT_EQ(v * 16.0f, std::round(v * 16.0f)) << "a multiple of 1/16";
        fractional += v != 0.0f && v != 1.0f;
        sumOne += one.data[i];
        sumMany += v;
    }
    EXPECT_GT(fractional, 10u) << "edge pixels are partially lit";
    // The shadowed area barely depends on the sampling: within the edge pixels' share.
    EXPECT_NEAR(sumOne, sumMany, double(fractional));
}

}  // namespace shadowlab::test
