// Cascaded shadow maps on the device against the Embree reference: every split scheme, fit and
// filter agrees with the truth away from shadow edges; unsuitable configurations are refused;
// cascades without samples draw nothing; caster culling changes the work, never the pixels; the
// stable fit's texel grid stays fixed in the world under sub-texel camera motion (the tight
// fit's does not); the texel-density statistics are consistent; the blend band never reads a
// cascade map that does not cover its samples.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/metrics/temporal.h"
#include "framework/metrics/visibility_error.h"
#include "framework/render/cascade_layout.h"
#include "framework/render/gpu_scene.h"
#include "framework/shadow/frame_runner.h"
#include "framework/shadow/registry.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/render/test_scenes.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

namespace {

const glm::vec3 kSun(-0.6f, -0.65f, -0.45f);

// A camera at `position` looking at `target`, up in the plane of forward and world +Y.
view::Camera lookAt(glm::dvec3 position, glm::dvec3 target, float nearPlane = 0.05f,
                    float farPlane = 150.0f) {
    view::Camera c;
    c.position = position;
    c.forward = glm::normalize(glm::vec3(target - position));
    const glm::vec3 right = glm::normalize(glm::cross(c.forward, glm::vec3(0.0f, 1.0f, 0.0f)));
    c.up = glm::cross(right, c.forward);
    c.nearPlane = nearPlane;
    c.farPlane = farPlane;
    return c;
}

// Straight down onto the ground, image up = world -Z.
view::Camera lookDown(glm::dvec3 position, float nearPlane = 0.05f, float farPlane = 150.0f) {
    view::Camera c;
    c.position = position;
    c.forward = {0.0f, -1.0f, 0.0f};
    c.up = {0.0f, 0.0f, -1.0f};
    c.nearPlane = nearPlane;
    c.farPlane = farPlane;
    return c;
}

struct CascadesRun {
    metrics::ImageF visibility;
    std::map<std::string, double> counters;
    std::map<std::string, metrics::ImageF> debug;
};

shadow::ParamSet cascadesParams(const std::vector<std::string>& sets) {
    shadow::ParamSet p = shadow::Registry::instance().defaults("cascades");
    for (const std::string& s : sets) p.assign(s);
    return p;
}

CascadesRun runOnce(shadow::ShadowTechnique* t, shadow::FrameRunner& runner,
                    const render::FrameView& view) {
    shadow::FrameOutputs out;
    out.visibility = out.debug = true;
    shadow::FrameResult r = runner.run(view, t, out);
    CascadesRun c;
    c.visibility = std::move(r.visibility);
    c.counters = std::move(r.counters);
    for (auto& [name, image] : r.debugImages) c.debug[name] = std::move(image);
    return c;
}

CascadesRun runCascades(gpu::Device& device, shadow::FrameRunner& runner,
                        const render::FrameView& view, const std::vector<std::string>& sets) {
    auto t = shadow::Registry::instance().get("cascades").create(device, cascadesParams(sets));
    return runOnce(t.get(), runner, view);
}

std::string joined(const std::vector<std::string>& sets) {
    std::string s;
    for (const std::string& x : sets) s += (s.empty() ? "" : " ") + x;
    return s.empty() ? "(defaults)" : s;
}

// Every value finite and in [0, 1].
size_t badValues(const metrics::ImageF& v) {
    size_t bad = 0;
    for (float x : v.data) bad += !(std::isfinite(x) && x >= 0.0f && x <= 1.0f);
    return bad;
}

size_t shadowedPixels(const metrics::ImageF& v) {
    size_t n = 0;
    for (float x : v.data) n += x < 0.5f;
    return n;
}

double counter(const CascadesRun& r, const std::string& name) {
    auto it = r.counters.find(name);
    if (it == r.counters.end()) {
        ADD_FAILURE() << "no counter " << name;
        return 0.0;
    }
    return it->second;
}

double trianglesDrawn(const CascadesRun& r) {
    double sum = 0.0;
    for (int k = 0; k < int(counter(r, "cascades")); ++k)
        sum += counter(r, "cascade" + std::to_string(k) + "_triangles_drawn");
    return sum;
}

void printCascades(const CascadesRun& r) {
    const int n = int(counter(r, "cascades"));
    std::printf("[ INFO     ]   split_near %.3f, active %g, skipped %g\n", counter(r, "split_near"),
                counter(r, "cascades_active"), counter(r, "cascades_skipped"));
    for (int k = 0; k < n; ++k) {
        const std::string p = "cascade" + std::to_string(k) + "_";
        std::printf("[ INFO     ]   cascade %d: far %.3f, samples %g, clusters %g, triangles %g\n",
                    k, counter(r, p + "far"), counter(r, p + "samples"),
                    counter(r, p + "clusters_drawn"), counter(r, p + "triangles_drawn"));
    }
}

// A cascade that holds no visible sample draws nothing.
void expectEmptyCascadesDrawNothing(const CascadesRun& r, const std::string& what) {
    const int n = int(counter(r, "cascades"));
    int empty = 0;
    for (int k = 0; k < n; ++k) {
        const std::string p = "cascade" + std::to_string(k) + "_";
        if (counter(r, p + "samples") > 0.0) continue;
        ++empty;
        EXPECT_EQ(counter(r, p + "clusters_drawn"), 0.0) << what << ": cascade " << k;
        EXPECT_EQ(counter(r, p + "triangles_drawn"), 0.0) << what << ": cascade " << k;
    }
    EXPECT_EQ(counter(r, "cascades_skipped"), double(empty)) << what;
    EXPECT_EQ(counter(r, "cascades_active"), double(n - empty)) << what;
    EXPECT_EQ(counter(r, "cascades_skipped") + counter(r, "cascades_active"), double(n)) << what;
}

// Wrong pixels (|d| > kWrongThreshold) farther than 2, 4, 8 and 16 pixels (Chebyshev) from the
// reference's nearest shadow-edge pixel.
std::vector<size_t> wrongByEdgeDistance(const metrics::ImageF& v, const metrics::ImageF& ref) {
    const metrics::PixelMask edges = metrics::edgeMask(ref);
    const int w = int(ref.width), h = int(ref.height);
    std::vector<size_t> out(4, 0);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (!(std::abs(double(v.data[i]) - ref.data[i]) > metrics::kWrongThreshold)) continue;
            int dist = 17;
            for (int r = 0; r <= 16 && dist == 17; ++r)
                for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r) && dist == 17; ++yy)
                    for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); ++xx)
                        if (edges[size_t(yy) * w + xx]) {
                            dist = r;
                            break;
                        }
            for (int k = 0; k < 4; ++k) out[size_t(k)] += dist > (2 << k);
        }
    }
    return out;
}

