// The stability suite (issue 10): every stiff and extreme case in assets/scenes/stability/ (a
// scene file each, camera and light included), every technique against the Embree reference
// on the same samples. The IZB keeps its criterion, zero interior mismatches, wherever the
// reference is well defined; every technique gives finite visibility in [0, 1] or refuses
// with a sentence; nothing crashes. Prints one line per case and technique (the table in
// docs/STABILITY.md comes from `shadowlab compare --sweep assets/sweeps/stability.json`).

#include <cmath>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "apps/shadowlab/scene_setup.h"
#include "framework/metrics/visibility_error.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/izb/izb_masks.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

namespace {

struct Config {
    std::string label;
    std::string technique;
    std::vector<std::string> sets;
    bool exact;  // held to the exactness criterion
    int spp;
};

// The exact technique in every fitting, then every other registered technique (the judge
// aside) at its defaults: a new technique folder is run here without an edit.
const std::vector<Config>& configs() {
    static const std::vector<Config> kConfigs = [] {
        std::vector<Config> c = {
            {"izb", "izb", {}, true, 1},
            {"izb fit=scene", "izb", {"izb.fit=scene"}, true, 1},
            {"izb fit=cascades", "izb", {"izb.fit=cascades"}, true, 1},
            {"izb hotspot", "izb", {"izb.hotspot=2"}, true, 1},
            {"izb 32 spp", "izb", {"izb.spp=32"}, true, 32},
        };
        for (const shadow::TechniqueInfo* t : shadow::Registry::instance().all())
            if (t->name != "izb" && t->name != shadow::kJudgeTechnique)
                c.push_back({t->name, t->name, {}, false, 1});
        return c;
    }();
    return kConfigs;
}

// Where the reference itself is not well defined, with the reason (one entry per file and
// configuration). 1e6 from the origin in world coordinates, fp32 resolves 0.0625 m, while a
// pixel's 32 footprint samples lie a few centimetres apart: their positions round differently
// in the reference (world space) and the IZB (camera-relative). far_1e6_origin.json is the
// same scene stored relative to a scene origin, and is held to the criterion.
const std::map<std::pair<std::string, std::string>, const char*> kNotWellDefined = {
    {{"far_1e6", "izb 32 spp"},
     "footprint samples closer together than fp32's 0.0625 m resolution at 1e6"},
};

// Edge disagreements per case held to the criterion: measured 0 pixels at 1 spp on every case; at
// 32 spp 2 pixels and 2 bits (far_1e5), 1 bit (grazing_0_01, wires_far).
constexpr size_t kMaxEdgeWrongPixels = 2;
constexpr size_t kMaxEdgeBits = 4;

}  // namespace

class StabilityTest : public GpuTest {};

TEST_F(StabilityTest, EveryCaseEveryTechnique) {
    const std::filesystem::path dir =
        std::filesystem::path(SHADOWLAB_SOURCE_DIR) / "assets/scenes/stability";
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    ASSERT_GE(files.size(), 20u);
    const uint32_t w = 128, h = 72;
    for (const std::filesystem::path& file : files) {
        const std::string name = file.stem().string();
        SCOPED_TRACE(name);
        app::SceneSetup setup = app::loadSceneSetup(file, float(w) / float(h));
        render::GpuScene gpuScene(device(), setup.scene);
        shadow::FrameRunner runner(device(), gpuScene, w, h);
        render::FrameView view =
            render::FrameView::make(setup.camera, setup.light, setup.scene.origin, w, h);
        std::map<int, metrics::ImageF> refs;
        for (int spp : {1, 32})
            refs[spp] = visibilityOf(device(), runner, view, "reference",
                                     {"reference.spp=" + std::to_string(spp)});
        const bool spot = setup.light.type == view::LightType::Spot;
        for (const Config& c : configs()) {
            SCOPED_TRACE(c.label);
            if (spot && c.technique == "cascades") {
                // By design: cascades split a directional light's view.
                try {
                    visibilityOf(device(), runner, view, c.technique, c.sets);
                    ADD_FAILURE() << "cascades should refuse a spot light";
                } catch (const std::exception& e) {
                    EXPECT_NE(std::string(e.what()).find("directional"), std::string::npos)
                        << e.what();
                }
                continue;
            }
            metrics::ImageF v;
            try {
                v = visibilityOf(device(), runner, view, c.technique, c.sets);
            } catch (const std::exception& e) {
                // A technique may refuse a case it was not made for, in one sentence.
                const std::string why = e.what();
                EXPECT_TRUE(!why.empty() && why.find('\n') == std::string::npos) << why;
                std::printf("[ INFO     ] %-16s %-17s refused: %s\n", name.c_str(), c.label.c_str(),
                            why.c_str());
                continue;
            }
            size_t bad = 0;
            for (float x : v.data) bad += !(std::isfinite(x) && x >= 0.0f && x <= 1.0f);
            EXPECT_EQ(bad, 0u) << "values outside [0, 1] or not finite";
            const metrics::VisibilityError e = metrics::compareVisibility(v, refs[c.spp]);
            std::printf(
                "[ INFO     ] %-16s %-17s interior wrong %4zu of %5zu, edge wrong %4zu (%5.1f "
                "%%)\n",
                name.c_str(), c.label.c_str(), e.interior.wrongPixels, e.interior.pixels,
                e.edge.wrongPixels, 100.0 * e.edge.wrongFraction);
            if (!c.exact) continue;
            auto why = kNotWellDefined.find({name, c.label});
            if (why != kNotWellDefined.end()) {
                std::printf("[ INFO     ]   not held to the criterion: %s\n", why->second);
                continue;
            }
            EXPECT_EQ(e.interior.wrongPixels, 0u);
            EXPECT_LE(e.edge.wrongPixels, kMaxEdgeWrongPixels);
            if (c.spp == 32) {
                // Every bit: Embree's masks on the same G-buffer samples.
                const BitErrors bits = compareBits(izbMasks(device(), runner, view, c.sets),
                                                   referenceMasks(runner, setup.scene, view));
                std::printf("[ INFO     ]   bits: %s\n", testing::PrintToString(bits).c_str());
                EXPECT_EQ(bits.interiorWrongPixels, 0u);
                EXPECT_LE(bits.edgeBits, kMaxEdgeBits);
            }
        }
    }
}

}  // namespace shadowlab::test
