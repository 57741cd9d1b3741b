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
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

class IzbStressViewTest : public GpuTest {};

TEST_F(IzbStressViewTest, MatchesTheReferenceWhereListsAreLongest) {
    const std::filesystem::path dir =
        std::filesystem::path(SHADOWLAB_SOURCE_DIR) / "assets/scenes/stress";
    const std::filesystem::path sponza =
        std::filesystem::path(SHADOWLAB_SOURCE_DIR) /
        "../shared/assets-external/sponza-intel-lod4/sponza_s_lod4.glb";
    size_t views = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().stem().string();
        if (name.rfind("sponza", 0) == 0 && !std::filesystem::exists(sponza)) {
            std::printf("[ SKIPPED  ] %s: %s is missing\n", name.c_str(), sponza.c_str());
            continue;
        }
        SCOPED_TRACE(name);
        const uint32_t w = 240, h = 135;
        app::SceneSetup setup = app::loadSceneSetup(entry.path(), float(w) / float(h));
        render::GpuScene gpuScene(device(), setup.scene);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        render::FrameView view =
            render::FrameView::make(setup.camera, setup.light, setup.scene.origin, w, h);
        for (const char* spp : {"1", "32"}) {
            metrics::ImageF ref = visibilityOf(device(), runner, view, "reference",
                                               {std::string("reference.spp=") + spp});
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
                shadow::FrameResult r = runner.run(view, izb.get(), out);
                metrics::VisibilityError e = metrics::compareVisibility(r.visibility, ref);
                std::printf(
                    "[ INFO     ] %s, %s spp, fit %s: max list %.0f, mean %.2f, nodes %.0f; "
                    "interior wrong %zu, edge wrong %zu\n",
                    name.c_str(), spp, fit, r.counters["max_list_length"],
                    r.counters["mean_list_length"], r.counters["samples_inserted"],
                    e.interior.wrongPixels, e.edge.wrongPixels);
                EXPECT_EQ(e.interior.wrongPixels, 0u) << spp << " spp, fit " << fit;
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
                EXPECT_LE(double(e.edge.wrongPixels), 0.001 * w * h) << spp << " spp, " << fit;
                // Exactness does not depend on the fit: the same pixels for both.
                if (first.data.empty())
                    first = r.visibility;
                else
                    EXPECT_EQ(r.visibility.data, first.data) << spp << " spp: fits differ";
            }
        }
        ++views;
    }
    EXPECT_GE(views, 3u);
}

}  // namespace shadowlab::test
