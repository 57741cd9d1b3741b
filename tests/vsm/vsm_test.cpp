// The virtual shadow map on the device: page caching under camera motion (only newly needed
// pages drawn, the same visibility as without the cache), a light change dropping every page,
// a moved caster redrawing only its pages, a full pool falling back to coarser levels (counted),
// the pool fit coarsening every level together instead, and the error against the reference.

#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/metrics/visibility_error.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

namespace {

class VsmTest : public GpuTest {};

std::unique_ptr<shadow::ShadowTechnique> makeVsm(gpu::Device& device,
                                                 const std::vector<std::string>& sets) {
    shadow::ParamSet p = shadow::Registry::instance().defaults("vsm");
    for (const auto& s : sets) p.assign(s);
    return shadow::Registry::instance().get("vsm").create(device, p);
}

shadow::FrameResult frame(shadow::FrameRunner& runner, const render::FrameView& view,
                          shadow::ShadowTechnique* t) {
    shadow::FrameOutputs out;
    out.visibility = true;
    return runner.run(view, t, out);
}

size_t differing(const metrics::ImageF& a, const metrics::ImageF& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.data.size(); ++i) n += a.data[i] != b.data[i];
    return n;
}

view::Camera moved(view::Camera c, glm::dvec3 by) {
    c.position += by;
    return c;
}

}  // namespace

// A still light and still casters, a moving camera: the second frame draws only the pages the
// first did not (pages_rendered = pages_requested - pages_cached), a third frame at the same
// view draws none, and each frame's visibility equals an uncached instance's, bit for bit.
TEST_F(VsmTest, CameraMotionDrawsOnlyNewPagesAndMatchesTheUncachedResult) {
    Fixture f(device(), 480, 270);
    const view::Light light = sun({-0.6f, -0.65f, -0.45f});
    auto cached = makeVsm(device(), {});
    const std::vector<glm::dvec3> steps = {{0.0, 0.0, 0.0}, {-6.0, 1.0, -4.0}, {-12.0, 2.0, -8.0}};
    for (size_t i = 0; i < steps.size(); ++i) {
        SCOPED_TRACE("camera step " + std::to_string(i));
        const render::FrameView view = render::FrameView::make(moved(f.camera, steps[i]), light,
                                                               f.scene.origin, f.width, f.height);
        const shadow::FrameResult r = frame(f.runner, view, cached.get());
        const auto& c = r.counters;
        EXPECT_GT(c.at("pages_requested"), 0.0);
        EXPECT_EQ(c.at("pages_rendered"), c.at("pages_requested") - c.at("pages_cached"));
        EXPECT_EQ(c.at("pool_short"), 0.0);
        EXPECT_EQ(c.at("pages_released"), 0.0) << "nothing moved but the camera";
        if (i > 0) {
            EXPECT_GT(c.at("pages_cached"), 0.0) << "pages still in view are kept";
            EXPECT_LT(c.at("pages_rendered"), c.at("pages_requested"));
        }
        std::printf("[ INFO     ] step %zu: %g pages asked, %g cached, %g drawn\n", i,
                    c.at("pages_requested"), c.at("pages_cached"), c.at("pages_rendered"));
        auto uncached = makeVsm(device(), {"vsm.cache=false"});
        const shadow::FrameResult u = frame(f.runner, view, uncached.get());
        EXPECT_EQ(differing(r.visibility, u.visibility), 0u);
    }
    // The same view again: every page comes from the cache.
    const render::FrameView last = render::FrameView::make(moved(f.camera, steps.back()), light,
                                                           f.scene.origin, f.width, f.height);
    const auto& c = frame(f.runner, last, cached.get()).counters;
    EXPECT_EQ(c.at("pages_rendered"), 0.0);
    EXPECT_EQ(c.at("cache_hit_rate"), 1.0);
}

// A new light direction is a new epoch: no page survives it.
TEST_F(VsmTest, ALightChangeDrawsEveryPageAgain) {
    Fixture f(device(), 320, 180);
    auto t = makeVsm(device(), {});
    frame(f.runner, f.view(sun({-0.6f, -0.65f, -0.45f})), t.get());
    const auto& c = frame(f.runner, f.view(sun({-0.55f, -0.7f, -0.45f})), t.get()).counters;
    EXPECT_EQ(c.at("pages_cached"), 0.0);
    EXPECT_EQ(c.at("pages_rendered"), c.at("pages_requested"));
    EXPECT_GT(c.at("pages_released"), 0.0);
}

