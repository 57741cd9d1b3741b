// IZB 1 spp against the Embree reference on the same samples: no mismatch away from shadow
// edges, and switching an optimisation off changes only the time, never the visibility.

#include <filesystem>

#include <gtest/gtest.h>

#include "apps/shadowlab/default_scene.h"
#include "apps/shadowlab/scene_setup.h"
#include "framework/metrics/visibility_error.h"
#include "framework/render/gpu_scene.h"
#include "framework/scene/framing.h"
#include "framework/scene/load.h"
#include "framework/scene/procedural.h"
#include "framework/shadow/frame_runner.h"
#include "framework/shadow/registry.h"
#include "tests/external_assets.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

// At shadow edges the IZB and Embree may disagree on a pixel where the edge passes within float
// rounding of its sample; at most this many per view (measured: 0 on each of the 35 views here,
// 2 at 32 spp on tests/stability's far_1e5). A boundary shifted by one pixel moves hundreds.
constexpr size_t kMaxEdgeWrongPixels = 2;

size_t shadowedPixels(const metrics::ImageF& visibility) {
    size_t n = 0;
    for (float v : visibility.data) n += v < 0.5f;
    return n;
}

void report(const std::string& what, const metrics::VisibilityError& e, size_t shadowed) {
    std::printf("[ INFO     ] %s: shadowed %zu, interior wrong %zu, edge wrong %zu\n", what.c_str(),
                shadowed, e.interior.wrongPixels, e.edge.wrongPixels);
}

class IzbTest : public GpuTest {};

TEST_F(IzbTest, MatchesReferenceAwayFromEdgesForSeveralLights) {
    Fixture f(device());
    std::vector<view::Light> lights = {sun({-0.6f, -0.65f, -0.45f}), sun({0.3f, -1.0f, 0.1f}),
                                       sun({0.9f, -0.25f, 0.2f}), sun({0.0f, -1.0f, 0.0f})};
    lights.push_back(defaultSceneSpot());
    for (size_t i = 0; i < lights.size(); ++i) {
        render::FrameView view = f.view(lights[i]);
        metrics::ImageF ref =
            visibilityOf(device(), f.runner, view, "reference", {"reference.cache=false"});
        metrics::ImageF izb = visibilityOf(device(), f.runner, view, "izb", {});
        metrics::VisibilityError e = metrics::compareVisibility(izb, ref);
        report("light " + std::to_string(i), e, shadowedPixels(ref));
        EXPECT_GT(shadowedPixels(ref), 50u) << "light " << i << ": the view should contain shadows";
        EXPECT_EQ(e.interior.wrongPixels, 0u) << "light " << i;
        EXPECT_LE(e.edge.wrongPixels, kMaxEdgeWrongPixels) << "light " << i;
    }
}

// Real third-party scenes by path (tests/external_assets.h: skipped without the folder).
TEST_F(IzbTest, MatchesReferenceAwayFromEdgesOnRealScenes) {
    if (externalAssetsRoot().empty()) GTEST_SKIP() << "no third-party scenes here";
    const char* files[] = {"stanford-bunny/stanford-bunny.obj",
                           "sponza-intel-lod4/sponza_s_lod4.glb",
                           "sd-macross-city-diorama/scene.gltf", "vino-scooter/scene.gltf"};
    const bool hardwarePath = device().features().conservativeRasterization;
    // Each view has shadows: the fewest is the bunny under the first sun, 16 pixels.
    constexpr size_t kMinRealShadowed = 10;
    int tested = 0;
    for (const char* file : files) {
        const std::optional<std::filesystem::path> path = externalAsset(file);
        if (!path) continue;
        scene::Scene s = scene::loadScene(*path);
        const uint32_t w = 320, h = 180;
        render::GpuScene gpuScene(device(), s);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        view::Camera cam = scene::frameCamera(s, float(w) / h);
        for (glm::vec3 dir : {glm::vec3(-0.6f, -0.65f, -0.45f), glm::vec3(0.5f, -0.5f, 0.7f),
                              glm::vec3(-0.2f, -0.95f, 0.25f)}) {
            render::FrameView view = render::FrameView::make(cam, sun(dir), s.origin, w, h);
            metrics::ImageF ref =
                visibilityOf(device(), runner, view, "reference", {"reference.cache=false"});
            metrics::ImageF izb = visibilityOf(device(), runner, view, "izb", {});
            metrics::VisibilityError e = metrics::compareVisibility(izb, ref);
            report(file, e, shadowedPixels(ref));
            EXPECT_GT(shadowedPixels(ref), kMinRealShadowed) << file << ": the view has shadows";
            EXPECT_EQ(e.interior.wrongPixels, 0u)
                << file << " false-lit " << e.interior.falseLitFraction * e.interior.pixels
                << " false-shadowed " << e.interior.falseShadowedFraction * e.interior.pixels;
            EXPECT_LE(e.edge.wrongPixels, kMaxEdgeWrongPixels) << file;
            // The other layout and the other conservative path give the same pixels.
            EXPECT_EQ(visibilityOf(device(), runner, view, "izb", {"izb.layout=compact"}).data,
                      izb.data)
                << file << ": compact layout differs from linked";
            EXPECT_EQ(visibilityOf(device(), runner, view, "izb", {"izb.conservative=bbox"}).data,
                      izb.data)
                << file << ": bbox path differs from " << (hardwarePath ? "hardware" : "geometry");
        }
        ++tested;
    }
    EXPECT_EQ(tested, 4);
}