// The default scene from between the boxes, ~15 m from its centre (38 % of the pixels in shadow,
// counting faces turned away from the sun).
render::FrameView closeView(const Fixture& f) {
    return render::FrameView::make(lookAt({-8.0, 6.0, 12.0}, {0.0, 1.0, 0.0}), sun(kSun),
                                   f.scene.origin, f.width, f.height);
}

}  // namespace

class CascadesTest : public GpuTest {};

// The default scene seen from close by, between the boxes (large cast shadows, view depths from
// the near plane to ~42 m, so the splits matter): for every split scheme with every fit, SDSM
// with its sample fit, and every filter, the visibility is finite in [0, 1], cascades without
// samples draw nothing (log splits leave the first two empty here), and it agrees with the
// Embree reference on the same samples away from shadow edges up to a small fraction of the
// interior pixels (bounds below, per filter).
TEST_F(CascadesTest, EverySchemeFitAndFilterRunsAndMatchesTheReferenceInInteriors) {
    Fixture f(device());
    const render::FrameView view = closeView(f);
    const metrics::ImageF ref = visibilityOf(device(), f.runner, view, "reference", {});
    const size_t shadowed = shadowedPixels(ref);
    std::printf("[ INFO     ] reference: %zu of %zu pixels shadowed\n", shadowed, ref.pixelCount());
    EXPECT_GT(shadowed, ref.pixelCount() / 10) << "the view should contain large shadows";

    std::vector<std::vector<std::string>> configs;
    for (const char* splits : {"uniform", "log", "practical"})
        for (const char* fit : {"stable", "tight", "samples"})
            configs.push_back(
                {std::string("cascades.splits=") + splits, std::string("cascades.fit=") + fit});
    configs.push_back({"cascades.splits=sdsm", "cascades.fit=samples"});
    for (const char* filter : {"hard", "pcf2x2", "pcf", "poisson", "evsm", "msm"})
        configs.push_back({std::string("cascades.filter=") + filter});
    for (std::vector<std::string> sets : configs) {
        // Bounds from the measurements at 1024 texels (largest of each group in brackets):
        // hard and pcf2x2 filters 0.2 % (0.08 %); the default 3x3 PCF with every scheme and fit
        // 2.5 % (1.87 %, log splits with the stable fit); Poisson (radius 1.5 texels) 3 %
        // (2.0 %). The PCF and Poisson errors are false shadowing on the sun-grazed face of the
        // tall box in the middle distance, where the kernel reaches past the receiver; the
        // normal offset grows with the kernel's reach (with a fixed one-texel offset Poisson
        // measured 3.87 %), and they fall with resolution. The moment filters (blur radius 2:
        // 5x5 texels): EVSM 1 % (0.60 %), MSM 3 % (2.30 %: 1.01 % false lit, its leaking, and
        // 1.29 % false shadowing from the blur's reach as PCF's; without the blur 0.42 %).
        const bool poisson = sets[0] == "cascades.filter=poisson";
        const bool narrow =
            sets[0] == "cascades.filter=hard" || sets[0] == "cascades.filter=pcf2x2";
        const bool evsm = sets[0] == "cascades.filter=evsm";
        const bool msm = sets[0] == "cascades.filter=msm";
        const double bound = poisson || msm ? 0.03 : narrow ? 0.002 : evsm ? 0.01 : 0.025;
        sets.push_back("cascades.resolution=1024");
        const CascadesRun r = runCascades(device(), f.runner, view, sets);
        const metrics::VisibilityError e = metrics::compareVisibility(r.visibility, ref);
        const std::vector<size_t> far = wrongByEdgeDistance(r.visibility, ref);
        std::printf(
            "[ INFO     ] %-44s interior wrong %.4f (lit %.4f, shadowed %.4f), edge wrong "
            "%.4f, active %g; wrong beyond 2/4/8/16 px of an edge: %zu %zu %zu %zu\n",
            joined(sets).c_str(), e.interior.wrongFraction, e.interior.falseLitFraction,
            e.interior.falseShadowedFraction, e.edge.wrongFraction, counter(r, "cascades_active"),
            far[0], far[1], far[2], far[3]);
        EXPECT_EQ(badValues(r.visibility), 0u) << joined(sets);
        EXPECT_LT(e.interior.wrongFraction, bound) << joined(sets);
        expectEmptyCascadesDrawNothing(r, joined(sets));
    }
}

