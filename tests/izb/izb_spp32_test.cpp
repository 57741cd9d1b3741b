// IZB at 32 samples per pixel against Embree tracing the same 32 footprint samples: every bit
// equal away from shadow edges, few bits differing at edges, no light leaking under a closed
// box, and less error than 1 spp against the supersampled truth.

#include <bit>
#include <filesystem>

#include <gtest/gtest.h>

#include "framework/metrics/visibility_error.h"
#include "framework/scene/load.h"
#include "framework/scene/procedural.h"
#include "techniques/reference/embree_scene.h"
#include "techniques/reference/reference_tracer.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/render/test_scenes.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

namespace {

struct Masks {
    std::vector<uint32_t> bits;
    metrics::ImageF visibility;
};

Masks izbMasks(gpu::Device& device, shadow::FrameRunner& runner, const render::FrameView& view,
               std::vector<std::string> sets = {}) {
    shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
    p.assign("izb.spp=32");
    for (const std::string& s : sets) p.assign(s);
    auto izb = shadow::Registry::instance().get("izb").create(device, p);
    shadow::FrameOutputs out;
    out.visibility = out.debug = true;
    shadow::FrameResult r = runner.run(view, izb.get(), out);
    EXPECT_EQ(r.counters.at("insertion_overflows"), 0.0);
    const metrics::ImageF* low = nullptr;
    const metrics::ImageF* high = nullptr;
    for (const auto& [name, image] : r.debugImages) {
        if (name == "mask_low") low = &image;
        if (name == "mask_high") high = &image;
    }
    Masks m;
    if (!low || !high) {
        ADD_FAILURE() << "no mask images";
        return m;
    }
    m.bits.resize(low->data.size());
    for (size_t i = 0; i < m.bits.size(); ++i)
        m.bits[i] = uint32_t(low->data[i]) | (uint32_t(high->data[i]) << 16);
    m.visibility = std::move(r.visibility);
    return m;
}

// The third-party test scenes of the 1 spp issue, by path (missing ones are left out: a
// checkout without ../shared still passes).
std::vector<std::pair<std::string, scene::Scene>> realScenes() {
    const std::filesystem::path root =
        std::filesystem::path(SHADOWLAB_SOURCE_DIR) / "../shared/assets-external";
    std::vector<std::pair<std::string, scene::Scene>> out;
    for (const char* file :
         {"stanford-bunny/stanford-bunny.obj", "sponza-intel-lod4/sponza_s_lod4.glb",
          "sd-macross-city-diorama/scene.gltf", "vino-scooter/scene.gltf"}) {
        if (std::filesystem::exists(root / file))
            out.emplace_back(file, scene::loadScene(root / file));
    }
    return out;
}

Masks referenceMasks(shadow::FrameRunner& runner, const scene::Scene& s,
                     const render::FrameView& view) {
    shadow::HostGBuffer host = runner.readHostGBuffer(view);
    reference::HostGBuffer g;
    g.width = view.width;
    g.height = view.height;
    for (size_t i = 0; i < host.position.pixelCount(); ++i) {
        const float* p = &host.position.data[i * 4];
        const float* n = &host.geoNormal.data[i * 3];
        g.position.emplace_back(p[0], p[1], p[2], p[3]);
        g.geoNormal.emplace_back(n[0], n[1], n[2]);
    }
    reference::EmbreeScene es(s);
    reference::SameSamplesResult r = reference::traceSameSamples(es, g, view, 32);
    return {r.masks, std::move(r.visibility)};
}

// Interior pixels (away from the reference's shadow edges) must agree on every bit; at edges at
// most 0.1 % of all bits may differ.
void expectSameBits(const Masks& izb, const Masks& ref, const std::string& what) {
    ASSERT_EQ(izb.bits.size(), ref.bits.size());
    metrics::PixelMask edges = metrics::edgeMask(ref.visibility);
    size_t interiorWrong = 0, edgeBits = 0, shadowedBits = 0;
    for (size_t i = 0; i < ref.bits.size(); ++i) {
        uint32_t diff = izb.bits[i] ^ ref.bits[i];
        shadowedBits += std::popcount(ref.bits[i]);
        if (edges[i])
            edgeBits += std::popcount(diff);
        else
            interiorWrong += diff != 0;
    }
    // At least 16 pixels' worth: the bunny's self-shadows alone give ~900 bits at 240x135.
    EXPECT_GT(shadowedBits, 512u) << what << ": the view should contain shadows";
    EXPECT_EQ(interiorWrong, 0u) << what;
    EXPECT_LE(double(edgeBits), 0.001 * 32.0 * ref.bits.size()) << what;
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
    for (const char* type : {"groundWithBoxes", "wires"}) {
        GeneratedView g(device(), type, 3, 40000, {-0.5f, -0.7f, -0.4f}, 240, 135);
        const scene::Scene& s = g.scene;
        shadow::FrameRunner& runner = g.runner;
        const render::FrameView& view = g.view;
        const uint32_t w = view.width, h = view.height;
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
        EXPECT_LE(double(lutInteriorPixels), 0.001 * w * h) << type;
        EXPECT_LE(eLut, 1.5 * eExact + 1e-4) << type;
    }
}

TEST_F(IzbSpp32Test, CompactLayoutIsRefused) {
    shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
    p.assign("izb.spp=32");
    p.assign("izb.layout=compact");
    EXPECT_THROW(shadow::Registry::instance().get("izb").create(device(), p),
                 std::invalid_argument);
}

}  // namespace shadowlab::test