// The paper's hard cases from the generators: long, thin, scattered occluders.
TEST_F(IzbTest, MatchesReferenceAwayFromEdgesOnHairballAndGrass) {
    for (const char* type : {"hairball", "grassField", "wires"}) {
        scene::ProceduralParams params;
        params.seed = 7;
        params.triangleBudget = 60000;
        scene::Scene s = scene::makeProcedural(type, params);
        const uint32_t w = 320, h = 180;
        render::GpuScene gpuScene(device(), s);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        view::Camera cam = scene::frameCamera(s, float(w) / h);
        for (glm::vec3 dir : {glm::vec3(-0.5f, -0.7f, -0.4f), glm::vec3(0.6f, -0.45f, 0.3f)}) {
            SCOPED_TRACE(std::string(type) + " sun " + std::to_string(dir.x));
            render::FrameView view = render::FrameView::make(cam, sun(dir), s.origin, w, h);
            metrics::ImageF ref =
                visibilityOf(device(), runner, view, "reference", {"reference.cache=false"});
            metrics::ImageF izb = visibilityOf(device(), runner, view, "izb", {});
            metrics::VisibilityError e = metrics::compareVisibility(izb, ref);
            report(type, e, shadowedPixels(ref));
            for (const char* other : {"izb.layout=compact", "izb.conservative=bbox"})
                EXPECT_EQ(visibilityOf(device(), runner, view, "izb", {other}).data, izb.data)
                    << other;
            size_t shadowed = 0;
            for (float v : ref.data) shadowed += v < 0.5f;
            EXPECT_GT(shadowed, 100u) << "the view should contain shadows";
            EXPECT_EQ(e.interior.wrongPixels, 0u)
                << "false-shadowed " << e.interior.falseShadowedFraction * e.interior.pixels;
            // Sub-pixel occluders put most shadowed pixels on edges; bound the edge error too.
            EXPECT_LE(e.edge.wrongPixels, kMaxEdgeWrongPixels);
        }
    }
}

// One frame with the exact work counters (izb.work): what the frame did, besides its pixels.
shadow::FrameResult izbFrame(gpu::Device& device, shadow::FrameRunner& runner,
                             const render::FrameView& view, std::vector<std::string> sets) {
    shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
    p.assign("izb.work=true");
    for (const std::string& s : sets) p.assign(s);
    auto t = shadow::Registry::instance().get("izb").create(device, p);
    shadow::FrameOutputs out;
    out.visibility = true;
    return runner.run(view, t.get(), out);
}

// The work counters in which two frames differ: a variant that changes none is a no-op here.
std::vector<std::string> changedWork(const shadow::FrameResult& a, const shadow::FrameResult& b) {
    std::vector<std::string> changed;
    for (const char* k : {"triangles_drawn", "traverse_fragments", "list_steps", "node_tests",
                          "samples_inserted", "build_atomics", "layers", "grid"}) {
        const auto x = a.counters.find(k), y = b.counters.find(k);
        const bool inA = x != a.counters.end(), inB = y != b.counters.end();
        if (inA != inB || (inA && x->second != y->second)) changed.push_back(k);
    }
    return changed;
}