// One box moved (a scene of its own, as the sequence runner makes one per frame): only the
// pages under its old and new place are drawn again, and the result equals an uncached
// instance's on the moved scene.
TEST_F(VsmTest, AMovedCasterRedrawsOnlyItsPages) {
    Fixture f(device(), 480, 270);
    const render::FrameView view = f.view(sun({-0.6f, -0.65f, -0.45f}));
    scene::Scene movedScene = f.scene;
    ASSERT_GT(movedScene.meshes.size(), 2u);
    scene::Mesh& box = movedScene.meshes[1];
    for (glm::vec3& p : box.positions) p += glm::vec3(0.4f, 0.0f, 0.0f);
    render::GpuScene movedGpu(device(), movedScene);
    shadow::FrameRunner movedRunner(device(), movedGpu, f.width, f.height);
    auto t = makeVsm(device(), {});
    const auto before = frame(f.runner, view, t.get()).counters;
    const shadow::FrameResult r = frame(movedRunner, view, t.get());
    const auto& c = r.counters;
    EXPECT_GT(c.at("pages_released"), 0.0) << "the box's pages go";
    EXPECT_LT(c.at("pages_released"), before.at("pages_requested")) << "the others stay";
    EXPECT_GT(c.at("pages_cached"), 0.0);
    auto uncached = makeVsm(device(), {"vsm.cache=false"});
    EXPECT_EQ(differing(r.visibility, frame(movedRunner, view, uncached.get()).visibility), 0u);
}

// A pool too small for the frame: what it cannot hold is counted (pool_short), those samples
// fall back to coarser levels (the coarsest level's pages are granted first), and shadows stay.
TEST_F(VsmTest, AFullPoolIsCountedAndFallsBackToCoarserLevels) {
    Fixture f(device(), 480, 270);
    const render::FrameView view = f.view(sun({-0.6f, -0.65f, -0.45f}));
    auto big = makeVsm(device(), {"vsm.density=8"});
    const shadow::FrameResult full = frame(f.runner, view, big.get());
    ASSERT_GT(full.counters.at("pages_requested"), 16.0);
    auto small = makeVsm(device(), {"vsm.density=8", "vsm.pool=16"});
    const shadow::FrameResult r = frame(f.runner, view, small.get());
    EXPECT_GT(r.counters.at("pool_short"), 0.0);
    EXPECT_EQ(r.counters.at("pages_resident"), 16.0);
    size_t shadowedFull = 0, shadowedSmall = 0;
    for (float v : full.visibility.data) shadowedFull += v < 0.5f;
    for (float v : r.visibility.data) shadowedSmall += v < 0.5f;
    std::printf(
        "[ INFO     ] %g pages asked of 16: %g short, %g samples unresolved; %zu of %zu "
        "shadowed pixels kept\n",
        r.counters.at("pages_requested"), r.counters.at("pool_short"),
        r.counters.at("unresolved_samples"), shadowedSmall, shadowedFull);
    // Measured: the pool fit at its last step (density 8 / 2^1.5) asks for 26 pages, 10 short;
    // 465 of 510 kept (91 %): the coarser levels' shadows are thinner at their edges.
    EXPECT_GT(shadowedSmall, shadowedFull * 8 / 10);
}

// The pool fit (vsm.fit): a pool that holds the frame's pages at density 4 but not at 8. At
// vsm.density=8 every sample's level coarsens together by the first half-level step whose pages
// fit, so nothing is short, and the error stays near the big pool's; without the fit the pages
// the pool cannot hold fall back to the coarsest level. Measured at 480x270: 43 pages at
// density 4; the fit takes step 2 (density 4), 0.0008 % interior wrong; without it 57 pages
// are short and 0.0124 % is wrong.
TEST_F(VsmTest, ThePoolFitCoarsensEveryLevelTogetherInsteadOfRunningShort) {
    Fixture f(device(), 480, 270);
    const render::FrameView view = f.view(sun({-0.6f, -0.65f, -0.45f}));
    auto four = makeVsm(device(), {"vsm.filter=hard", "vsm.density=4", "vsm.pool=16384"});
    const shadow::FrameResult atFour = frame(f.runner, view, four.get());
    const double pages = atFour.counters.at("pages_requested");
    const std::string pool = "vsm.pool=" + std::to_string(int(pages));
    const metrics::ImageF ref =
        visibilityOf(device(), f.runner, view, "reference", {"reference.cache=false"});
    auto interiorWrong = [&](const char* fit, shadow::FrameResult& r) {
        auto t = makeVsm(device(), {"vsm.filter=hard", "vsm.density=8", pool, fit});
        r = frame(f.runner, view, t.get());
        return metrics::compareVisibility(r.visibility, ref).interior.wrongFraction;
    };
    shadow::FrameResult fitted, unfitted;
    const double withFit = interiorWrong("vsm.fit=3", fitted);
    const double withoutFit = interiorWrong("vsm.fit=0", unfitted);
    std::printf(
        "[ INFO     ] %g pages at density 4; fit step %g (density %g): %.4f%% interior "
        "wrong, %g short; without the fit %.4f%%, %g short\n",
        pages, fitted.counters.at("fit_step"), fitted.counters.at("density_used"), 100 * withFit,
        fitted.counters.at("pool_short"), 100 * withoutFit, unfitted.counters.at("pool_short"));
    EXPECT_EQ(fitted.counters.at("pool_short"), 0.0);
    EXPECT_GE(fitted.counters.at("fit_step"), 1.0);
    EXPECT_LE(fitted.counters.at("fit_step"), 2.0);  // density 4 fits: step 2 at the latest
    EXPECT_LE(fitted.counters.at("pages_requested"), pages);
    EXPECT_EQ(unfitted.counters.at("fit_step"), 0.0);
    EXPECT_GT(unfitted.counters.at("pool_short"), 0.0);
    EXPECT_LT(withFit, withoutFit);
}