// SDSM splits exist only on the GPU, so the host fits cannot use them: refused at creation.
// A spot light has one frustum, not a depth range to cascade: refused by the frame.
TEST_F(CascadesTest, RefusesSdsmWithHostFitsAndSpotLights) {
    for (const char* fit : {"stable", "tight"}) {
        EXPECT_THROW(shadow::Registry::instance()
                         .get("cascades")
                         .create(device(), cascadesParams({"cascades.splits=sdsm",
                                                           std::string("cascades.fit=") + fit})),
                     std::invalid_argument)
            << fit;
    }
    Fixture f(device());
    auto t = shadow::Registry::instance()
                 .get("cascades")
                 .create(device(), cascadesParams({"cascades.resolution=256"}));
    shadow::FrameOutputs out;
    out.visibility = true;
    EXPECT_THROW(f.runner.run(f.view(defaultSceneSpot()), t.get(), out), std::invalid_argument);
    // The technique and the runner stay usable with a directional light.
    shadow::FrameResult r = f.runner.run(f.view(sun(kSun)), t.get(), out);
    EXPECT_EQ(badValues(r.visibility), 0u);
}

// Seen from straight above, the plane-and-box scene has two view depths only (the box's top
// and the ground): with uniform splits the cascades between them hold no sample; they are
// counted as skipped and draw no cluster, and the visibility still matches the reference away
// from edges.
TEST_F(CascadesTest, EmptyCascadesAreSkipped) {
    const scene::Scene s = planeAndBox();
    render::GpuScene gpuScene(device(), s);
    shadow::FrameRunner runner(device(), gpuScene, 320, 180);
    const render::FrameView view =
        render::FrameView::make(lookDown({0.3, 12.0, 0.2}), sun(kSun), s.origin, 320, 180);
    const metrics::ImageF ref = visibilityOf(device(), runner, view, "reference", {});
    EXPECT_GT(shadowedPixels(ref), 300u) << "the box's shadow should be in view";
    for (int count : {4, 8}) {
        for (const char* fit : {"stable", "tight", "samples"}) {
            const std::vector<std::string> sets = {
                "cascades.splits=uniform", "cascades.count=" + std::to_string(count),
                std::string("cascades.fit=") + fit, "cascades.resolution=512"};
            const CascadesRun r = runCascades(device(), runner, view, sets);
            const metrics::VisibilityError e = metrics::compareVisibility(r.visibility, ref);
            std::printf("[ INFO     ] %d cascades, fit %s: skipped %g, interior wrong %.4f\n",
                        count, fit, counter(r, "cascades_skipped"), e.interior.wrongFraction);
            if (count == 4) printCascades(r);
            // Only the first (the box's top) and the last (the ground) hold samples.
            EXPECT_EQ(counter(r, "cascades_skipped"), double(count - 2)) << joined(sets);
            EXPECT_GT(counter(r, "cascade0_samples"), 0.0) << joined(sets);
            EXPECT_GT(counter(r, "cascade" + std::to_string(count - 1) + "_samples"), 0.0)
                << joined(sets);
            expectEmptyCascadesDrawNothing(r, joined(sets));
            EXPECT_EQ(badValues(r.visibility), 0u) << joined(sets);
            EXPECT_LT(e.interior.wrongFraction, 0.002) << joined(sets);  // measured <= 0.0006
        }
    }
}