// Every optimisation and every exact path gives the same pixels and does other work (each
// variant changes at least one work counter: none is a no-op on this device).
TEST_F(IzbTest, OptimisationsChangeTimeNotVisibility) {
    Fixture f(device());
    render::FrameView view = f.view(scene::defaultSun(f.scene));
    const shadow::FrameResult base = izbFrame(device(), f.runner, view, {});
    // The hot spot finds no tile on this scene at any threshold (layer 1 stays inactive): it is
    // held to the same pixels where it is active, on the stress views (IzbStressViewTest).
    std::vector<std::string> variants = {
        "izb.cull=false", "izb.nlcull=false", "izb.earlyout=false",   "izb.fit=scene",
        "izb.grid=64",    "izb.grid=1024",    "izb.conservative=bbox"};
    // The path auto does not pick here: geometry where the device has hardware conservative
    // rasterisation (lavapipe has not: auto is geometry, and bbox above is the other path).
    if (device().features().conservativeRasterization)
        variants.push_back("izb.conservative=geometry");
    for (const std::string& s : variants) {
        const shadow::FrameResult other = izbFrame(device(), f.runner, view, {s});
        EXPECT_EQ(other.visibility.data, base.visibility.data) << s;
        EXPECT_FALSE(changedWork(base, other).empty()) << s << " changed no work counter";
    }
    // The compact layout, with and without its own early-out (marking instead of unlinking).
    for (const char* s : {"izb.earlyout=true", "izb.earlyout=false", "izb.cull=false"}) {
        metrics::ImageF other =
            visibilityOf(device(), f.runner, view, "izb", {"izb.layout=compact", s});
        EXPECT_EQ(other.data, base.visibility.data) << "compact, " << s;
    }
}

// A much larger self-shadow offset lifts samples off their surfaces: visibility changes (the
// parameter reaches the shaders), and only in the lit direction near contacts.
TEST_F(IzbTest, EpsilonParameterReachesTheTraversal) {
    Fixture f(device());
    render::FrameView view = f.view(scene::defaultSun(f.scene));
    metrics::ImageF base = visibilityOf(device(), f.runner, view, "izb", {});
    metrics::ImageF lifted = visibilityOf(device(), f.runner, view, "izb", {"izb.epsilon=0.05"});
    size_t changed = 0;
    for (size_t i = 0; i < base.data.size(); ++i) changed += base.data[i] != lifted.data[i];
    EXPECT_GT(changed, 0u);
    EXPECT_LT(double(changed), 0.2 * base.data.size());
}

TEST_F(IzbTest, EveryConservativePathMatchesTheReference) {
    Fixture f(device());
    render::FrameView view = f.view(sun({0.8f, -0.4f, 0.3f}));
    metrics::ImageF ref =
        visibilityOf(device(), f.runner, view, "reference", {"reference.cache=false"});
    std::vector<std::string> paths = {"bbox", "geometry"};
    if (device().features().conservativeRasterization)
        paths.push_back("hardware");
    else
        std::printf(
            "[ SKIPPED  ] izb.conservative=hardware: the device lacks "
            "VK_EXT_conservative_rasterization\n");
    metrics::ImageF first;
    for (const std::string& path : paths) {
        for (const char* layout : {"linked", "compact"}) {
            metrics::ImageF v =
                visibilityOf(device(), f.runner, view, "izb",
                             {"izb.conservative=" + path, std::string("izb.layout=") + layout});
            EXPECT_EQ(metrics::compareVisibility(v, ref).interior.wrongPixels, 0u)
                << path << " " << layout;
            if (first.empty()) first = v;
            EXPECT_EQ(v.data, first.data) << path << " " << layout << " differs";
        }
    }
    if (!device().features().conservativeRasterization) {
        EXPECT_THROW(visibilityOf(device(), f.runner, view, "izb", {"izb.conservative=hardware"}),
                     std::runtime_error);
    }
}