// Against the same-samples reference, away from its shadow edges, the VSM's interior error is
// bounded on three lights (high and low sun, spot). Measured at 480x270 with the defaults
// (vsm.density 2): hard 0.005 %, 0 %, 0 %; pcf 0.086 %, 0.016 %, 0.025 %. A 8192^2 map is
// better at this size (0 to 0.002 %): it holds 4x the texels of the pool, on 130k pixels.
TEST_F(VsmTest, InteriorErrorAgainstTheReferenceIsBounded) {
    Fixture f(device(), 480, 270);
    const std::vector<view::Light> lights = {sun({-0.6f, -0.65f, -0.45f}),
                                             sun({0.9f, -0.25f, 0.2f}), defaultSceneSpot()};
    for (size_t i = 0; i < lights.size(); ++i) {
        SCOPED_TRACE("light " + std::to_string(i));
        const render::FrameView view = f.view(lights[i]);
        const metrics::ImageF ref =
            visibilityOf(device(), f.runner, view, "reference", {"reference.cache=false"});
        for (const char* filter : {"hard", "pcf"}) {
            const metrics::ImageF v = visibilityOf(device(), f.runner, view, "vsm",
                                                   {std::string("vsm.filter=") + filter});
            const metrics::VisibilityError e = metrics::compareVisibility(v, ref);
            std::printf("[ INFO     ] light %zu %-4s interior wrong %.4f%% (lit %.4f%%)\n", i,
                        filter, 100 * e.interior.wrongFraction, 100 * e.interior.falseLitFraction);
            EXPECT_LE(e.interior.wrongFraction, filter[0] == 'h' ? 0.0005 : 0.0015);
        }
    }
}

// vsm.stats: samples per VSM texel, per pixel. Every covered pixel's texel holds at least
// itself, empty pixels hold nothing, and twice the density (texels per footprint, per axis)
// spreads the samples over about four times the texels (away from 1 sample per texel, where
// the count saturates at 1; measured 30.1 and 8.1 samples per texel at 0.25 and 0.5).
TEST_F(VsmTest, TexelDensityCountsTheSamplesOfEachTexel) {
    Fixture f(device(), 320, 180);
    const render::FrameView view = f.view(sun({-0.6f, -0.65f, -0.45f}));
    auto meanDensity = [&](const char* density) {
        // A level 0 of 16 m: 12 levels reach 2 m texels, so no sample is clamped to the
        // coarsest level (the auto extent's is about the footprint of the farthest pixel).
        auto t = makeVsm(
            device(), {"vsm.stats=true", "vsm.extent=16", std::string("vsm.density=") + density});
        shadow::FrameOutputs out;
        out.debug = true;
        out.gbuffer = true;
        const shadow::FrameResult r = f.runner.run(view, t.get(), out);
        const metrics::ImageF* d = nullptr;
        for (const auto& [name, image] : r.debugImages)
            if (name == "texel_density") d = &image;
        EXPECT_NE(d, nullptr);
        if (!d) return 0.0;
        double sum = 0.0;
        size_t covered = 0;
        for (uint32_t y = 0; y < f.height; ++y) {
            for (uint32_t x = 0; x < f.width; ++x) {
                const bool drawn = r.gbuffer.at(x, y, 3) > 0.0f;  // view depth, 0 = empty
                const float v = d->at(x, y, 0);
                if (!drawn) {
                    EXPECT_EQ(v, 0.0f);
                    continue;
                }
                EXPECT_GE(v, 1.0f);
                sum += v;
                ++covered;
            }
        }
        return covered ? sum / double(covered) : 0.0;
    };
    const double coarse = meanDensity("0.25"), fine = meanDensity("0.5");
    std::printf("[ INFO     ] mean samples per texel: %.3f at density 0.25, %.3f at 0.5\n", coarse,
                fine);
    EXPECT_GT(coarse / fine, 2.5);
    EXPECT_LT(coarse / fine, 6.0);
}

}  // namespace shadowlab::test
