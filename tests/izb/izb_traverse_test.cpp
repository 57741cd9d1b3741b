// izb.traverse: the raster and the compute traversal walk the same lists against the same
// triangles with the same per-sample code, so they must shadow exactly the same samples: every
// pixel at 1 spp and every mask bit at 32 spp, on every stress view, stability case and
// alpha-tested view, with every fit, the layers of fit = cascades, the hot spot, both layouts
// and the 32 spp insertion and coverage modes.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "apps/shadowlab/scene_setup.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/izb/izb_masks.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

namespace {

namespace fs = std::filesystem;

struct Config {
    std::string label;
    std::vector<std::string> sets;
};

// The configurations each view runs with both traversals.
std::vector<Config> configs() {
    return {
        {"1 spp, fit samples", {"izb.spp=1"}},
        {"1 spp, fit scene", {"izb.spp=1", "izb.fit=scene"}},
        {"1 spp, fit cascades", {"izb.spp=1", "izb.fit=cascades"}},
        {"1 spp, hot spot", {"izb.spp=1", "izb.hotspot=2"}},
        {"1 spp, compact", {"izb.spp=1", "izb.layout=compact"}},
        {"1 spp, no culling, no early-out", {"izb.spp=1", "izb.cull=false", "izb.earlyout=false"}},
        {"32 spp, fit samples", {"izb.spp=32"}},
        {"32 spp, fit cascades", {"izb.spp=32", "izb.fit=cascades"}},
        {"32 spp, hot spot", {"izb.spp=32", "izb.hotspot=2"}},
        {"32 spp, approximate insertion, table",
         {"izb.spp=32", "izb.insert=approx", "izb.coverage=lut"}},
    };
}

// The scene files: every stress view and stability case, and the alpha-tested views.
std::vector<fs::path> views() {
    const fs::path assets = fs::path(SHADOWLAB_SOURCE_DIR) / "assets/scenes";
    std::vector<fs::path> files;
    for (const char* dir : {"stress", "stability"})
        for (const auto& entry : fs::directory_iterator(assets / dir))
            if (entry.path().extension() == ".json") files.push_back(entry.path());
    for (const char* alpha : {"foliage.json", "fence.json", "foliage_dueling.json"})
        files.push_back(assets / alpha);
    std::sort(files.begin(), files.end());
    return files;
}

// The sponza views name the model relative to the checkout (../shared beside it).
bool loadable(const fs::path& file) {
    const fs::path sponza = fs::path(SHADOWLAB_SOURCE_DIR) /
                            "../shared/assets-external/sponza-intel-lod4/sponza_s_lod4.glb";
    return file.stem().string().rfind("sponza", 0) != 0 || fs::exists(sponza);
}

class IzbTraverseTest : public GpuTest {
  protected:
    shadow::FrameResult run(shadow::FrameRunner& runner, const render::FrameView& view,
                            const Config& c, const char* traverse) {
        shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
        for (const std::string& s : c.sets) p.assign(s);
        p.assign(std::string("izb.traverse=") + traverse);
        auto izb = shadow::Registry::instance().get("izb").create(device(), p);
        shadow::FrameOutputs out;
        out.visibility = true;
        out.debug = p.get<shadow::Spp>("spp") == shadow::Spp::ThirtyTwo;  // the masks
        shadow::FrameResult r = runner.run(view, izb.get(), out);
        EXPECT_EQ(r.counters["traverse_compute"], std::string(traverse) == "compute" ? 1.0 : 0.0);
        return r;
    }
};

}  // namespace

TEST_F(IzbTraverseTest, ComputeAndRasterShadowTheSameSamples) {
    size_t compared = 0, viewsWithShadow = 0;
    for (const fs::path& file : views()) {
        if (!loadable(file)) {
            std::printf("[ SKIPPED  ] %s: the shared Sponza is missing\n", file.c_str());
            continue;
        }
        SCOPED_TRACE(file.filename().string());
        const uint32_t w = 160, h = 90;
        app::SceneSetup setup = app::loadSceneSetup(file, float(w) / float(h));
        render::GpuScene gpuScene(device(), setup.scene);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        render::FrameView view =
            render::FrameView::make(setup.camera, setup.light, setup.scene.origin, w, h);
        size_t shadowedPixels = 0;
        for (const Config& c : configs()) {
            SCOPED_TRACE(c.label);
            const shadow::FrameResult raster = run(runner, view, c, "raster");
            const shadow::FrameResult compute = run(runner, view, c, "compute");
            ASSERT_EQ(raster.visibility.data.size(), compute.visibility.data.size());
            size_t differ = 0;
            for (size_t i = 0; i < raster.visibility.data.size(); ++i)
                differ += raster.visibility.data[i] != compute.visibility.data[i];
            EXPECT_EQ(differ, 0u) << "pixels whose visibility differs";
            if (!compute.debugImages.empty()) {
                const Masks a = masksOf(raster), b = masksOf(compute);
                EXPECT_EQ(a.bits, b.bits) << "32 spp masks differ";
            }
            for (float v : compute.visibility.data) shadowedPixels += v < 1.0f;
            EXPECT_EQ(compute.counters.at("traverse_queue_spills"), 0.0);
            ++compared;
        }
        viewsWithShadow += shadowedPixels > 0;
    }
    EXPECT_GE(compared, 30u * configs().size());
    // Equality is not that of empty images: all but the lone-triangle cases (single_triangle,
    // sliver: nothing to receive a shadow in view) cast one (measured: 32 of 34 views).
    EXPECT_GE(viewsWithShadow + 2, compared / configs().size());
}

}  // namespace shadowlab::test
