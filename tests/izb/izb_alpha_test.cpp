// Alpha-tested occluders on the GPU path: the IZB (izb_alpha.glsl, every layout and path, 1 and
// 32 spp) against the Embree reference (its filter functions) on the same G-buffer (which
// discards the holes itself), on the generated checker card, hedge and chain-link fence; and
// the holes' effect measured: a checkerboard card's shadow keeps half of an opaque card's.

#include <bit>

#include <gtest/gtest.h>

#include "framework/metrics/visibility_error.h"
#include "framework/render/gpu_scene.h"
#include "framework/scene/framing.h"
#include "framework/scene/load.h"
#include "framework/scene/procedural.h"
#include "framework/shadow/frame_runner.h"
#include "tests/external_assets.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/izb/izb_masks.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

namespace {

// The opaque-scene bounds (izb_test.cpp, izb_spp32_test.cpp), held here too: alpha edges are
// edges like any other.
constexpr size_t kMaxEdgeWrongPixels = 2;
constexpr size_t kMaxEdgeBits = 8;

size_t shadowedPixels(const metrics::ImageF& v) {
    size_t n = 0;
    for (float x : v.data) n += x < 0.5f;
    return n;
}

struct AlphaScene {
    const char* type;
    scene::Scene scene;
};

std::vector<AlphaScene> alphaScenes() {
    std::vector<AlphaScene> out;
    for (const char* type : {"checkerCard", "hedge", "chainLinkFence"}) {
        scene::ProceduralParams p;
        p.seed = 3;
        out.push_back({type, scene::makeProcedural(type, p)});
    }
    return out;
}

std::vector<view::Light> lightsFor(const scene::Scene& s) {
    view::Light spot;
    spot.type = view::LightType::Spot;
    const scene::Bounds b = s.bounds();
    spot.position = glm::dvec3(b.center() + glm::vec3(0.3f, 1.5f, 0.4f) * glm::length(b.extent()));
    spot.direction = glm::normalize(b.center() - glm::vec3(spot.position));
    spot.coneAngle = 0.6f;
    return {sun({-0.5f, -0.8f, -0.3f}), sun({0.6f, -0.45f, 0.4f}), spot};
}

}  // namespace

class IzbAlphaTest : public GpuTest {};

TEST_F(IzbAlphaTest, MatchesTheReferenceThroughAlphaHolesAtOneSample) {
    for (AlphaScene& a : alphaScenes()) {
        ASSERT_TRUE(a.scene.hasAlphaMasked()) << a.type;
        const uint32_t w = 320, h = 180;
        render::GpuScene gpuScene(device(), a.scene);
        ASSERT_NE(gpuScene.alpha(), nullptr);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        const view::Camera cam = scene::frameCamera(a.scene, float(w) / h);
        for (const view::Light& light : lightsFor(a.scene)) {
            const render::FrameView view =
                render::FrameView::make(cam, light, a.scene.origin, w, h);
            const metrics::ImageF ref =
                visibilityOf(device(), runner, view, "reference", {"reference.cache=false"});
            const metrics::ImageF izb = visibilityOf(device(), runner, view, "izb", {});
            const metrics::VisibilityError e = metrics::compareVisibility(izb, ref);
            std::printf("[ INFO     ] %s: shadowed %zu, interior wrong %zu, edge wrong %zu\n",
                        a.type, shadowedPixels(ref), e.interior.wrongPixels, e.edge.wrongPixels);
            EXPECT_GT(shadowedPixels(ref), 40u) << a.type;  // the fewest: the fence, 52
            EXPECT_EQ(e.interior.wrongPixels, 0u) << a.type;
            EXPECT_LE(e.edge.wrongPixels, kMaxEdgeWrongPixels) << a.type;
            for (const char* variant : {"izb.layout=compact", "izb.conservative=bbox"})
                EXPECT_EQ(visibilityOf(device(), runner, view, "izb", {variant}).data, izb.data)
                    << a.type << " " << variant;
        }
    }
}

TEST_F(IzbAlphaTest, EveryBitMatchesTheReferenceThroughAlphaHoles) {
    for (AlphaScene& a : alphaScenes()) {
        const uint32_t w = 240, h = 135;
        render::GpuScene gpuScene(device(), a.scene);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        const view::Camera cam = scene::frameCamera(a.scene, float(w) / h);
        for (const view::Light& light : lightsFor(a.scene)) {
            const render::FrameView view =
                render::FrameView::make(cam, light, a.scene.origin, w, h);
            const Masks ref = referenceMasks(runner, a.scene, view);
            for (const char* variant : {"izb.conservative=geometry", "izb.conservative=bbox"}) {
                const BitErrors e = compareBits(izbMasks(device(), runner, view, {variant}), ref);
                std::printf("[ INFO     ] %s %s: %s\n", a.type, variant,
                            testing::PrintToString(e).c_str());
                EXPECT_GT(e.shadowedBits, 512u) << a.type;
                EXPECT_EQ(e.interiorWrongPixels, 0u) << a.type << " " << variant;
                EXPECT_LE(e.edgeBits, kMaxEdgeBits) << a.type << " " << variant;
            }
        }
    }
}