// Culling the casters to each cascade's light volume draws fewer triangles where part of the
// scene lies outside every cascade (a grass field of 21 clusters seen close up: most of it is
// behind or beside the camera) and gives exactly the same pixels as drawing every cluster of
// every active cascade. (The default scene has 3 clusters spanning the whole ground: nothing to
// cull there.)
TEST_F(CascadesTest, CullingChangesTimeNotVisibility) {
    GeneratedView g(device(), "grassField", 3, 40000, kSun, 320, 180);
    const std::vector<std::pair<const char*, render::FrameView>> views = {
        {"framed", g.view},
        {"close up", render::FrameView::make(lookAt({-6.0, 1.2, 6.0}, {-3.0, 0.0, 3.0}), sun(kSun),
                                             g.scene.origin, 320, 180)},
    };
    for (const auto& [what, view] : views) {
        for (const char* fit : {"stable", "tight", "samples"}) {
            const std::vector<std::string> base = {std::string("cascades.fit=") + fit,
                                                   "cascades.resolution=512"};
            std::vector<std::string> on = base, off = base;
            on.push_back("cascades.cull=true");
            off.push_back("cascades.cull=false");
            const CascadesRun culled = runCascades(device(), g.runner, view, on);
            const CascadesRun all = runCascades(device(), g.runner, view, off);
            const double tc = trianglesDrawn(culled), ta = trianglesDrawn(all);
            std::printf(
                "[ INFO     ] %s, fit %s: triangles drawn over the cascades: culled %.0f, "
                "unculled %.0f (%g clusters)\n",
                what, fit, tc, ta, counter(all, "caster_clusters"));
            EXPECT_EQ(culled.visibility.data, all.visibility.data) << what << " " << fit;
            EXPECT_LE(tc, ta) << what << " " << fit;
            expectEmptyCascadesDrawNothing(culled, joined(on));
            expectEmptyCascadesDrawNothing(all, joined(off));
            if (std::string(what) == "close up") {
                // Measured (of 159988): stable 135412, tight 119993, samples 115897. Framed,
                // stable and tight cull nothing (every cascade sees the whole field), samples
                // draws 122041.
                EXPECT_LT(tc, 0.95 * ta) << what << " " << fit;
            }
        }
    }
}

