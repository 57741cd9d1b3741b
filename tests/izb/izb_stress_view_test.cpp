// The stress views (assets/scenes/stress/: the camera facing a low sun, a sun grazing a long
// floor, a close-up beside a distant horizon), where IZB lists are longest: the IZB still
// matches Embree away from edges at 1 and 32 spp, for every fit and with hot-spot
// reprojection, with the same pixels for all. Prints the list statistics that the cascade fit
// and the hot spot improve (issue 7).

#include <filesystem>

#include <gtest/gtest.h>

#include "apps/shadowlab/scene_setup.h"
#include "framework/metrics/visibility_error.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/izb/izb_masks.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

// Edge disagreements per view and fit, pixels at 1 spp and bits at 32 spp: measured 0 and 0 on
// every view and fit; the bounds are the most measured anywhere else (tests/izb, stability).
constexpr size_t kMaxEdgeWrongPixels = 2;
constexpr size_t kMaxEdgeBits = 8;

class IzbStressViewTest : public GpuTest {};

TEST_F(IzbStressViewTest, MatchesTheReferenceWhereListsAreLongest) {
    const std::filesystem::path dir =
        std::filesystem::path(SHADOWLAB_SOURCE_DIR) / "assets/scenes/stress";
    size_t views = 0, skipped = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().stem().string();
        // The sponza views name the model relative to the checkout (../shared beside it); a
        // clone elsewhere cannot load them even where tests/external_assets.h finds the folder.
        const std::filesystem::path besideCheckout =
            std::filesystem::path(SHADOWLAB_SOURCE_DIR) /
            "../shared/assets-external/sponza-intel-lod4/sponza_s_lod4.glb";
        if (name.rfind("sponza", 0) == 0 && !std::filesystem::exists(besideCheckout)) {
            std::printf("[ SKIPPED  ] %s: %s is missing\n", name.c_str(), besideCheckout.c_str());
            ++skipped;
            continue;
        }
        SCOPED_TRACE(name);
        const uint32_t w = 240, h = 135;
        app::SceneSetup setup = app::loadSceneSetup(entry.path(), float(w) / float(h));
        render::GpuScene gpuScene(device(), setup.scene);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        render::FrameView view =
            render::FrameView::make(setup.camera, setup.light, setup.scene.origin, w, h);
        // 32 spp: Embree's masks on the same G-buffer, compared bit by bit.
        const Masks refMasks = referenceMasks(runner, setup.scene, view);
        for (const char* spp : {"1", "32"}) {
            const bool spp32 = std::string(spp) == "32";
            metrics::ImageF ref =
                spp32 ? refMasks.visibility
                      : visibilityOf(device(), runner, view, "reference", {"reference.spp=1"});
            size_t shadowed = 0;
            for (float v : ref.data) shadowed += v < 0.5f;
            EXPECT_GT(shadowed, 50u) << "the view should contain shadows";
            metrics::ImageF first;
            double samplesFitLongest = 0.0;
            // fit: a light fitting, or "hotspot": fit = samples with hot-spot reprojection.
            for (const char* fit : {"samples", "scene", "cascades", "hotspot"}) {
                const bool hotspot = std::string(fit) == "hotspot";
                shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
                p.assign(std::string("izb.spp=") + spp);
                p.assign(std::string("izb.fit=") + (hotspot ? "samples" : fit));
                if (hotspot) p.assign("izb.hotspot=2");
                p.assign("izb.stats=true");
                auto izb = shadow::Registry::instance().get("izb").create(device(), p);
                shadow::FrameOutputs out;
                out.visibility = true;
                out.debug = spp32;  // the masks
                shadow::FrameResult r = runner.run(view, izb.get(), out);
                metrics::VisibilityError e = metrics::compareVisibility(r.visibility, ref);
                BitErrors bits;
                if (spp32) bits = compareBits(masksOf(r), refMasks);
                std::printf(
                    "[ INFO     ] %s, %s spp, fit %s: max list %.0f, mean %.2f, nodes %.0f; "
                    "interior wrong %zu, edge wrong %zu; bits: %s\n",
                    name.c_str(), spp, fit, r.counters["max_list_length"],
                    r.counters["mean_list_length"], r.counters["samples_inserted"],
                    e.interior.wrongPixels, e.edge.wrongPixels,
                    spp32 ? testing::PrintToString(bits).c_str() : "-");
                EXPECT_EQ(e.interior.wrongPixels, 0u) << spp << " spp, fit " << fit;
                if (spp32) {
                    EXPECT_EQ(bits.interiorWrongPixels, 0u) << fit;
                    EXPECT_LE(bits.edgeBits, kMaxEdgeBits) << fit;
                }
                if (std::string(fit) == "samples")
                    samplesFitLongest = r.counters["max_list_length"];
                if (hotspot) {
                    std::printf("[ INFO     ]   hot tiles %.0f, zoom %.2f\n",
                                r.counters["hotspot_tiles"], r.counters["hotspot_zoom"]);
                    // It never makes the longest list longer; on the views built to have
                    // one dense region (the camera facing the sun, the close-up by the
                    // horizon) it finds that region and shortens the longest list.
                    EXPECT_LE(r.counters["max_list_length"], samplesFitLongest);
                    if (name.find("dueling") != std::string::npos ||
                        name.find("horizon") != std::string::npos) {
                        EXPECT_GT(r.counters["hotspot_tiles"], 0.0);
                        EXPECT_LT(r.counters["max_list_length"], samplesFitLongest);
                    }
                }
                EXPECT_LE(e.edge.wrongPixels, kMaxEdgeWrongPixels) << spp << " spp, " << fit;
                // Exactness does not depend on the fit: the same pixels for both.
                if (first.data.empty())
                    first = r.visibility;
                else
                    EXPECT_EQ(r.visibility.data, first.data) << spp << " spp: fits differ";
            }
        }
        ++views;
    }
    EXPECT_GE(views + skipped, 4u);
    EXPECT_GE(views, 3u);
}

}  // namespace shadowlab::test
