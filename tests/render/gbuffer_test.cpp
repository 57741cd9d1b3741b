// The G-buffer against a CPU ray caster: a plane and a box at known positions, the same
// camera matrices, one ray through each pixel centre; its error off the surface against the
// self-shadow epsilon that must cover it. And the shading of that G-buffer against its
// formula, for a sun and a spot light.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/packing.hpp>

#include "framework/gpu/frame_submitter.h"
#include "framework/graph/executor.h"
#include "framework/render/gbuffer_pass.h"
#include "framework/render/readback.h"
#include "framework/render/shade_pass.h"
#include "framework/shadow/sampling.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/render/test_scenes.h"

namespace shadowlab::test {

namespace {

struct Hit {
    float t;
    glm::vec3 normal;  // geometric, facing the ray origin
};

// Moller-Trumbore in double so the CPU side is the more precise one.
std::optional<Hit> castRay(const scene::Scene& s, const glm::dvec3& origin, const glm::dvec3& dir) {
    std::optional<Hit> best;
    for (const auto& m : s.meshes) {
        for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
            glm::dvec3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]],
                       c = m.positions[m.indices[i + 2]];
            glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(dir, e2);
            double det = glm::dot(e1, p);
            if (std::abs(det) < 1e-12) continue;
            glm::dvec3 tv = origin - a;
            double u = glm::dot(tv, p) / det;
            if (u < 0 || u > 1) continue;
            glm::dvec3 q = glm::cross(tv, e1);
            double v = glm::dot(dir, q) / det;
            if (v < 0 || u + v > 1) continue;
            double t = glm::dot(e2, q) / det;
            if (t <= 0 || (best && t >= best->t)) continue;
            glm::dvec3 n = glm::normalize(glm::cross(e1, e2));
            if (glm::dot(n, dir) > 0) n = -n;
            best = Hit{float(t), glm::vec3(n)};
        }
    }
    return best;
}

