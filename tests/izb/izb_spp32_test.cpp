// IZB at 32 samples per pixel against Embree tracing the same 32 footprint samples: every bit
// equal away from shadow edges, few bits differing at edges, no light leaking under a closed
// box, and less error than 1 spp against the supersampled truth.

#include <bit>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "framework/metrics/visibility_error.h"
#include "framework/scene/load.h"
#include "framework/scene/procedural.h"
#include "techniques/reference/embree_scene.h"
#include "techniques/reference/reference_tracer.h"
#include "tests/external_assets.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/izb/izb_masks.h"
#include "tests/render/test_scenes.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

namespace {

// The third-party test scenes of the 1 spp issue (tests/external_assets.h: none without the
// folder, a failure when it lacks one).
std::vector<std::pair<std::string, scene::Scene>> realScenes() {
    std::vector<std::pair<std::string, scene::Scene>> out;
    for (const char* file :
         {"stanford-bunny/stanford-bunny.obj", "sponza-intel-lod4/sponza_s_lod4.glb",
          "sd-macross-city-diorama/scene.gltf", "vino-scooter/scene.gltf"}) {
        if (const auto path = externalAsset(file)) out.emplace_back(file, scene::loadScene(*path));
    }
    return out;
}

// Interior pixels (away from the reference's shadow edges) agree on every bit; at edges at most
// kMaxEdgeBits bits differ per view (measured: at most 5, on the generators; 0 on the real
// scenes and the default scene). A boundary shifted by half a pixel moves thousands.
constexpr size_t kMaxEdgeBits = 8;

void expectSameBits(const Masks& izb, const Masks& ref, const std::string& what) {
    const BitErrors e = compareBits(izb, ref);
    std::printf("[ INFO     ] %s: %s\n", what.c_str(), testing::PrintToString(e).c_str());
    // At least 16 pixels' worth: the bunny's self-shadows alone give ~900 bits at 240x135.
    EXPECT_GT(e.shadowedBits, 512u) << what << ": the view should contain shadows";
    EXPECT_EQ(e.interiorWrongPixels, 0u) << what;
    EXPECT_LE(e.edgeBits, kMaxEdgeBits) << what;
}

}  // namespace

class IzbSpp32Test : public GpuTest {};

TEST_F(IzbSpp32Test, EveryBitMatchesTheReferenceOnTheDefaultScene) {
    Fixture f(device());
    std::vector<view::Light> lights = {sun({-0.6f, -0.65f, -0.45f}), sun({0.9f, -0.25f, 0.2f}),
                                       sun({0.0f, -1.0f, 0.0f})};
    lights.push_back(defaultSceneSpot());
    for (size_t i = 0; i < lights.size(); ++i) {
        render::FrameView view = f.view(lights[i]);
        Masks exact = izbMasks(device(), f.runner, view);
        expectSameBits(exact, referenceMasks(f.runner, f.scene, view),
                       "light " + std::to_string(i));
        // The approximate insertion (with its one-texel dilation) meets every triangle the
        // exact insertion meets: the same bits.
        EXPECT_EQ(izbMasks(device(), f.runner, view, {"izb.insert=approx"}).bits, exact.bits)
            << "light " << i;
    }
}

TEST_F(IzbSpp32Test, EveryBitMatchesTheReferenceOnGeneratorsAndRealScenes) {
    std::vector<std::pair<std::string, scene::Scene>> scenes;
    for (const char* type : {"wires", "grassField", "hairball"}) {
        scene::ProceduralParams params;
        params.seed = 7;
        params.triangleBudget = 40000;
        scenes.emplace_back(type, scene::makeProcedural(type, params));
    }
    for (auto& [file, s] : realScenes()) scenes.emplace_back(file, std::move(s));
    for (const auto& [name, s] : scenes) {
        const uint32_t w = 240, h = 135;
        render::GpuScene gpuScene(device(), s);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        view::Camera cam = scene::frameCamera(s, float(w) / h);
        for (glm::vec3 dir : {glm::vec3(-0.5f, -0.7f, -0.4f), glm::vec3(0.6f, -0.45f, 0.3f)}) {
            render::FrameView view = render::FrameView::make(cam, sun(dir), s.origin, w, h);
            Masks exact = izbMasks(device(), runner, view);
            expectSameBits(exact, referenceMasks(runner, s, view),
                           name + " sun " + std::to_string(dir.x));
            EXPECT_EQ(izbMasks(device(), runner, view, {"izb.insert=approx"}).bits, exact.bits)
                << name << " sun " << dir.x << ": approximate insertion";
        }
    }
}