// Two independent counts must agree: samples inserted (counted by the build) and the sum of
// the list lengths (walked by the statistics pass); the debug images carry the same numbers.
TEST_F(IzbTest, ListStatisticsAndDebugImagesAreConsistent) {
    Fixture f(device());
    render::FrameView view = f.view(scene::defaultSun(f.scene));
    for (const char* layout : {"linked", "compact"}) {
        SCOPED_TRACE(layout);
        shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
        p.assign("izb.stats=true");
        p.assign("izb.grid=128");
        p.assign(std::string("izb.layout=") + layout);
        auto izb = shadow::Registry::instance().get("izb").create(device(), p);
        shadow::FrameOutputs out;
        out.gbuffer = out.debug = true;
        shadow::FrameResult r = f.runner.run(view, izb.get(), out);
        // Every covered pixel that faces the sun is inserted exactly once.
        size_t covered = 0;
        for (size_t i = 0; i < r.gbuffer.pixelCount(); ++i)
            covered += r.gbuffer.data[i * 8 + 3] > 0.0f;
        const auto& c = r.counters;
        double inserted = c.at("samples_inserted");
        EXPECT_GT(inserted, 0.1 * covered);
        EXPECT_LE(inserted, double(covered));
        double lists = 0, nonEmpty = c.at("nonempty_texels");
        for (const auto& [name, value] : c)
            if (name.rfind("lists_len_", 0) == 0) lists += value;
        EXPECT_EQ(lists, nonEmpty) << "every non-empty list falls in one histogram bin";
        EXPECT_GE(c.at("max_list_length"), c.at("mean_list_length"));
        EXPECT_NEAR(c.at("mean_list_length") * nonEmpty, inserted, 1e-6);
        // 128^2 texels for ~covered samples: lists must be longer than one somewhere.
        EXPECT_GT(c.at("max_list_length"), 1.0);
        // Traversal counters: every unlinked node was tested, rejects are fragments.
        EXPECT_GT(c.at("node_tests"), 0.0);
        EXPECT_GT(c.at("unlinked_nodes"), 0.0);
        EXPECT_LE(c.at("unlinked_nodes"), inserted);
        EXPECT_LE(c.at("unlinked_nodes"), c.at("node_tests"));
        EXPECT_LE(c.at("traverse_texel_rejects"), c.at("traverse_depth_passed"));
        EXPECT_GT(c.at("bytes_shadowed"), 0.0);

        ASSERT_EQ(r.debugImages.size(), 2u);
        const metrics::ImageF& texels = r.debugImages[0].second;
        const metrics::ImageF& pixels = r.debugImages[1].second;
        EXPECT_EQ(r.debugImages[0].first, "list_length");
        EXPECT_EQ(r.debugImages[1].first, "pixel_list_length");
        ASSERT_EQ(texels.width, 128u);
        ASSERT_EQ(pixels.width, f.width);
        // Duality: summing the per-pixel list length over pixels counts each list's length
        // once per member, i.e. the sum of squared lengths over texels.
        double sum = 0, squares = 0, perPixel = 0, members = 0;
        for (float v : texels.data) {
            sum += v;
            squares += double(v) * v;
        }
        for (float v : pixels.data) {
            perPixel += v;
            members += v > 0.0f;
        }
        EXPECT_EQ(sum, inserted);
        EXPECT_EQ(members, inserted);
        EXPECT_EQ(perPixel, squares);
    }
}

// With one grid per view-depth partition every pixel's list is in its own layer's grid: each
// inserted sample reports a length, and the longest list of any layer appears.
// Every layer of the cascade fit and of the hot spot: each covered sample is in exactly one
// list, so the per-pixel lengths count every inserted sample and reach the longest list. On
// the camera-facing-the-sun view, where the hot spot finds a dense region.
TEST_F(IzbTest, PixelListLengthsCoverEveryLayer) {
    const uint32_t w = 320, h = 180;
    app::SceneSetup setup = app::loadSceneSetup(
        std::filesystem::path(SHADOWLAB_SOURCE_DIR) / "assets/scenes/stress/default_dueling.json",
        float(w) / float(h));
    render::GpuScene gpuScene(device(), setup.scene);
    shadow::FrameRunner runner(device(), gpuScene, w, h);
    render::FrameView view =
        render::FrameView::make(setup.camera, setup.light, setup.scene.origin, w, h);
    for (const auto& [layering, layers] :
         {std::pair{std::vector<std::string>{"izb.fit=cascades", "izb.cascades=3"}, 3.0},
          std::pair{std::vector<std::string>{"izb.hotspot=2"}, 2.0}}) {
        SCOPED_TRACE(layering[0]);
        shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
        for (const char* s : {"izb.stats=true", "izb.grid=128"}) p.assign(s);
        for (const std::string& s : layering) p.assign(s);
        auto izb = shadow::Registry::instance().get("izb").create(device(), p);
        shadow::FrameOutputs out;
        out.gbuffer = out.debug = true;
        shadow::FrameResult r = runner.run(view, izb.get(), out);
        ASSERT_EQ(r.counters.at("layers"), layers);
        if (layers == 2.0) {
            EXPECT_GT(r.counters.at("hotspot_tiles"), 0.0);
        }
        ASSERT_EQ(r.debugImages.size(), 2u);
        ASSERT_EQ(r.debugImages[1].first, "pixel_list_length");
        const metrics::ImageF& pixels = r.debugImages[1].second;
        double members = 0, longest = 0;
        for (size_t i = 0; i < pixels.pixelCount(); ++i) {
            const float v = pixels.data[i];
            members += v > 0.0f;
            longest = std::max(longest, double(v));
            EXPECT_TRUE(std::isfinite(v));
            if (r.gbuffer.data[i * 8 + 3] <= 0.0f) {
                EXPECT_EQ(v, 0.0f) << "background pixel " << i;
            }
        }
        EXPECT_EQ(members, r.counters.at("samples_inserted"));
        EXPECT_EQ(longest, r.counters.at("max_list_length"));
    }
}