// Shimmer: a camera looking straight down translates sideways by exactly one pixel's footprint
// on the ground per frame (6 frames), which is ~0.7 of a texel of the ground's cascade
// (resolution 256, 2 cascades, hard filter). Shifting frame i back by i pixels aligns every
// ground pixel with the same world point in every frame, so the reference's aligned frames are
// identical and any change of the technique there is its map's texel grid moving in the world.
// Stable fit: the grid is fixed in the world, no change at all; tight: the grid moves with the
// camera and the shadow edges crawl. (The plain screen-space flicker of the unaligned frames
// cannot tell the two apart: under translation a camera-attached grid moves edges on average as
// much as the truth does; its numbers are printed.)
TEST_F(CascadesTest, StableCascadesDoNotShimmer) {
    Fixture f(device());
    const uint32_t res = 256;
    const int count = 2, frames = 6;
    const double height = 30.0;
    const view::Camera start = lookDown({0.3, height, 0.2});
    // One pixel's footprint on the ground (image x = world +x for this camera).
    const double pixel =
        height * (double(f.width) / f.height) * std::tan(double(start.fovY) / 2.0) * 2.0 / f.width;
    std::vector<render::FrameView> path;
    for (int i = 0; i < frames; ++i) {
        view::Camera c = start;
        c.position.x += pixel * i;
        path.push_back(render::FrameView::make(c, sun(kSun), f.scene.origin, f.width, f.height));
    }
    // The texels of both cascades, as the technique fits them on the host.
    const render::FrameView& v0 = path[0];
    const glm::vec2 range = render::sceneDepthRange(v0, f.scene.bounds());
    const std::vector<float> d =
        render::splitDistances(render::SplitScheme::Practical, count, range.x, range.y, 0.7f);
    double texel[2] = {};
    for (int k = 0; k < count; ++k) {
        const view::LightSpace ls = render::fitCascade(
            render::CascadeFit::Stable, v0,
            render::sliceCorners(v0, d[size_t(k)], d[size_t(k) + 1]), f.scene.bounds(), res);
        texel[k] = 2.0 / double(ls.proj[0][0]) / res;
    }
    std::printf(
        "[ INFO     ] splits %.3f %.3f %.3f, texels %.4f / %.4f m, step %.4f m = %.2f "
        "texel of the ground's cascade\n",
        d[0], d[1], d[2], texel[0], texel[1], pixel, pixel / texel[1]);
    EXPECT_LT(pixel, texel[1]) << "the step should be a fraction of a texel";

    // Frame i shifted back by i pixels; the mask keeps pixels that show the ground in every frame.
    const uint32_t w = f.width - uint32_t(frames - 1), h = f.height;
    auto aligned = [&](const metrics::ImageF& im, int i) {
        metrics::ImageF o(w, h, 1);
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x)
                o.data[y * w + x] = im.data[y * im.width + x + uint32_t(frames - 1 - i)];
        return o;
    };
    metrics::PixelMask ground(size_t(w) * h, 1);
    for (int i = 0; i < frames; ++i) {
        const shadow::HostGBuffer gb = f.runner.readHostGBuffer(path[size_t(i)]);
        for (uint32_t y = 0; y < h; ++y) {
            for (uint32_t x = 0; x < w; ++x) {
                const float* p =
                    &gb.position.data[(size_t(y) * f.width + x + (frames - 1 - i)) * 4];
                const double worldY = double(p[1]) + path[size_t(i)].camera.position.y;
                if (!(p[3] > 0.0f && std::abs(worldY) < 1e-3)) ground[size_t(y) * w + x] = 0;
            }
        }
    }
    size_t groundPixels = 0;
    for (uint8_t m : ground) groundPixels += m;
    std::vector<metrics::ImageF> refRaw, ref;
    for (int i = 0; i < frames; ++i) {
        refRaw.push_back(visibilityOf(device(), f.runner, path[size_t(i)], "reference", {}));
        ref.push_back(aligned(refRaw.back(), i));
    }
    std::printf("[ INFO     ] %zu ground pixels, %zu shadowed pixels\n", groundPixels,
                shadowedPixels(refRaw[0]));
    EXPECT_GT(groundPixels, size_t(w) * h / 2);
    EXPECT_GT(shadowedPixels(refRaw[0]), 2000u);

    std::map<std::string, metrics::FlickerStats> stats;
    for (const char* fit : {"stable", "tight"}) {
        auto t = shadow::Registry::instance()
                     .get("cascades")
                     .create(device(), cascadesParams({"cascades.resolution=256",
                                                       "cascades.filter=hard", "cascades.count=2",
                                                       std::string("cascades.fit=") + fit}));
        std::vector<metrics::ImageF> raw, vis;
        for (int i = 0; i < frames; ++i) {
            raw.push_back(runOnce(t.get(), f.runner, path[size_t(i)]).visibility);
            vis.push_back(aligned(raw.back(), i));
        }
        stats[fit] = metrics::flicker(vis, ref, &ground);
        const metrics::FlickerStats screen = metrics::flicker(raw, refRaw);
        std::printf(
            "[ INFO     ] fit %s: aligned flicker %.6f (reference %.6f), excess %.6f; "
            "screen-space flicker %.6f (reference %.6f), excess %.6f\n",
            fit, stats[fit].technique, stats[fit].reference, stats[fit].excess, screen.technique,
            screen.reference, screen.excess);
    }
    EXPECT_LT(stats["stable"].reference, 1e-4) << "the aligned frames show the same ground";
    // Measured: stable 0 exactly, tight 0.0196.
    EXPECT_LT(stats["stable"].excess, 1e-4);
    EXPECT_GT(stats["tight"].excess, 5e-3);
    EXPECT_GT(stats["tight"].excess, 3.0 * stats["stable"].excess);
}

