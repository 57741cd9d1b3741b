// The filtered shadow map against the Embree reference: every filter close to the exact answer
// away from shadow edges, error against the antialiased truth falling as the map grows, the
// default biases keeping acne and peter-panning small at grazing light, and bad parameters
// refused with the parameter's name.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/metrics/visibility_error.h"
#include "framework/scene/framing.h"
#include "framework/scene/load.h"
#include "framework/shadow/params.h"
#include "techniques/reference/embree_scene.h"
#include "techniques/reference/reference_tracer.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/render/test_scenes.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

namespace {

// Every value finite and in [0, 1]; returns the number of values that are not.
size_t outOfRange(const metrics::ImageF& v) {
    size_t bad = 0;
    for (float x : v.data) bad += !(std::isfinite(x) && x >= 0.0f && x <= 1.0f);
    return bad;
}

view::Light sunAt(float azimuth, float elevation) {
    return sun({std::cos(azimuth) * std::cos(elevation), -std::sin(elevation),
                std::sin(azimuth) * std::cos(elevation)});
}

}  // namespace

class ShadowMapTest : public GpuTest {};

// Every filter, with either fit, gives finite values in [0, 1] and agrees with the exact answer
// for the G-buffer sample away from the reference's shadow edges: at 2048 texels filtering and
// biases move the shadow boundary by about a texel, which falls inside the edge mask. Bound:
// <= 0.25 % of the interior pixels wrong (measured at most 0.03 % for the depth filters and
// EVSM, all false shadowing; MSM 0.19 % on the spot light, all false lighting: its 16-bit
// moments of the spot's perspective depth, crowded near 1, leak light).
TEST_F(ShadowMapTest, EveryFilterIsCloseToTheReferenceAwayFromEdges) {
    Fixture f(device());
    std::vector<view::Light> lights = {sun({-0.6f, -0.65f, -0.45f}), sun({0.9f, -0.25f, 0.2f}),
                                       defaultSceneSpot()};
    for (size_t i = 0; i < lights.size(); ++i) {
        render::FrameView view = f.view(lights[i]);
        metrics::ImageF ref =
            visibilityOf(device(), f.runner, view, "reference", {"reference.cache=false"});
        size_t shadowedPixels = 0;
        for (float v : ref.data) shadowedPixels += v < 0.5f;
        EXPECT_GT(shadowedPixels, 50u) << "light " << i << ": the view should contain shadows";
        for (const char* filter : {"hard", "pcf2x2", "pcf", "poisson", "evsm", "msm"}) {
            for (const char* fit : {"scene", "samples"}) {
                SCOPED_TRACE("light " + std::to_string(i) + " filter " + filter + " fit " + fit);
                metrics::ImageF v = visibilityOf(
                    device(), f.runner, view, "shadowmap",
                    {std::string("shadowmap.filter=") + filter, std::string("shadowmap.fit=") + fit,
                     "shadowmap.resolution=2048"});
                EXPECT_EQ(outOfRange(v), 0u);
                metrics::VisibilityError e = metrics::compareVisibility(v, ref);
                std::printf(
                    "[ INFO     ] light %zu %-7s fit=%-7s interior wrong %.4f%% (lit %.4f%%, "
                    "shadowed %.4f%%), edge wrong %.3f%%, all MAE %.5f\n",
                    i, filter, fit, 100 * e.interior.wrongFraction,
                    100 * e.interior.falseLitFraction, 100 * e.interior.falseShadowedFraction,
                    100 * e.edge.wrongFraction, e.all.mae);
                EXPECT_LE(e.interior.wrongFraction, 0.0025);
            }
        }
    }
}