// Combinations without a meaning are refused before any GPU work, with the reason.
TEST_F(IzbTest, HotspotCombinationsAreRefused) {
    for (const auto& [extra, expected] : {std::pair{"izb.fit=cascades", "not cascades"},
                                          std::pair{"izb.layout=compact", "linked"}}) {
        shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
        p.assign("izb.hotspot=2");
        p.assign(extra);
        try {
            shadow::Registry::instance().get("izb").create(device(), p);
            ADD_FAILURE() << extra << ": expected a refusal";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        }
    }
}

TEST_F(IzbTest, OversizedGridIsRefusedWithTheLimit) {
    Fixture f(device(), 64, 36);
    render::FrameView view = f.view(scene::defaultSun(f.scene));
    uint64_t limit = device().features().maxStorageBufferRange;
    if (uint64_t(8192) * 8192 * 4 <= limit) GTEST_SKIP() << "this device takes the largest grid";
    try {
        visibilityOf(device(), f.runner, view, "izb", {"izb.grid=8192"});
        FAIL() << "expected a refusal";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("storage-buffer limit"), std::string::npos)
            << e.what();
    }
}

// All layers' heads are one binding: a grid that fits alone can be refused with 8 layers.
TEST_F(IzbTest, LayersCountInTheStorageLimit) {
    Fixture f(device(), 64, 36);
    render::FrameView view = f.view(scene::defaultSun(f.scene));
    const uint64_t limit = device().features().maxStorageBufferRange;
    uint32_t grid = 64;
    while (uint64_t(grid * 2) * grid * 2 * 4 <= limit && grid < 8192) grid *= 2;
    if (uint64_t(grid) * grid * 4 * 8 <= limit) GTEST_SKIP() << "8 layers of the largest grid fit";
    const std::string g = "izb.grid=" + std::to_string(grid);
    EXPECT_NO_THROW(visibilityOf(device(), f.runner, view, "izb", {g}));
    try {
        visibilityOf(device(), f.runner, view, "izb", {g, "izb.fit=cascades", "izb.cascades=8"});
        FAIL() << "expected a refusal";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("with 8 layers"), std::string::npos) << e.what();
    }
}

// The largest sizes the parameters allow, at 3840x2160: each runs or is refused before any GPU
// work with one sentence giving the numbers (lavapipe: 128 MiB per storage binding refuses an
// 8192^2 grid and the 32 spp node pool; a 4096^2 grid at 1 spp runs).
TEST_F(IzbTest, LargestSizesRunOrAreRefusedWithTheNumbers) {
    Fixture f(device(), 3840, 2160);
    render::FrameView view = f.view(scene::defaultSun(f.scene));
    const uint64_t limit = device().features().maxStorageBufferRange;
    for (const std::vector<std::string>& sets : {std::vector<std::string>{"izb.grid=8192"},
                                                 {"izb.grid=8192", "izb.spp=32"},
                                                 {"izb.spp=32"}}) {
        SCOPED_TRACE(sets.back());
        try {
            const metrics::ImageF v = visibilityOf(device(), f.runner, view, "izb", sets);
            size_t bad = 0;
            for (float x : v.data) bad += !(x >= 0.0f && x <= 1.0f);
            EXPECT_EQ(bad, 0u);
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("storage-buffer limit"), std::string::npos) << what;
            EXPECT_NE(what.find(std::to_string(limit >> 20) + " MiB"), std::string::npos) << what;
        }
    }
    // A 4096^2 grid's buffers fit one binding on every device the project supports.
    const metrics::ImageF v = visibilityOf(device(), f.runner, view, "izb", {"izb.grid=4096"});
    size_t lit = 0;
    for (float x : v.data) lit += x == 1.0f;
    EXPECT_GT(lit, v.data.size() / 4);
}

}  // namespace shadowlab::test