// A closed box over a plane: under it, no sample may see the light, from any direction.
TEST_F(IzbSpp32Test, ClosedBoxLeaksNoLight) {
    scene::Scene s = planeAndBox();
    const uint32_t w = 320, h = 180;
    render::GpuScene gpuScene(device(), s);
    shadow::FrameRunner runner(device(), gpuScene, w, h);
    view::Camera cam;  // close to the unit box, so its shadows fill much of the view
    cam.position = {2.5, 2.5, 2.5};
    cam.forward = glm::normalize(glm::vec3(-2.5f, -2.2f, -2.5f));
    size_t fullTotal = 0;
    for (int i = 0; i < 8; ++i) {
        float a = 0.785f * float(i), elevation = 0.35f + 0.08f * float(i);
        glm::vec3 dir(std::cos(a) * std::cos(elevation), -std::sin(elevation),
                      std::sin(a) * std::cos(elevation));
        render::FrameView view = render::FrameView::make(cam, sun(dir), s.origin, w, h);
        Masks ref = referenceMasks(runner, s, view);
        Masks izb = izbMasks(device(), runner, view);
        size_t full = 0, leaks = 0;
        for (size_t p = 0; p < ref.bits.size(); ++p) {
            if (ref.bits[p] != 0xffffffffu) continue;
            ++full;
            leaks += std::popcount(~izb.bits[p]);
        }
        fullTotal += full;
        EXPECT_EQ(leaks, 0u) << "direction " << i << " (" << full << " fully shadowed pixels)";
    }
    // Some directions cast the shadow behind the box, out of view; together there must be many.
    EXPECT_GT(fullTotal, 3000u);
}

// Against the 32-ray truth, 32 footprint samples beat one sample per pixel on every test scene
// (with footprints clipped at creases: unclipped, the ground's tangent plane ran under the
// boxes' lit sides and lost to 1 spp on the default scene), and by far on sub-pixel occluders.
TEST_F(IzbSpp32Test, LessErrorThanOneSampleAgainstTheTruth) {
    struct Case {
        std::string name;
        scene::Scene scene;
        double factor;  // 32 spp error must be below factor x the 1 spp error
    };
    std::vector<Case> cases;
    for (const char* type : {"groundWithBoxes", "hairball", "wires", "grassField"}) {
        bool subPixel = std::string(type) == "wires" || std::string(type) == "grassField";
        cases.push_back({type, GeneratedView::generate(type, 3, 40000), subPixel ? 0.6 : 1.0});
    }
    for (auto& [file, s] : realScenes()) cases.push_back({file, std::move(s), 1.0});
    for (const Case& c : cases) {
        const uint32_t w = 240, h = 135;
        render::GpuScene gpuScene(device(), c.scene);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        view::Camera cam = scene::frameCamera(c.scene, float(w) / h);
        render::FrameView view =
            render::FrameView::make(cam, sun({-0.5f, -0.7f, -0.4f}), c.scene.origin, w, h);
        reference::EmbreeScene es(c.scene);
        metrics::ImageF truth = reference::traceTruth(es, view, 32);
        double e1 =
            metrics::compareVisibility(visibilityOf(device(), runner, view, "izb", {}), truth)
                .all.mae;
        double e32 =
            metrics::compareVisibility(izbMasks(device(), runner, view).visibility, truth).all.mae;
        std::printf("[ INFO     ] %s: MAE vs truth: 1 spp %.5f, 32 spp %.5f (%.2fx)\n",
                    c.name.c_str(), e1, e32, e32 / e1);
        EXPECT_LT(e32, c.factor * e1) << c.name << ": 1 spp MAE " << e1 << ", 32 spp " << e32;
    }
}