// Against the 32-ray truth the map's error falls as the map grows. At 1 spp the error over all
// pixels is set by the G-buffer's one sample (geometric edges, which no map changes), and a
// coarse PCF map's blur even antialiases shadow edges a little: measured at 320x180, from 256 to
// 8192 texels the all-pixel MAE only moves within 0.00108..0.00143 on the default scene (lowest
// at 512, then rising towards the exact sample's 0.00145) and 0.00550..0.00583 on Sponza; at
// 960x540 Sponza's still moves by less than 15 %. So the trend is asserted where the map alone
// decides: on the pixels where the sample's exact answer (the 1 spp reference) equals the truth
// within kWrongThreshold (97-99 % of the pixels); there every difference from the truth is the
// map's. That is measurable at 320x180 already (default scene 3e-4 at 256 texels, 3e-6 at
// 8192), so the test stays small. The step tolerance, 5 % + 2e-5, is scaled to that metric
// (2e-5 of 57,600 pixels is about one pixel fully wrong). The all-pixel MAE must end at the
// exact sample's (within 2 % + 5e-5).
TEST_F(ShadowMapTest, ErrorFallsAsResolutionRises) {
    struct Case {
        std::string name;
        scene::Scene scene;
        view::Light light;
    };
    std::vector<Case> cases;
    cases.push_back({"default scene", app::makeDefaultScene(), sun({-0.6f, -0.65f, -0.45f})});
    const std::filesystem::path sponza =
        std::filesystem::path(SHADOWLAB_SOURCE_DIR) /
        "../shared/assets-external/sponza-intel-lod4/sponza_s_lod4.glb";
    if (std::filesystem::exists(sponza))
        cases.push_back({"sponza", scene::loadScene(sponza), sun({0.2f, -1.0f, 0.15f})});
    else
        std::printf("[ SKIPPED  ] sponza: %s is missing\n", sponza.string().c_str());
    const uint32_t w = 320, h = 180;
    const std::vector<uint32_t> resolutions = {256, 512, 1024, 2048, 4096, 8192};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        render::GpuScene gpuScene(device(), c.scene);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        render::FrameView view = render::FrameView::make(scene::frameCamera(c.scene, float(w) / h),
                                                         c.light, c.scene.origin, w, h);
        metrics::ImageF truth = reference::traceTruth(reference::EmbreeScene(c.scene), view, 32);
        metrics::ImageF exact =
            visibilityOf(device(), runner, view, "reference", {"reference.cache=false"});
        const double exactMae = metrics::compareVisibility(exact, truth).all.mae;
        metrics::PixelMask sampleIsTruth(exact.data.size());
        size_t kept = 0;
        for (size_t i = 0; i < sampleIsTruth.size(); ++i) {
            sampleIsTruth[i] = std::abs(exact.data[i] - truth.data[i]) <= metrics::kWrongThreshold;
            kept += sampleIsTruth[i];
        }
        std::vector<double> all, mapOnly;
        std::string allLine, mapLine;
        for (uint32_t res : resolutions) {
            metrics::ImageF v = visibilityOf(device(), runner, view, "shadowmap",
                                             {"shadowmap.resolution=" + std::to_string(res)});
            EXPECT_EQ(outOfRange(v), 0u) << res;
            all.push_back(metrics::compareVisibility(v, truth).all.mae);
            mapOnly.push_back(metrics::compareVisibility(v, truth, &sampleIsTruth).all.mae);
            char buf[64];
            std::snprintf(buf, sizeof buf, " %u: %.5f", res, all.back());
            allLine += buf;
            std::snprintf(buf, sizeof buf, " %u: %.6f", res, mapOnly.back());
            mapLine += buf;
        }
        std::printf("[ INFO     ] %s: MAE vs 32-ray truth, all pixels:%s (exact 1 spp %.5f)\n",
                    c.name.c_str(), allLine.c_str(), exactMae);
        std::printf(
            "[ INFO     ] %s: MAE vs 32-ray truth where the sample is exact (%zu of %zu "
            "pixels):%s\n",
            c.name.c_str(), kept, sampleIsTruth.size(), mapLine.c_str());
        EXPECT_GT(double(kept), 0.9 * double(sampleIsTruth.size()));
        for (size_t k = 1; k < mapOnly.size(); ++k) {
            EXPECT_LE(mapOnly[k], mapOnly[k - 1] * 1.05 + 2e-5)
                << resolutions[k - 1] << " -> " << resolutions[k];
        }
        EXPECT_LT(mapOnly.back(), 0.6 * mapOnly.front());
        EXPECT_LE(all.back(), exactMae * 1.02 + 5e-5);
    }
}