// Every shipped view with alpha-tested occluders (assets/scenes; the lamp and the scooter only
// where their scene files reach the third-party scenes), with its own camera and light: exact
// at 1 and 32 spp.
TEST_F(IzbAlphaTest, ShippedAlphaViewsMatchTheReferenceAtOneAndThirtyTwoSamples) {
    std::vector<std::string> names = {"foliage", "fence", "foliage_dueling", "foliage_motion"};
    if (sceneFilesReachExternalAssets())
        names.insert(names.end(), {"lamp", "scooter"});
    else
        std::printf(
            "[ SKIPPED  ] lamp, scooter: no ../shared/assets-external beside the checkout\n");
    for (const std::string& name : names) {
        const scene::Scene s = scene::loadScene(std::filesystem::path(SHADOWLAB_SOURCE_DIR) /
                                                "assets/scenes" / (name + ".json"));
        ASSERT_TRUE(s.hasAlphaMasked()) << name;
        ASSERT_TRUE(s.camera.has_value()) << name;
        const uint32_t w = 320, h = 180;
        render::GpuScene gpuScene(device(), s);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        const render::FrameView view =
            render::FrameView::make(*s.camera, s.lights.at(0), s.origin, w, h);
        const metrics::ImageF ref =
            visibilityOf(device(), runner, view, "reference", {"reference.cache=false"});
        const metrics::VisibilityError e =
            metrics::compareVisibility(visibilityOf(device(), runner, view, "izb", {}), ref);
        const BitErrors bits =
            compareBits(izbMasks(device(), runner, view), referenceMasks(runner, s, view));
        std::printf("[ INFO     ] %s: shadowed %zu, 1 spp wrong %zu/%zu, 32 spp %s\n", name.c_str(),
                    shadowedPixels(ref), e.interior.wrongPixels, e.edge.wrongPixels,
                    testing::PrintToString(bits).c_str());
        EXPECT_GT(shadowedPixels(ref), 100u) << name;
        EXPECT_EQ(e.interior.wrongPixels, 0u) << name;
        EXPECT_LE(e.edge.wrongPixels, kMaxEdgeWrongPixels) << name;
        EXPECT_EQ(bits.interiorWrongPixels, 0u) << name;
        EXPECT_LE(bits.edgeBits, kMaxEdgeBits) << name;
    }
}

// The checker card (4 x 4 squares) under a slanting sun: its shadow on the ground is the
// checkerboard, half the card's area, and the same card made opaque shadows all of it. Every
// technique that alpha-tests (the reference, the IZB, the shadow map, the cascades) keeps about
// half; the pixel counts differ only by the squares' edges.
TEST_F(IzbAlphaTest, CheckerCardShadowKeepsHalfOfAnOpaqueCardsShadow) {
    scene::Scene checker = scene::makeProcedural("checkerCard", {});
    scene::Scene opaque = checker;
    for (scene::Material& m : opaque.materials) m.alphaMode = scene::AlphaMode::Opaque;
    const uint32_t w = 320, h = 180;
    // The sun slants along -z, so the shadow falls 2.5 m beyond the card (z in [-3.5, -1.5]),
    // seen from the far side where the card hides none of it.
    view::Camera cam;
    cam.position = {0.0, 5.0, -7.0};
    cam.forward = glm::normalize(glm::vec3(0.0f, -5.0f, 4.5f));
    cam.up = glm::normalize(glm::cross(glm::cross(cam.forward, glm::vec3(0, 1, 0)), cam.forward));
    const view::Light light = sun({0.0f, -1.0f, -2.5f});
    auto shadowed = [&](scene::Scene& s, const char* technique) {
        render::GpuScene gpuScene(device(), s);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        const render::FrameView view = render::FrameView::make(cam, light, s.origin, w, h);
        return shadowedPixels(visibilityOf(device(), runner, view, technique,
                                           std::string(technique) == "reference"
                                               ? std::vector<std::string>{"reference.cache=false"}
                                               : std::vector<std::string>{}));
    };
    const size_t full = shadowed(opaque, "reference");
    ASSERT_GT(full, 1500u);  // measured 1960
    for (const char* technique : {"reference", "izb", "shadowmap", "cascades"}) {
        const double kept = double(shadowed(checker, technique)) / double(full);
        std::printf("[ INFO     ] %s keeps %.3f of the opaque card's %zu shadowed pixels\n",
                    technique, kept, full);
        EXPECT_NEAR(kept, 0.5, 0.02) << technique;  // measured 0.500 (exact) to 0.510 (maps)
    }
}