// Texel density (cascades.stats=true): every pixel with a visible sample reads the number of
// samples sharing its (cascade, texel), so it is a whole number >= 1 there and 0 on empty
// pixels; summing 1 / density over the pixels counts each distinct (cascade, texel) once: a
// whole number, positive and at most the number of covered pixels.
TEST_F(CascadesTest, TexelDensityIsPositiveWhereSamplesAre) {
    Fixture f(device());
    const render::FrameView view = closeView(f);
    const shadow::HostGBuffer gb = f.runner.readHostGBuffer(view);
    for (const char* fit : {"stable", "tight", "samples"}) {
        const CascadesRun r = runCascades(
            device(), f.runner, view,
            {"cascades.stats=true", "cascades.resolution=512", std::string("cascades.fit=") + fit});
        ASSERT_TRUE(r.debug.count("texel_density")) << fit;
        ASSERT_TRUE(r.debug.count("cascade_index")) << fit;
        const metrics::ImageF& density = r.debug.at("texel_density");
        ASSERT_EQ(density.pixelCount(), gb.position.pixelCount());
        size_t covered = 0, badCovered = 0, badEmpty = 0;
        double sum = 0.0, maxDensity = 0.0;
        for (size_t i = 0; i < density.pixelCount(); ++i) {
            const float v = density.data[i];
            if (gb.position.data[i * 4 + 3] > 0.0f) {
                ++covered;
                badCovered += !(std::isfinite(v) && v >= 1.0f && v == std::floor(v));
                if (v >= 1.0f) sum += 1.0 / v;
                maxDensity = std::max(maxDensity, double(v));
            } else {
                badEmpty += v != 0.0f;
            }
        }
        std::printf(
            "[ INFO     ] fit %s: %zu covered pixels, %.3f distinct (cascade, texel), "
            "max density %.0f\n",
            fit, covered, sum, maxDensity);
        EXPECT_GT(covered, density.pixelCount() / 2);
        EXPECT_EQ(badCovered, 0u) << fit;
        EXPECT_EQ(badEmpty, 0u) << fit;
        EXPECT_GT(sum, 0.0) << fit;
        EXPECT_LE(sum, double(covered) + 1e-3) << fit;
        EXPECT_NEAR(sum, std::round(sum), 1e-2) << fit << ": every texel counts once";
    }
}