// shade.comp's model in double: the hemisphere ambient (its sky and ground radiance of channel
// `channel`, blended by the normal's up component) plus Lambert towards the light (inside a
// spot's cone) times visibility and radiance / pi, Reinhard, sRGB, as the 8-bit value stored.
int expectedLit(double albedo, double normalY, int channel, double lambert, double visibility,
                double radiance) {
    constexpr double kSky[3] = {0.15, 0.18, 0.23}, kGround[3] = {0.06, 0.05, 0.04};
    const double up = 0.5 + 0.5 * std::clamp(normalY, -1.0, 1.0);
    const double ambient = kGround[channel] + (kSky[channel] - kGround[channel]) * up;
    double c = albedo * (ambient + radiance * lambert * visibility / glm::pi<double>());
    c = c / (1.0 + c);
    c = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return int(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

}  // namespace

using GBufferTest = GpuTest;

TEST_F(GBufferTest, MatchesCpuRayCastOfPlaneAndBox) {
    scene::Scene s = planeAndBox();
    const uint32_t w = 96, h = 64;
    view::Camera cam;
    cam.position = {1.5, 3.0, 6.0};
    cam.forward = glm::normalize(glm::vec3(-1.5f, -2.5f, -6.0f));
    cam.up = {0.0f, 1.0f, 0.0f};
    cam.fovY = 0.9f;
    cam.nearPlane = 0.1f;
    cam.farPlane = 100.0f;
    render::FrameView view = render::FrameView::make(cam, view::Light{}, s.origin, w, h);

    render::GpuScene gpuScene(device(), s);
    render::GBufferPass pass(device());
    graph::GraphExecutor exec(device());
    gpu::Buffer pos = render::makeReadbackBuffer(device(), {w, h, 1, render::kPositionFormat});
    gpu::Buffer nrm = render::makeReadbackBuffer(device(), {w, h, 1, render::kNormalFormat});
    gpu::Buffer geo = render::makeReadbackBuffer(device(), {w, h, 1, render::kNormalFormat});
    gpu::Buffer dep = render::makeReadbackBuffer(device(), {w, h, 1, render::kDepthFormat});
    {
        graph::RenderGraph g;
        auto buffers = render::importScene(g, gpuScene);
        render::GBuffer gb = pass.add(g, gpuScene, buffers, view);
        render::addImageReadback(g, gb.position, pos);
        render::addImageReadback(g, gb.normal, nrm);
        render::addImageReadback(g, gb.geoNormal, geo);
        render::addImageReadback(g, gb.depth, dep);
        gpu::FrameSubmitter frames(device(), 1);
        exec.record(g, frames.begin());
        frames.submit();
        frames.waitIdle();
    }
    const auto* P = static_cast<const float*>(pos.mapped());
    const auto* N = static_cast<const uint16_t*>(nrm.mapped());
    const auto* G = static_cast<const uint16_t*>(geo.mapped());
    const auto* D = static_cast<const float*>(dep.mapped());

    glm::mat4 inv = glm::inverse(view.viewProj);
    size_t compared = 0, coverageMismatch = 0;
    double worstOffSurface = 0.0;  // distance from the surface over the distance from the camera
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            size_t i = size_t(y) * w + x;
            glm::vec2 ndc((x + 0.5f) / w * 2.0f - 1.0f, (y + 0.5f) / h * 2.0f - 1.0f);
            glm::vec4 farPt = inv * glm::vec4(ndc, 1.0f, 1.0f);
            glm::dvec3 dir = glm::normalize(glm::dvec3(farPt) / double(farPt.w));
            // Camera-relative: the ray starts at the camera, the scene is offset by sceneOffset.
            glm::dvec3 origin = -glm::dvec3(view.sceneOffset);
            auto hit = castRay(s, origin, dir);
            bool gpuCovered = P[i * 4 + 3] > 0.0f;
            if (bool(hit) != gpuCovered) {
                ++coverageMismatch;  // only on silhouettes, where the pixel centre grazes an edge
                continue;
            }
            if (!hit) {
                EXPECT_EQ(D[i], 1.0f) << "cleared depth at " << x << "," << y;
                continue;
            }
            ++compared;
            glm::vec3 expected = glm::vec3(dir * double(hit->t));
            glm::vec3 got(P[i * 4], P[i * 4 + 1], P[i * 4 + 2]);
            worstOffSurface =
                std::max(worstOffSurface, std::abs(glm::dot(glm::dvec3(got) - dir * double(hit->t),
                                                            glm::dvec3(hit->normal))) /
                                              double(hit->t));
            // Tolerance: fp32 interpolation, relative to the distance from the camera.
            float tol = 2e-4f * hit->t + 1e-5f;
            if (glm::length(got - expected) > tol) {
                // A ray near a triangle edge may hit the neighbour: same plane, same position.
                ADD_FAILURE() << "position at " << x << "," << y << " off by "
                              << glm::length(got - expected);
            }
            EXPECT_NEAR(P[i * 4 + 3], glm::dot(expected, glm::normalize(cam.forward)), tol);
            glm::vec4 clip = view.viewProj * glm::vec4(expected, 1.0f);
            EXPECT_NEAR(D[i], clip.z / clip.w, 1e-5f) << x << "," << y;
            glm::vec3 ng(glm::unpackHalf1x16(G[i * 4]), glm::unpackHalf1x16(G[i * 4 + 1]),
                         glm::unpackHalf1x16(G[i * 4 + 2]));
            glm::vec3 ns(glm::unpackHalf1x16(N[i * 4]), glm::unpackHalf1x16(N[i * 4 + 1]),
                         glm::unpackHalf1x16(N[i * 4 + 2]));
            // fp16 normals: 11-bit mantissa, so components are within ~1e-3.
            EXPECT_LT(glm::length(ng - hit->normal), 2e-3f) << x << "," << y;
            EXPECT_LT(glm::length(ns - hit->normal), 2e-3f)
                << x << "," << y;  // flat-shaded test scene
        }
    }
    EXPECT_GT(compared, size_t(w * h) / 2) << "the scene should cover most of the image";
    EXPECT_LT(coverageMismatch, size_t(w * h) / 100)
        << "more than 1% of pixels disagree on coverage";
    // sampling.h sizes kRelativeEpsilon at 100x the G-buffer's error off the surface, relative
    // to the distance (its estimate: ~1e-6; measured here: 2.7e-7 on lavapipe): this holds the
    // epsilon to that margin.
    std::printf("[ INFO     ] worst distance off the surface: %.3g of the distance\n",
                worstOffSurface);
    EXPECT_LE(100.0 * worstOffSurface, double(shadow::kRelativeEpsilon));
}