// 32 spp, exact mode, close enough to the checker card that a pixel's footprint crosses it
// within a few texels: every bit as the reference's, under the slanting sun and a sun along the
// squares' diagonal.
TEST_F(IzbAlphaTest, CheckerCardCloseUpAtThirtyTwoSamplesMatchesTheReference) {
    const scene::Scene checker = scene::makeProcedural("checkerCard", {});
    const uint32_t w = 320, h = 180;
    view::Camera cam;
    cam.position = {0.0, 5.0, -7.0};
    cam.forward = glm::normalize(glm::vec3(0.0f, -5.0f, 4.5f));
    cam.up = glm::normalize(glm::cross(glm::cross(cam.forward, glm::vec3(0, 1, 0)), cam.forward));
    render::GpuScene gpuScene(device(), checker);
    shadow::FrameRunner runner(device(), gpuScene, w, h);
    for (glm::vec3 dir : {glm::vec3(0.0f, -1.0f, -2.5f), glm::vec3(0.7f, -1.0f, -2.0f)}) {
        const render::FrameView view = render::FrameView::make(cam, sun(dir), checker.origin, w, h);
        const BitErrors e =
            compareBits(izbMasks(device(), runner, view), referenceMasks(runner, checker, view));
        std::printf("[ INFO     ] %s\n", testing::PrintToString(e).c_str());
        EXPECT_GT(e.shadowedBits, 20000u);
        EXPECT_EQ(e.interiorWrongPixels, 0u);
        EXPECT_LE(e.edgeBits, kMaxEdgeBits);
    }
}

// izb.alpha = fragment, the paper's cheap mode: one alpha lookup per light-space texel, so a
// texel a leaf's outline crosses is all hole or all leaf. Its wrong pixels lie in a band along
// the outlines' shadows about a texel wide: doubling the grid should about halve them (measured
// on the hedge under its three lights, 320x180: 444, 253, 153 wrong pixels at grids 256, 512,
// 1024, ratios 1.75 and 1.65; the pixel grid keeps them under 2). The exact mode stays exact at
// every grid, and at 32 spp the fragment mode's wrong bits shrink too.
TEST_F(IzbAlphaTest, FragmentModeAliasesHolesAtTheGridsResolution) {
    scene::ProceduralParams params;
    params.seed = 3;
    const scene::Scene hedge = scene::makeProcedural("hedge", params);
    const uint32_t w = 320, h = 180;
    render::GpuScene gpuScene(device(), hedge);
    shadow::FrameRunner runner(device(), gpuScene, w, h);
    const view::Camera cam = scene::frameCamera(hedge, float(w) / h);
    const int grids[] = {256, 512, 1024};
    size_t wrong[3] = {}, wrongBits[3] = {};
    for (const view::Light& light : lightsFor(hedge)) {
        const render::FrameView view = render::FrameView::make(cam, light, hedge.origin, w, h);
        const metrics::ImageF ref =
            visibilityOf(device(), runner, view, "reference", {"reference.cache=false"});
        const Masks refMasks = referenceMasks(runner, hedge, view);
        for (int i = 0; i < 3; ++i) {
            const std::string g = "izb.grid=" + std::to_string(grids[i]);
            const metrics::ImageF fragmentImage =
                visibilityOf(device(), runner, view, "izb", {g, "izb.alpha=fragment"});
            const metrics::VisibilityError fragment =
                metrics::compareVisibility(fragmentImage, ref);
            if (grids[i] == 512) {  // the other layout and the counting variant agree
                for (const char* variant : {"izb.layout=compact", "izb.work=true"})
                    EXPECT_EQ(visibilityOf(device(), runner, view, "izb",
                                           {g, "izb.alpha=fragment", variant})
                                  .data,
                              fragmentImage.data)
                        << variant;
            }
            const metrics::VisibilityError exact =
                metrics::compareVisibility(visibilityOf(device(), runner, view, "izb", {g}), ref);
            EXPECT_EQ(exact.interior.wrongPixels, 0u) << g;
            EXPECT_LE(exact.edge.wrongPixels, kMaxEdgeWrongPixels) << g;
            wrong[i] += fragment.interior.wrongPixels + fragment.edge.wrongPixels;
            if (grids[i] > 512) continue;  // 32 spp at 1024: a first frame overflows its pool
            const Masks bits = izbMasks(device(), runner, view, {g, "izb.alpha=fragment"});
            ASSERT_EQ(bits.bits.size(), refMasks.bits.size());
            for (size_t k = 0; k < bits.bits.size(); ++k)
                wrongBits[i] += std::popcount(bits.bits[k] ^ refMasks.bits[k]);
        }
    }
    for (int i = 0; i < 3; ++i)
        std::printf("[ INFO     ] grid %d: fragment mode wrong pixels %zu, at 32 spp bits %zu\n",
                    grids[i], wrong[i], wrongBits[i]);  // 32 spp: grids up to 512
    for (int i = 1; i < 3; ++i) {
        EXPECT_GT(wrong[i], 0u);  // aliased at every grid
        const double ratio = double(wrong[i - 1]) / double(wrong[i]);
        EXPECT_GT(ratio, 1.3) << grids[i];
        EXPECT_LT(ratio, 2.5) << grids[i];
    }
    // 32 spp: measured 11618 and 9273 wrong bits at 256 and 512 (ratio 1.25: a pixel's
    // footprint is about a texel wide at 512, so the band shrinks less than at 1 spp).
    EXPECT_GT(wrongBits[1], 0u);
    EXPECT_GT(double(wrongBits[0]) / double(std::max<size_t>(wrongBits[1], 1)), 1.1);
}

}  // namespace shadowlab::test