namespace {

// Bias errors on the ground plane of planeAndBox(), where the 1 spp reference is exact.
struct BiasErrors {
    // Acne: of the plane pixels away from the reference's shadow edges that it says are lit
    // (exactly 1), the fraction the technique darkens by more than kWrongThreshold.
    double acne = 0.0;
    // Peter-panning: of the plane pixels within `band` of the box's base outline that the
    // reference says are shadowed, the fraction the technique says are lit (>= 0.5).
    double peterPanning = 0.0;
    size_t litInterior = 0, contact = 0;  // the two denominators
};

BiasErrors biasErrors(const shadow::HostGBuffer& g, const render::FrameView& view,
                      const metrics::ImageF& ref, const metrics::ImageF& sm, float band) {
    metrics::PixelMask edges = metrics::edgeMask(ref);
    BiasErrors b;
    size_t acne = 0, panned = 0;
    for (size_t i = 0; i < ref.data.size(); ++i) {
        const float* p = &g.position.data[i * 4];
        const float* n = &g.geoNormal.data[i * 3];
        if (p[3] <= 0.0f) continue;  // sky
        // Camera-relative to the scene's local coordinates (reference_tracer.h).
        glm::vec3 local = glm::vec3(p[0], p[1], p[2]) - view.sceneOffset;
        if (std::abs(local.y) > 1e-3f || n[1] < 0.9f) continue;  // not the plane
        if (!edges[i] && ref.data[i] == 1.0f) {
            ++b.litInterior;
            acne += sm.data[i] < 1.0f - float(metrics::kWrongThreshold);
        }
        float m = std::max(std::abs(local.x), std::abs(local.z));  // box: |x|, |z| <= 0.5
        if (m > 0.5f && m <= 0.5f + band && ref.data[i] < 0.5f) {
            ++b.contact;
            panned += sm.data[i] >= 0.5f;
        }
    }
    b.acne = b.litInterior ? double(acne) / double(b.litInterior) : 0.0;
    b.peterPanning = b.contact ? double(panned) / double(b.contact) : 0.0;
    return b;
}

}  // namespace