// The lit image is the shading formula of the G-buffer's normal, albedo and position with the
// frame's light, in every covered pixel, to one 8-bit step (measured: 0 on lavapipe; the step
// leaves room for another driver's pow and rounding). Both lights light part of the view and
// leave part dark (measured: sun 4383 lit, 150 unlit: the two box faces the camera sees; spot
// 1912 and 2618: the cone ends on the plane), so a light turned the wrong way or a wrong cone
// test changes hundreds of pixels.
TEST_F(GBufferTest, ShadingIsLambertTowardsTheLight) {
    scene::Scene s = planeAndBox();
    const uint32_t w = 96, h = 64;
    view::Camera cam;
    cam.position = {1.5, 3.0, 6.0};
    cam.forward = glm::normalize(glm::vec3(-1.5f, -2.5f, -6.0f));
    view::Light sun;
    sun.direction = glm::normalize(glm::vec3(0.6f, -1.0f, 0.4f));
    view::Light spot;
    spot.type = view::LightType::Spot;
    spot.position = {-0.5, 4.0, 1.0};
    spot.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    spot.coneAngle = 0.5f;
    const float visibility = 0.5f;  // exact in fp16: the lit part is scaled by it
    render::GpuScene gpuScene(device(), s);
    render::GBufferPass gbufferPass(device());
    render::ShadePass shadePass(device());
    graph::GraphExecutor exec(device());
    gpu::Buffer pos = render::makeReadbackBuffer(device(), {w, h, 1, render::kPositionFormat});
    gpu::Buffer nrm = render::makeReadbackBuffer(device(), {w, h, 1, render::kNormalFormat});
    gpu::Buffer alb = render::makeReadbackBuffer(device(), {w, h, 1, render::kAlbedoFormat});
    gpu::Buffer lit = render::makeReadbackBuffer(device(), {w, h, 1, render::kLitFormat});
    for (const view::Light& light : {sun, spot}) {
        const bool isSpot = light.type == view::LightType::Spot;
        SCOPED_TRACE(isSpot ? "spot" : "sun");
        render::FrameView view = render::FrameView::make(cam, light, s.origin, w, h);
        {
            graph::RenderGraph g;
            auto buffers = render::importScene(g, gpuScene);
            render::GBuffer gb = gbufferPass.add(g, gpuScene, buffers, view);
            graph::ImageHandle vis = render::addConstantVisibility(g, w, h, visibility);
            render::addImageReadback(g, gb.position, pos);
            render::addImageReadback(g, gb.normal, nrm);
            render::addImageReadback(g, gb.albedo, alb);
            render::addImageReadback(g, shadePass.add(g, gb, vis, view), lit);
            gpu::FrameSubmitter frames(device(), 1);
            exec.record(g, frames.begin());
            frames.submit();
            frames.waitIdle();
        }
        const auto* P = static_cast<const float*>(pos.mapped());
        const auto* N = static_cast<const uint16_t*>(nrm.mapped());
        const auto* A = static_cast<const uint8_t*>(alb.mapped());
        const auto* L = static_cast<const uint8_t*>(lit.mapped());
        const glm::dvec3 lightRel = light.position - cam.position;
        const double radiance = double(light.intensity);  // white light
        size_t litPixels = 0, darkPixels = 0, worst = 0, wrong = 0;
        std::string first;
        for (size_t i = 0; i < size_t(w) * h; ++i) {
            if (!(P[i * 4 + 3] > 0.0f)) continue;  // background
            const glm::dvec3 p(P[i * 4], P[i * 4 + 1], P[i * 4 + 2]);
            const glm::dvec3 n(glm::unpackHalf1x16(N[i * 4]), glm::unpackHalf1x16(N[i * 4 + 1]),
                               glm::unpackHalf1x16(N[i * 4 + 2]));
            const glm::dvec3 toLight = isSpot ? glm::normalize(lightRel - p)
                                              : -glm::normalize(glm::dvec3(light.direction));
            double lambert = std::max(glm::dot(n, toLight), 0.0);
            if (isSpot) {
                const double cone = glm::dot(-toLight, glm::dvec3(light.direction)) -
                                    std::cos(double(light.coneAngle));
                if (std::abs(cone) < 1e-4) continue;  // on the cone's edge: float decides
                if (cone < 0.0) lambert = 0.0;
            }
            if (lambert > 0.1) ++litPixels;
            if (lambert == 0.0) ++darkPixels;
            for (int c = 0; c < 3; ++c) {
                const int want =
                    expectedLit(A[i * 4 + c] / 255.0, n.y, c, lambert, visibility, radiance);
                const size_t off = size_t(std::abs(int(L[i * 4 + c]) - want));
                worst = std::max(worst, off);
                if (off > 1 && wrong++ == 0)
                    first = "pixel " + std::to_string(i % w) + "," + std::to_string(i / w) +
                            " channel " + std::to_string(c) + ": " + std::to_string(L[i * 4 + c]) +
                            ", expected " + std::to_string(want);
            }
        }
        EXPECT_EQ(wrong, 0u) << "values more than one step off, the first " << first;
        std::printf("[ INFO     ] %s: %zu pixels lit, %zu unlit, worst difference %zu\n",
                    isSpot ? "spot" : "sun", litPixels, darkPixels, worst);
        EXPECT_GT(litPixels, 100u) << "the light should reach part of the view";
        EXPECT_GT(darkPixels, 100u) << "part of the view should face away or lie outside the cone";
    }
}

}  // namespace shadowlab::test
