// framework/shadow/sampling.h: properties of the C++ compilation, and the GLSL compilation
// (sampling_check.comp on the test device) against it on the same inputs.

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "framework/gpu/device.h"
#include "framework/gpu/pipeline.h"
#include "framework/gpu/resources.h"
#include "framework/shadow/sampling.h"
#include "shaders/sampling_check_comp.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/reference/reference_scenes.h"

namespace shadowlab::test {

namespace {

render::FrameView testView() {
    scene::Scene s = emptyScene("none");
    return lookAtView(s, {1.0, 3.0, 5.0}, {0.0, 0.0, 0.0}, view::Light{}, 160, 90);
}

struct Footprint {
    glm::vec3 origin, u, v;
};

Footprint footprintAt(const render::FrameView& view, glm::vec2 px, glm::vec3 p, glm::vec3 ng) {
    glm::mat4 inv = glm::inverse(view.viewProj);
    glm::vec2 size(view.width, view.height);
    Footprint f;
    shadow::pixelFootprint(p, ng, shadow::pixelCornerDirection(inv, px, size),
                           shadow::pixelCornerDirection(inv, px + glm::vec2(1, 0), size),
                           shadow::pixelCornerDirection(inv, px + glm::vec2(0, 1), size), f.origin,
                           f.u, f.v);
    return f;
}

}  // namespace

TEST(Sampling, SamplePatternIsThirtyTwoDistinctHaltonPointsInsideTheUnitSquare) {
    std::set<std::pair<float, float>> seen;
    for (int k = 0; k < shadow::kSampleCount; ++k) {
        glm::vec2 s = shadow::samplePoint(k);
        EXPECT_GT(s.x, 0.0f);
        EXPECT_LT(s.x, 1.0f);
        EXPECT_GT(s.y, 0.0f);
        EXPECT_LT(s.y, 1.0f);
        seen.insert({s.x, s.y});
        // Halton index k + 1 in bases 2 and 3.
        auto halton = [](int i, int b) {
            double f = 1.0, r = 0.0;
            for (; i > 0; i /= b) r += (f /= b) * (i % b);
            return r;
        };
        EXPECT_NEAR(s.x, halton(k + 1, 2), 1e-7);
        EXPECT_NEAR(s.y, halton(k + 1, 3), 1e-7);
    }
    EXPECT_EQ(seen.size(), 32u);
}

TEST(Sampling, FootprintIsCentredOnTheSampleAndMatchesThePixelProjection) {
    render::FrameView view = testView();
    glm::mat4 inv = glm::inverse(view.viewProj);
    glm::vec2 size(view.width, view.height);
    const glm::vec2 px(70, 40);
    // The plane y = -3 (camera-relative), i.e. the world ground, hit at the pixel centre.
    glm::vec3 c = shadow::pixelCornerDirection(inv, px + glm::vec2(0.5f), size);
    glm::vec3 p = c * (-3.0f / c.y);
    Footprint f = footprintAt(view, px, p, {0, 1, 0});
    EXPECT_LT(glm::length(f.origin + 0.5f * f.u + 0.5f * f.v - p), 1e-6f * glm::length(p));
    EXPECT_LT(std::abs(f.u.y) + std::abs(f.v.y), 1e-6f) << "axes lie in the plane";
    // Exact projection of the corners onto the plane: the axes agree to first order.
    auto onPlane = [&](glm::vec2 q) {
        glm::vec3 d = shadow::pixelCornerDirection(inv, q, size);
        return d * (-3.0f / d.y);
    };
    glm::vec3 eu = onPlane(px + glm::vec2(1, 0)) - onPlane(px);
    glm::vec3 ev = onPlane(px + glm::vec2(0, 1)) - onPlane(px);
    EXPECT_LT(glm::length(f.u - eu), 0.02f * glm::length(eu));
    EXPECT_LT(glm::length(f.v - ev), 0.02f * glm::length(ev));
    // Sample positions: origin + s.x u + s.y v, all in the plane.
    for (int k = 0; k < 32; ++k)
        EXPECT_NEAR(shadow::footprintSample(f.origin, f.u, f.v, k).y, -3.0f, 1e-5f);
}

TEST(Sampling, FootprintStaysFiniteAndClampedAtGrazingAngles) {
    render::FrameView view = testView();
    glm::mat4 inv = glm::inverse(view.viewProj);
    glm::vec2 size(view.width, view.height);
    const glm::vec2 px(30, 60);
    glm::vec3 d00 = shadow::pixelCornerDirection(inv, px, size);
    glm::vec3 p = 7.0f * shadow::pixelCornerDirection(inv, px + glm::vec2(0.5f), size);
    // Un-projected pixel edges at the sample's distance (the clamp's unit, per axis).
    const glm::vec3 au =
        7.0f * (shadow::pixelCornerDirection(inv, px + glm::vec2(1, 0), size) - d00);
    const glm::vec3 av =
        7.0f * (shadow::pixelCornerDirection(inv, px + glm::vec2(0, 1), size) - d00);
    glm::vec3 v = glm::normalize(p);
    glm::vec3 side = glm::normalize(glm::cross(v, glm::vec3(0, 1, 0)));
    // Normals from facing the camera to exactly perpendicular to the view ray.
    for (float a : {0.0f, 0.5f, 1.2f, 1.5f, 1.565f, 1.5707964f}) {
        glm::vec3 ng = glm::normalize(-std::cos(a) * v + std::sin(a) * glm::cross(side, v));
        Footprint f = footprintAt(view, px, p, ng);
        for (int i = 0; i < 2; ++i) {
            const glm::vec3 axis = i ? f.v : f.u;
            const float width = glm::length(i ? av : au);
            ASSERT_TRUE(std::isfinite(axis.x) && std::isfinite(axis.y) && std::isfinite(axis.z));
            EXPECT_LE(glm::length(axis), shadow::kMaxFootprintStretch * width * 1.0001f) << a;
            EXPECT_LT(std::abs(glm::dot(axis, ng)), 1e-4f * width) << "in the plane, " << a;
        }
        // Sliding along the view ray: the footprint seen along v is the un-projected pixel, so
        // area * |N.V| equals the pixel's area across v while no axis is clamped (a < 1.4).
        const float nv = std::abs(glm::dot(ng, v));
        const float across = std::abs(glm::dot(glm::cross(au, av), v));
        const float area = glm::length(glm::cross(f.u, f.v));
        if (a < 1.4f) {
            EXPECT_NEAR(area * nv, across, 1e-3f * across) << a;
        } else {
            EXPECT_LT(area * nv, across) << "clamped, " << a;
            EXPECT_GT(glm::length(f.u) + glm::length(f.v), 4.0f * glm::length(au)) << a;
        }
    }
}

TEST(Sampling, EpsilonScalesWithTheCoordinates) {
    EXPECT_FLOAT_EQ(shadow::selfShadowEpsilon({0, 0, 10}, 1.0f), 10.0f * shadow::kRelativeEpsilon);
    EXPECT_FLOAT_EQ(shadow::selfShadowEpsilon({0, 0, 1e-3f}, 1e5f),
                    1e5f * shadow::kMinScale * shadow::kRelativeEpsilon);
    EXPECT_LT(shadow::selfShadowEpsilon({0, 0, 1}, 10.0f), 1e-3f);
    EXPECT_TRUE(shadow::insideSpotCone({0, 1, 0}, {0, -1, 0}, 0.1f));
    EXPECT_FALSE(shadow::insideSpotCone(glm::normalize(glm::vec3(1, 1, 0)), {0, -1, 0}, 0.7f));
    EXPECT_TRUE(shadow::insideSpotCone(glm::normalize(glm::vec3(1, 1, 0)), {0, -1, 0}, 0.8f));
    EXPECT_FALSE(shadow::facesLight({0, 1, 0}, {1, 0, 0}));
}

// A ground pixel beside a wall standing on the ground (the plane x = wallX): the crease cuts the
// footprint's half towards the wall where the ground meets it; the wall's own pixel is cut where
// its plane meets the ground; coplanar neighbours and a convex edge cut nothing.
TEST(Sampling, FootprintIsClippedAtConcaveCreasesOnly) {
    render::FrameView view = testView();
    glm::mat4 inv = glm::inverse(view.viewProj);
    glm::vec2 size(view.width, view.height);
    const glm::vec2 px(70, 40);
    glm::vec3 c = shadow::pixelCornerDirection(inv, px + glm::vec2(0.5f), size);
    glm::vec3 p = c * (-3.0f / c.y);
    const glm::vec3 up(0, 1, 0);
    Footprint f = footprintAt(view, px, p, up);
    const glm::vec3 half = -0.5f * f.u;  // towards the pixel's left edge: the camera's side
    const int all = shadow::kCreaseSteps;
    // Same plane, one pixel over: nothing to cut.
    EXPECT_EQ(shadow::creaseLevel(p, up, half, true, p + f.u, up), all);
    EXPECT_EQ(shadow::creaseLevel(p, up, half, false, p, up), all);
    // A wall across the -u half, 0.3 of the way from p to the footprint's edge, facing the
    // camera, p on its camera side.
    const glm::vec3 across = glm::normalize(glm::vec3(half.x, 0, half.z));
    const glm::vec3 wallPoint = p + 0.3f * half;
    const glm::vec3 wallNormal = glm::dot(-wallPoint, across) > 0 ? across : -across;
    const glm::vec3 q = wallPoint + glm::vec3(0, 0.2f * glm::length(half), 0);
    const float t = glm::dot(wallPoint - p, across) / glm::dot(half, across);
    if (glm::dot(wallNormal, -wallPoint) > 0 && glm::dot(p - wallPoint, wallNormal) > 0) {
        const int level = shadow::creaseLevel(p, up, half, true, q, wallNormal);
        EXPECT_NEAR(level, int(t * all), 1) << "cut where the ground meets the wall";
        // The clipped footprint keeps the other half and ends at the wall.
        glm::vec3 o = f.origin, u = f.u, v = f.v;
        shadow::clipFootprint(p, glm::ivec4(level, all, all, all), o, u, v);
        EXPECT_LT(glm::length(o + 0.5f * v - (p + float(level) / all * half)),
                  1e-5f * glm::length(p));
        EXPECT_NEAR(glm::length(u), (0.5f + 0.5f * float(level) / all) * glm::length(f.u),
                    1e-5f * glm::length(f.u));
    } else {
        ADD_FAILURE() << "the test's wall does not face the camera across p";
    }
    // Mirrored across the wall, the ground sample lies on its far side from the camera (a
    // convex edge, as a box's top seen beside its front face): no cut, although the planes
    // cross at the same 0.3 of the half-axis. The normal's sign never matters.
    const glm::vec3 mirrored = wallPoint + (wallPoint - p);
    EXPECT_EQ(shadow::creaseLevel(mirrored, up, -half, true, q, wallNormal), all);
    EXPECT_EQ(shadow::creaseLevel(p, up, half, true, q, -wallNormal),
              shadow::creaseLevel(p, up, half, true, q, wallNormal));
    // Levels all kept: the footprint is unchanged bit for bit.
    glm::vec3 o = f.origin, u = f.u, v = f.v;
    shadow::clipFootprint(p, glm::ivec4(all), o, u, v);
    EXPECT_EQ(o, f.origin);
    EXPECT_EQ(u, f.u);
    EXPECT_EQ(v, f.v);
}

TEST(Sampling, FootprintRaysStartOnePixelDiagonalAway) {
    render::FrameView view = testView();
    glm::mat4 inv = glm::inverse(view.viewProj);
    glm::vec2 size(view.width, view.height);
    const glm::vec2 px(30, 60);
    glm::vec3 d00 = shadow::pixelCornerDirection(inv, px, size);
    glm::vec3 d10 = shadow::pixelCornerDirection(inv, px + glm::vec2(1, 0), size);
    glm::vec3 d01 = shadow::pixelCornerDirection(inv, px + glm::vec2(0, 1), size);
    glm::vec3 d11 = shadow::pixelCornerDirection(inv, px + glm::vec2(1, 1), size);
    for (float dist : {0.01f, 7.0f, 3000.0f}) {
        glm::vec3 p = dist * shadow::pixelCornerDirection(inv, px + glm::vec2(0.5f), size);
        // The pixel's diagonal at the sample's distance, to first order.
        const float diagonal = dist * glm::length(d11 - d00);
        EXPECT_NEAR(shadow::footprintRayStart(p, d00, d10, d01), diagonal, 1e-2f * diagonal);
    }
    EXPECT_FLOAT_EQ(shadow::spotRayStartFraction({0, 0, 0}, {0, 4, 0}, 1.0f), 0.25f);
    EXPECT_FLOAT_EQ(shadow::spotRayStartFraction({0, 0, 0}, {0, 1, 0}, 3.0f), 0.5f);
}

using SamplingGpuTest = GpuTest;

TEST_F(SamplingGpuTest, GlslCompilationMatchesCpp) {
    struct Case {
        glm::vec4 p, ng, pixel, light, axis, q, nq;
    };
    static_assert(sizeof(Case) == 112, "std430 layout of sampling_check.comp");
    render::FrameView view = testView();
    glm::mat4 inv = glm::inverse(view.viewProj);
    glm::vec2 size(view.width, view.height);
    std::vector<Case> cases;
    const glm::vec2 pixels[] = {{0, 0}, {70, 40}, {159, 89}, {12.5f, 80.25f}, {100, 3}};
    const float dists[] = {0.3f, 5.0f, 120.0f};
    int n = 0;
    for (glm::vec2 px : pixels) {
        for (float dist : dists) {
            glm::vec3 v = shadow::pixelCornerDirection(inv, px + glm::vec2(0.5f), size);
            glm::vec3 side = glm::normalize(glm::cross(v, glm::vec3(0, 1, 0)));
            float a = 0.37f * float(n % 5);  // 0 .. 1.48 rad from facing the camera
            if (n % 7 == 3) a = 1.5707964f;  // exactly grazing
            glm::vec3 ng = glm::normalize(-std::cos(a) * v + std::sin(a) * glm::cross(side, v));
            glm::vec3 toLight =
                glm::normalize(glm::vec3(std::sin(0.9f * n), 1.0f, std::cos(1.3f * n)));
            Case c;
            c.p = glm::vec4(v * dist, 0.5f + 40.0f * float(n % 3));
            c.ng = glm::vec4(ng, 0.0f);
            c.pixel = glm::vec4(px, size);
            c.light = glm::vec4(toLight, 0.2f + 0.1f * float(n % 6));
            c.axis = glm::vec4(glm::normalize(glm::vec3(0.2f, -1.0f, 0.1f * float(n % 4))), 0.0f);
            // A neighbour's plane crossing the +u half-axis at 0.2 .. 1.4 of its length,
            // leaning either way: concave creases (a cut), convex ones and crossings beyond
            // the half (none).
            Footprint f = footprintAt(view, px, v * dist, ng);
            const glm::vec3 cross = v * dist + (0.2f + 0.3f * float(n % 5)) * 0.5f * f.u;
            const float lean = n % 2 ? 1.0f : -1.0f;
            const glm::vec3 nq = glm::normalize(0.3f * ng - lean * glm::normalize(f.u));
            // The neighbour's sample: in its plane, off p's (else it would count as coplanar).
            const glm::vec3 offPlane = glm::normalize(ng - glm::dot(ng, nq) * nq);
            c.q = glm::vec4(cross + 0.3f * glm::length(f.u) * offPlane, 0.0f);
            c.nq = glm::vec4(nq, 0.0f);
            cases.push_back(c);
            ++n;
        }
    }
    const uint32_t count = uint32_t(cases.size());
    gpu::Buffer in(device(), cases.size() * sizeof(Case), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                   gpu::MemoryUse::Upload);
    gpu::Buffer out(device(), count * 10 * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                    gpu::MemoryUse::Readback);
    gpu::Buffer samples(device(), 32 * sizeof(glm::vec2), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                        gpu::MemoryUse::Readback);
    in.upload(cases.data(), in.size());
    struct Push {
        glm::mat4 inv;
        uint32_t count;
    } push{inv, count};
    gpu::Pipeline pipe = gpu::createComputePipeline(device(), kSamplingCheckCompSpv, sizeof(Push));
    device().oneShot([&](VkCommandBuffer cmd) {
        pipe.bind(cmd);
        pipe.pushBuffer(cmd, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, in.handle());
        pipe.pushBuffer(cmd, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, out.handle());
        pipe.pushBuffer(cmd, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, samples.handle());
        pipe.pushConstants(cmd, &push, sizeof push);
        vkCmdDispatch(cmd, gpu::groupCount(std::max(count, 32u), 32), 1, 1);
    });
    auto res = out.read<glm::vec4>();
    auto pts = samples.read<glm::vec2>();
    for (int k = 0; k < 32; ++k) EXPECT_EQ(pts[k], shadow::samplePoint(k)) << k;

    auto near = [](glm::vec3 gpu, glm::vec3 cpu, float tol) {
        return glm::length(gpu - cpu) <= tol;
    };
    std::set<int> levels;  // the crease cases must include cuts and no-cuts
    for (uint32_t i = 0; i < count; ++i) {
        const Case& c = cases[i];
        const glm::vec4* r = &res[i * 10];
        glm::vec2 px(c.pixel);
        glm::vec3 d00 = shadow::pixelCornerDirection(inv, px, size);
        glm::vec3 d10 = shadow::pixelCornerDirection(inv, px + glm::vec2(1, 0), size);
        glm::vec3 d01 = shadow::pixelCornerDirection(inv, px + glm::vec2(0, 1), size);
        EXPECT_TRUE(near(r[0], d00, 1e-6f)) << i;
        EXPECT_TRUE(near(r[1], d10, 1e-6f)) << i;
        EXPECT_TRUE(near(r[2], d01, 1e-6f)) << i;
        glm::vec3 o, u, v;
        // The footprint from the GPU's own corner directions, so that the comparison isolates
        // pixelFootprint (the axes are differences of nearly equal unit vectors).
        shadow::pixelFootprint(c.p, c.ng, r[0], r[1], r[2], o, u, v);
        const float pixel = glm::length(glm::vec3(c.p)) * glm::length(d10 - d00);
        EXPECT_TRUE(near(r[3], o, 1e-6f * glm::length(glm::vec3(c.p)) + 1e-4f * pixel)) << i;
        EXPECT_TRUE(near(r[4], u, 1e-4f * pixel)) << i << " " << glm::length(glm::vec3(r[4]) - u);
        EXPECT_TRUE(near(r[5], v, 1e-4f * pixel)) << i << " " << glm::length(glm::vec3(r[5]) - v);
        EXPECT_FLOAT_EQ(r[6].x, shadow::selfShadowEpsilon(c.p, c.p.w)) << i;
        EXPECT_EQ(r[6].y, shadow::facesLight(c.ng, c.light) ? 1.0f : 0.0f) << i;
        EXPECT_EQ(r[6].z, shadow::insideSpotCone(c.light, c.axis, c.light.w) ? 1.0f : 0.0f) << i;
        EXPECT_EQ(r[6].w, shadow::mayBeLit(c.ng, c.light, true, c.axis, c.light.w) ? 1.0f : 0.0f)
            << i;
        glm::vec3 s = shadow::footprintSample(o, u, v, int(i % 32));
        EXPECT_TRUE(near(r[7], s, 1e-6f * glm::length(glm::vec3(c.p)) + 1e-4f * pixel)) << i;
        const float start = shadow::footprintRayStart(c.p, d00, d10, d01);
        EXPECT_NEAR(r[8].x, start, 1e-4f * start) << i;
        EXPECT_FLOAT_EQ(r[8].y, shadow::spotRayStartFraction(c.p, c.axis, r[8].x)) << i;
        const int level =
            shadow::creaseLevel(c.p, glm::normalize(glm::vec3(c.ng)), 0.5f * u, true, c.q, c.nq);
        levels.insert(level);
        EXPECT_EQ(int(r[8].z), level) << i;
        glm::vec3 co = o, cu = u, cv = v;
        shadow::clipFootprint(c.p, glm::ivec4(level, shadow::kCreaseSteps, 17, 40), co, cu, cv);
        EXPECT_TRUE(near(r[9], co, 1e-6f * glm::length(glm::vec3(c.p)) + 1e-4f * pixel)) << i;
    }
    EXPECT_GE(levels.size(), 3u) << "the cases should include cuts and whole halves";
    EXPECT_TRUE(levels.count(shadow::kCreaseSteps));
}

}  // namespace shadowlab::test