// A unit box on a 20x20 plane, the sun 2, 5, 10 and 30 degrees above the plane from three
// azimuths: with the default biases (pcf, 2048 texels) few lit plane pixels are darkened
// (acne <= 0.25 %; measured at most 0.05 %) and few shadowed pixels within 0.1 of the box's
// base are lit (peter-panning <= 3 %; measured at most 0.9 %, 3 of 340 pixels). The biases are
// what keeps acne away: with all four off (hard filter) about half the lit plane is shadowed at
// every elevation, and the receiver-plane bias alone removes most of it. And the peter-panning
// count can see a detached shadow: a huge constant bias lifts 20-40 % of those contact pixels.
TEST_F(ShadowMapTest, DefaultBiasesKeepAcneAndPeterPanningSmall) {
    scene::Scene s = planeAndBox();
    const uint32_t w = 320, h = 180;
    render::GpuScene gpuScene(device(), s);
    shadow::FrameRunner runner(device(), gpuScene, w, h);
    view::Camera cam;  // about 4.6 units from the box: a pixel is ~0.02 units on the plane
    cam.position = {2.5, 3.0, 2.5};
    cam.forward = glm::normalize(glm::vec3(-2.5f, -2.7f, -2.5f));
    const float band = 0.1f;  // world units outside the box's base outline
    double worstAcne = 0.0, worstPanning = 0.0;
    for (float elevationDeg : {2.0f, 5.0f, 10.0f, 30.0f}) {
        for (float azimuth : {0.35f, 1.2f, 2.6f}) {
            SCOPED_TRACE("elevation " + std::to_string(elevationDeg) + " azimuth " +
                         std::to_string(azimuth));
            render::FrameView view = render::FrameView::make(
                cam, sunAt(azimuth, glm::radians(elevationDeg)), s.origin, w, h);
            shadow::HostGBuffer g = runner.readHostGBuffer(view);
            metrics::ImageF ref =
                visibilityOf(device(), runner, view, "reference", {"reference.cache=false"});
            BiasErrors d = biasErrors(g, view, ref,
                                      visibilityOf(device(), runner, view, "shadowmap", {}), band);
            BiasErrors none =
                biasErrors(g, view, ref,
                           visibilityOf(device(), runner, view, "shadowmap",
                                        {"shadowmap.filter=hard", "shadowmap.bias_constant=0",
                                         "shadowmap.bias_slope=0", "shadowmap.normal_offset=0",
                                         "shadowmap.receiver_plane=false"}),
                           band);
            // The receiver-plane bias takes the slope's part: with only a small constant bias
            // (hard filter) grazing receivers have acne, which the plane bias removes. Alone it
            // would turn acne into coin tosses: each tap then compares the plane's depth with
            // the same plane's rasterised depth.
            auto smallConstant = [&](bool plane) {
                return biasErrors(
                    g, view, ref,
                    visibilityOf(
                        device(), runner, view, "shadowmap",
                        {"shadowmap.filter=hard", "shadowmap.bias_constant=64",
                         "shadowmap.bias_slope=0", "shadowmap.normal_offset=0",
                         std::string("shadowmap.receiver_plane=") + (plane ? "true" : "false")}),
                    band);
            };
            BiasErrors constantOnly = smallConstant(false), plane = smallConstant(true);
            BiasErrors lifted = biasErrors(
                g, view, ref,
                visibilityOf(device(), runner, view, "shadowmap", {"shadowmap.bias_constant=1e6"}),
                band);
            std::printf(
                "[ INFO     ] sun %4.1f deg az %.2f: defaults acne %.4f%% of %zu, peter-panning "
                "%.3f%% of %zu; no bias (hard) acne %.3f%%; small constant %.3f%%, with receiver "
                "plane %.3f%%; bias_constant=1e6 peter-panning %.2f%%\n",
                elevationDeg, azimuth, 100 * d.acne, d.litInterior, 100 * d.peterPanning, d.contact,
                100 * none.acne, 100 * constantOnly.acne, 100 * plane.acne,
                100 * lifted.peterPanning);
            EXPECT_GT(d.litInterior, 10000u);
            EXPECT_GT(d.contact, 100u);
            worstAcne = std::max(worstAcne, d.acne);
            worstPanning = std::max(worstPanning, d.peterPanning);
            EXPECT_LE(d.acne, 0.0025);
            EXPECT_LE(d.peterPanning, 0.03);
            EXPECT_GT(none.acne, 0.1);
            EXPECT_GT(none.acne, 10.0 * d.acne);
            EXPECT_GT(lifted.peterPanning, 0.1);
            EXPECT_LE(plane.acne, 0.2 * constantOnly.acne + 1e-4);
        }
    }
    std::printf("[ INFO     ] worst with defaults: acne %.4f%%, peter-panning %.3f%%\n",
                100 * worstAcne, 100 * worstPanning);
}