// The blend band at the far end of cascade c mixes in cascade c + 1's map, which must then
// cover the band's samples. A box top fully shadowed by a floating slab out of view lies in
// cascade 1's band (uniform splits, 4 cascades, camera looking down): the reference is 0 there.
// Case 1: no sample lies in cascade 2 itself, only the band's (which count for it: without
// that it was skipped, its map empty, and the band read "lit": 0.58 on the box top); case 2:
// cascade 2 also holds a second box's samples elsewhere, and fit=samples must fit its map to
// the band's samples too. In neither may the blend read "lit" from a map that never saw the
// box's occluder. Case 3, the default scene from close by: the blend band adds no light leaks
// (false-lit interior pixels within 0.1 % of the same configuration with blend=0) with any
// fit.
TEST_F(CascadesTest, BlendBandLeaksNoLightFromMapsThatMissItsSamples) {
    for (int variant = 0; variant < 2; ++variant) {
        scene::Scene s;
        s.name = "blend band";
        s.materials.push_back({});
        scene::Mesh m;
        m.name = "geometry";
        addQuad(m, {-30, 0, -30}, {-30, 0, 30}, {30, 0, 30}, {30, 0, -30});
        addBox(m, {-1.0f, 0.0f, -1.0f}, {1.0f, 6.1f, 1.0f});  // top at view depth 5.9
        if (variant == 1) addBox(m, {4.0f, 0.0f, 1.5f}, {5.0f, 4.5f, 2.5f});  // cascade 2
        // 20 m up, behind the camera; its shadow covers the first box's top.
        const glm::vec3 c(12.8f, 20.0f, 9.6f);
        addQuad(m, c + glm::vec3(-3, 0, -3), c + glm::vec3(-3, 0, 3), c + glm::vec3(3, 0, 3),
                c + glm::vec3(3, 0, -3));
        s.meshes.push_back(std::move(m));
        render::GpuScene gpuScene(device(), s);
        shadow::FrameRunner runner(device(), gpuScene, 320, 180);
        const render::FrameView view =
            render::FrameView::make(lookDown({0.0, 12.0, 0.0}), sun(kSun), s.origin, 320, 180);
        const metrics::ImageF ref = visibilityOf(device(), runner, view, "reference", {});
        const size_t centre = 90 * 320 + 160;  // on the box's top
        ASSERT_EQ(ref.data[centre], 0.0f) << "the box's top should be in the slab's shadow";
        const std::vector<const char*> fits =
            variant == 0 ? std::vector<const char*>{"stable", "tight", "samples"}
                         : std::vector<const char*>{"samples"};
        for (const char* fit : fits) {
            const std::vector<std::string> sets = {"cascades.splits=uniform", "cascades.count=4",
                                                   "cascades.resolution=512",
                                                   std::string("cascades.fit=") + fit};
            const CascadesRun r = runCascades(device(), runner, view, sets);
            const metrics::VisibilityError e = metrics::compareVisibility(r.visibility, ref);
            std::printf(
                "[ INFO     ] case %d, fit %s: cascade 2 samples %g, box top %.3f "
                "(cascade_index %.3f), interior wrong %.4f (false lit %.4f)\n",
                variant + 1, fit, counter(r, "cascade2_samples"), r.visibility.data[centre],
                r.debug.at("cascade_index").data[centre], e.interior.wrongFraction,
                e.interior.falseLitFraction);
            EXPECT_GT(counter(r, "cascade2_samples"), 0.0) << "the band's samples count for it";
            EXPECT_LT(r.visibility.data[centre], 0.1f) << "case " << variant + 1 << " " << fit;
            EXPECT_LT(e.interior.wrongFraction, 0.01) << "case " << variant + 1 << " " << fit;
        }
    }
    Fixture f(device());
    const render::FrameView view = closeView(f);
    const metrics::ImageF ref = visibilityOf(device(), f.runner, view, "reference", {});
    for (const char* fit : {"stable", "tight", "samples"}) {
        double falseLit[2] = {};
        for (int blend = 0; blend < 2; ++blend) {
            const CascadesRun r =
                runCascades(device(), f.runner, view,
                            {"cascades.splits=uniform", "cascades.resolution=1024",
                             std::string("cascades.fit=") + fit,
                             blend ? "cascades.blend=0.1" : "cascades.blend=0"});
            falseLit[blend] =
                metrics::compareVisibility(r.visibility, ref).interior.falseLitFraction;
        }
        std::printf(
            "[ INFO     ] case 3, fit %s: interior false lit %.4f with the blend band, %.4f "
            "without\n",
            fit, falseLit[1], falseLit[0]);
        EXPECT_LE(falseLit[1], falseLit[0] + 0.001) << "case 3 " << fit;
    }
}

}  // namespace shadowlab::test