// The table-driven coverage is approximate: its extra error against the same samples is
// measured and printed, and bounded.
TEST_F(IzbSpp32Test, LutCoverageErrorIsMeasured) {
    const std::map<std::string, size_t> kMaxLutBits = {{"groundWithBoxes", 60}, {"wires", 4000}};
    for (const char* type : {"groundWithBoxes", "wires"}) {
        GeneratedView g(device(), type, 3, 40000, {-0.5f, -0.7f, -0.4f}, 240, 135);
        const scene::Scene& s = g.scene;
        shadow::FrameRunner& runner = g.runner;
        const render::FrameView& view = g.view;
        Masks ref = referenceMasks(runner, s, view);
        Masks exact = izbMasks(device(), runner, view);
        Masks lut = izbMasks(device(), runner, view, {"izb.coverage=lut"});
        metrics::PixelMask edges = metrics::edgeMask(ref.visibility);
        size_t exactBits = 0, lutBits = 0, lutInteriorPixels = 0, shadowedBits = 0;
        for (size_t i = 0; i < ref.bits.size(); ++i) {
            exactBits += std::popcount(exact.bits[i] ^ ref.bits[i]);
            lutBits += std::popcount(lut.bits[i] ^ ref.bits[i]);
            shadowedBits += std::popcount(ref.bits[i]);
            lutInteriorPixels += !edges[i] && lut.bits[i] != ref.bits[i];
        }
        reference::EmbreeScene es(s);
        metrics::ImageF truth = reference::traceTruth(es, view, 32);
        double eOne =
            metrics::compareVisibility(visibilityOf(device(), runner, view, "izb", {}), truth)
                .all.mae;
        double eExact = metrics::compareVisibility(exact.visibility, truth).all.mae;
        double eLut = metrics::compareVisibility(lut.visibility, truth).all.mae;
        std::printf(
            "[ INFO     ] %s: bits differing from Embree: exact %zu, lut %zu (of %zu "
            "shadowed); lut interior pixels differing %zu; MAE vs truth: 1 spp %.5f, "
            "exact %.5f, lut %.5f\n",
            type, exactBits, lutBits, shadowedBits, lutInteriorPixels, eOne, eExact, eLut);
        // Each line is quantised to 1/32 of the footprint's diagonal: thin occluders (wires)
        // lose or gain several bits per pixel, but whole-pixel errors stay at edges and the
        // error against the truth stays close to the exact mode's.
        EXPECT_LE(lutInteriorPixels, 4u) << type;  // measured 1 and 2 pixels
        // The bits the LUT gets wrong, bounded at what it is measured to get wrong (43 and 3702
        // of 1358 and 4769 shadowed bits: each line quantised to 1/32 of the footprint).
        EXPECT_LE(lutBits, kMaxLutBits.at(type)) << type;
        EXPECT_LE(exactBits, kMaxEdgeBits) << type;
        EXPECT_LE(eLut, 1.5 * eExact + 1e-4) << type;
    }
}

// A grid far finer than the pixels puts each footprint in hundreds of texels, far beyond the
// first frame's pool of 4 nodes per pixel: that frame counts its overflows, the next frame's
// pool holds what the first asked for, and its masks are exact again.
TEST_F(IzbSpp32Test, NodePoolGrowsAfterAFrameThatOverflowed) {
    Fixture f(device(), 128, 72);
    const render::FrameView view = f.view(sun({-0.6f, -0.65f, -0.45f}));
    shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
    p.assign("izb.spp=32");
    p.assign("izb.grid=2048");
    auto izb = shadow::Registry::instance().get("izb").create(device(), p);
    shadow::FrameOutputs out;
    out.visibility = out.debug = true;
    const shadow::FrameResult first = f.runner.run(view, izb.get(), out);
    const double pixels = 128.0 * 72.0;
    EXPECT_EQ(first.counters.at("pool_nodes"), 4 * pixels);
    EXPECT_GT(first.counters.at("samples_inserted"), 4 * pixels);
    EXPECT_GT(first.counters.at("insertion_overflows"), 0.0);
    const shadow::FrameResult second = f.runner.run(view, izb.get(), out);
    EXPECT_GE(second.counters.at("pool_nodes"), first.counters.at("samples_inserted"));
    expectSameBits(masksOf(second), referenceMasks(f.runner, f.scene, view), "grown pool");
}

TEST_F(IzbSpp32Test, CompactLayoutIsRefused) {
    shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
    p.assign("izb.spp=32");
    p.assign("izb.layout=compact");
    EXPECT_THROW(shadow::Registry::instance().get("izb").create(device(), p),
                 std::invalid_argument);
}

}  // namespace shadowlab::test