// Out-of-range parameters are refused when assigned; a map the device or the technique's
// memory limit cannot hold is refused when the frame is built, naming the parameter.
// shadowmap.stats: per pixel, the number of visible samples in its texel (the IZB list
// length's twin). Covered pixels hold whole counts >= 1, background 0, and the counts add up:
// summing 1 / count over the covered pixels gives each non-empty texel once.
TEST_F(ShadowMapTest, TexelDensityCountsEverySampleOnce) {
    Fixture f(device(), 320, 180);
    render::FrameView view = f.view(sun({-0.6f, -0.65f, -0.45f}));
    for (const char* fit : {"scene", "samples"}) {
        shadow::ParamSet p = shadow::Registry::instance().defaults("shadowmap");
        for (const std::string& s :
             {std::string("shadowmap.stats=true"), std::string("shadowmap.resolution=256"),
              std::string("shadowmap.fit=") + fit})
            p.assign(s);
        auto t = shadow::Registry::instance().get("shadowmap").create(device(), p);
        shadow::FrameOutputs out;
        out.gbuffer = out.debug = true;
        const shadow::FrameResult r = f.runner.run(view, t.get(), out);
        ASSERT_EQ(r.debugImages.size(), 1u) << fit;
        ASSERT_EQ(r.debugImages[0].first, "texel_density");
        const metrics::ImageF& density = r.debugImages[0].second;
        size_t covered = 0, bad = 0;
        double texels = 0.0, densest = 0.0;
        for (size_t i = 0; i < density.pixelCount(); ++i) {
            const float v = density.data[i];
            if (r.gbuffer.data[i * 8 + 3] > 0.0f) {
                ++covered;
                bad += !(std::isfinite(v) && v >= 1.0f && v == std::floor(v));
                if (v >= 1.0f) texels += 1.0 / v;
                densest = std::max(densest, double(v));
            } else {
                bad += v != 0.0f;
            }
        }
        EXPECT_EQ(bad, 0u) << fit;
        EXPECT_GT(covered, density.pixelCount() / 20) << fit;
        EXPECT_NEAR(texels, std::round(texels), 1e-2) << fit << ": every texel counts once";
        EXPECT_LT(texels, double(covered)) << fit << ": some texels hold several samples";
        EXPECT_GT(densest, 1.0) << fit;
        std::printf("[ INFO     ] fit %s: %zu samples in %.0f texels, densest %.0f\n", fit, covered,
                    texels, densest);
    }
}

TEST_F(ShadowMapTest, BadParametersAreRefused) {
    shadow::ParamSet p = shadow::Registry::instance().defaults("shadowmap");
    EXPECT_THROW(p.assign("shadowmap.kernel=1"), shadow::ParamError);
    EXPECT_THROW(p.assign("shadowmap.resolution=100"), shadow::ParamError);
    EXPECT_THROW(p.assign("shadowmap.filter=foo"), shadow::ParamError);

    Fixture f(device(), 64, 36);
    render::FrameView view = f.view(sun({-0.6f, -0.65f, -0.45f}));
    auto expectRefusal = [&](const std::vector<std::string>& sets) {
        try {
            visibilityOf(device(), f.runner, view, "shadowmap", sets);
            ADD_FAILURE() << "expected a refusal for " << sets.back();
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("shadowmap.resolution"), std::string::npos)
                << e.what();
        }
    };
    const uint32_t limit = device().features().maxImageDimension2D;
    if (limit < 16384)
        expectRefusal({"shadowmap.resolution=16384"});
    else
        std::printf("[ SKIPPED  ] the device takes 16384 texels per side (limit %u)\n", limit);
    // EVSM at 16384: 16384^2 texels * (4 depth + 3 * 16 moments) bytes = 13 GiB, refused where
    // that exceeds three quarters of the largest device-local heap (lavapipe's is 2 GiB).
    const VkPhysicalDeviceMemoryProperties& mem = device().memoryProperties();
    VkDeviceSize heap = 0;
    for (uint32_t i = 0; i < mem.memoryHeapCount; ++i)
        if (mem.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            heap = std::max(heap, mem.memoryHeaps[i].size);
    if (16384ull * 16384ull * 52ull > heap / 4 * 3)
        expectRefusal({"shadowmap.filter=evsm", "shadowmap.resolution=16384"});
    else
        std::printf("[ SKIPPED  ] the device holds 13 GiB of EVSM maps\n");
}

}  // namespace shadowlab::test
