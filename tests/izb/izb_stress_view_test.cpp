// The stress views (assets/scenes/stress/: the camera facing a low sun, a sun grazing a long
// floor, a close-up beside a distant horizon), where IZB lists are longest: the IZB still
// matches Embree away from edges at 1 and 32 spp, for both fits. Prints the list statistics
// the cascade-fitted IZB (issue 7) is to improve.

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
            for (const char* fit : {"samples", "scene", "cascades"}) {
                shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
                p.assign(std::string("izb.spp=") + spp);
                p.assign(std::string("izb.fit=") + fit);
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
