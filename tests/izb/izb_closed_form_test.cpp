// The GPU pipeline's shadows against closed forms: scenes of convex solids over a ground plane
// (a tilted square and a box standing on the ground, two thin bars, a sphere), under a sun and a
// spot light, rendered into the real G-buffer at 160x90. The oracle (tests/shadow/closed_form.h)
// decides every G-buffer sample (1 spp) and every footprint sample (32 spp) from the exact
// triangles in double precision, without Embree and without sampling.h's epsilon, excluding only
// samples within a stated distance of a boundary. Every IZB configuration that claims to be exact
// (each conservative path, both layouts, each fit, the hot spot's second layer, a coarse grid,
// the approximate insertion at 32 spp) and the Embree reference must agree on every other pixel
// and every other bit.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>

#include <gtest/gtest.h>

#include "framework/render/gpu_scene.h"
#include "framework/shadow/frame_runner.h"
#include "framework/shadow/registry.h"
#include "techniques/reference/embree_scene.h"
#include "techniques/reference/reference_tracer.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/shadow/closed_form.h"
#include "tests/shadow/closed_form_scenes.h"

namespace shadowlab::test {

namespace {

constexpr uint32_t kWidth = 160, kHeight = 90;

// What one view must contain and may exclude, per samples per pixel: at least `minOccluded`
// samples shadowed by an occluder (not by the facing or cone rule), so that the view cannot pass
// on an empty shadow, and at most `maxExcluded` samples left out. Both from the measured counts
// on lavapipe (in the comments at each use), with room for another device's G-buffer rounding.
struct Bounds {
    size_t minOccluded, maxExcluded;
};

struct ViewBounds {
    Bounds one, many;  // 1 spp, 32 spp
};

// One technique's shadowed samples: bit k of a pixel = sample k shadowed (1 spp: bit 0).
struct Shadows {
    std::vector<uint32_t> bits;
    std::map<std::string, double> counters;
};

std::vector<uint32_t> bitsOfVisibility(const metrics::ImageF& visibility) {
    std::vector<uint32_t> bits(visibility.data.size());
    size_t fractional = 0;
    for (size_t i = 0; i < bits.size(); ++i) {
        bits[i] = visibility.data[i] == 0.0f;
        fractional += visibility.data[i] != 0.0f && visibility.data[i] != 1.0f;
    }
    EXPECT_EQ(fractional, 0u) << "1 spp visibility is 0 or 1";
    return bits;
}

std::string joined(const std::vector<std::string>& sets) {
    std::string s;
    for (const std::string& x : sets) s += (s.empty() ? "" : " ") + x;
    return s;
}

Shadows izbShadows(gpu::Device& device, shadow::FrameRunner& runner, const render::FrameView& view,
                   const std::vector<std::string>& sets, const shadow::HostGBuffer& judged) {
    shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
    for (const std::string& s : sets) p.assign(s);
    const bool spp32 = p.get<shadow::Spp>("spp") == shadow::Spp::ThirtyTwo;
    auto izb = shadow::Registry::instance().get("izb").create(device, p);
    shadow::FrameOutputs out;
    out.visibility = out.gbuffer = true;
    out.debug = spp32;
    shadow::FrameResult r = runner.run(view, izb.get(), out);
    // The frame's own G-buffer is the one the oracle judged (rendering is deterministic).
    size_t differing = 0;
    for (size_t i = 0; i < judged.position.pixelCount(); ++i)
        for (size_t c = 0; c < 4; ++c)
            differing += r.gbuffer.data[i * 8 + c] != judged.position.data[i * 4 + c];
    EXPECT_EQ(differing, 0u) << "the technique's frame rendered another G-buffer";
    Shadows s{{}, r.counters};
    if (!spp32) {
        s.bits = bitsOfVisibility(r.visibility);
        return s;
    }
    EXPECT_EQ(r.counters.at("insertion_overflows"), 0.0) << joined(sets);
    const metrics::ImageF* low = nullptr;
    const metrics::ImageF* high = nullptr;
    for (const auto& [name, image] : r.debugImages) {
        if (name == "mask_low") low = &image;
        if (name == "mask_high") high = &image;
    }
    if (!low || !high) {
        ADD_FAILURE() << "no mask images";
        return s;
    }
    s.bits.resize(low->data.size());
    for (size_t i = 0; i < s.bits.size(); ++i)
        s.bits[i] = uint32_t(low->data[i]) | (uint32_t(high->data[i]) << 16);
    return s;
}

std::vector<uint32_t> referenceBits(const reference::EmbreeScene& es, const shadow::HostGBuffer& g,
                                    const render::FrameView& view, int spp) {
    reference::HostGBuffer rg;
    rg.width = view.width;
    rg.height = view.height;
    for (size_t i = 0; i < g.position.pixelCount(); ++i) {
        const float* p = &g.position.data[i * 4];
        const float* n = &g.geoNormal.data[i * 3];
        rg.position.emplace_back(p[0], p[1], p[2], p[3]);
        rg.geoNormal.emplace_back(n[0], n[1], n[2]);
    }
    reference::SameSamplesResult r = reference::traceSameSamples(es, rg, view, spp);
    return spp == 1 ? bitsOfVisibility(r.visibility) : r.masks;
}

// The IZB configurations that claim to be exact, at 1 or 32 spp, on this device, but for
// izb.fit=cascades at 32 spp (CascadesAt32Spp below).
using Configurations = std::vector<std::vector<std::string>>;

Configurations exactConfigurations(gpu::Device& device, int spp) {
    std::vector<std::string> paths = {"geometry", "bbox"};
    if (device.features().conservativeRasterization) paths.push_back("hardware");
    Configurations out;
    if (spp == 1) {
        for (const std::string& path : paths)
            for (const char* layout : {"linked", "compact"})
                out.push_back({"izb.conservative=" + path, std::string("izb.layout=") + layout});
        for (const char* layout : {"linked", "compact"}) {
            out.push_back({"izb.fit=scene", std::string("izb.layout=") + layout});
            out.push_back({"izb.grid=64", std::string("izb.layout=") + layout});  // long lists
        }
        out.push_back({"izb.fit=cascades"});
        out.push_back({"izb.hotspot=2"});
        out.push_back({"izb.hotspot=2", "izb.fit=scene"});
        return out;
    }
    for (const std::string& path : paths) out.push_back({"izb.conservative=" + path});
    out.push_back({"izb.fit=scene"});
    out.push_back({"izb.hotspot=2"});
    out.push_back({"izb.grid=64"});
    out.push_back({"izb.insert=approx"});
    out.push_back({"izb.insert=approx", "izb.conservative=bbox"});
    for (auto& sets : out) sets.insert(sets.begin(), "izb.spp=32");
    return out;
}

void expectExact(const ClosedFormFrame& oracle, const std::vector<uint32_t>& bits,
                 const std::string& what) {
    const Agreement a = agreement(oracle, bits);
    EXPECT_EQ(a.mismatched, 0u) << what << ": " << a.falseLit << " false-lit, " << a.falseShadowed
                                << " false-shadowed of " << a.compared << " samples; "
                                << a.firstMismatches;
}

// The oracle's frame of one view: no empty pixel, every sample on a face, enough occluded samples
// and few exclusions (`ref`: the reference's agreement, which counts the occluded samples among
// the compared ones).
void expectSoundOracle(const ClosedFormFrame& f, const shadow::HostGBuffer& g, const Agreement& ref,
                       const Bounds& b, const std::string& what) {
    size_t empty = 0;
    for (size_t i = 0; i < g.position.pixelCount(); ++i)
        empty += !(g.position.data[i * 4 + 3] > 0.0f);
    EXPECT_EQ(empty, 0u) << "the ground fills the view";
    // Every sample lies on a face with its G-buffer normal (within onSurfaceTolerance and
    // kGrazingCosine): the geometry the oracle judges is what was rendered.
    EXPECT_EQ(f.count(Verdict::OffSurface), 0u);
    EXPECT_GE(ref.occluded, b.minOccluded) << "the view must contain shadows";
    EXPECT_LE(f.excluded(), b.maxExcluded);
    std::printf(
        "[ INFO     ] %s: %zu samples, %zu occluded, %zu shadowed by rule, %zu lit; excluded %zu "
        "(near a boundary %zu, grazing %zu, facet edge %zu, cone edge %zu, contact %zu, crease "
        "tie %zu); G-buffer off its face by %.2g surface pixel, normals by %.2g; %zu "
        "crease-clipped "
        "half-footprints, %zu tied\n",
        what.c_str(), f.verdicts.size(), ref.occluded, ref.ruleShadowed,
        ref.compared - ref.occluded - ref.ruleShadowed, f.excluded(),
        f.count(Verdict::NearBoundary), f.count(Verdict::Grazing), f.count(Verdict::FacetEdge),
        f.count(Verdict::ConeEdge), f.count(Verdict::Contact), f.count(Verdict::CreaseTie),
        f.maxOnSurfaceDistance, f.maxNormalError, f.clippedHalves, f.tiedHalves);
}

// The reference and the given IZB configurations on one scene, under its sun and its spot light,
// at the given samples per pixel.
void checkScene(gpu::Device& device, const ClosedFormScene& c, const ViewBounds& sunBounds,
                const ViewBounds& spotBounds, const std::vector<int>& spps,
                const std::function<Configurations(int)>& configurations) {
    const auto start = std::chrono::steady_clock::now();
    render::GpuScene gpuScene(device, c.scene);
    shadow::FrameRunner runner(device, gpuScene, kWidth, kHeight);
    const reference::EmbreeScene es(c.scene);
    size_t runs = 0;
    for (int li = 0; li < 2; ++li) {
        const render::FrameView view = render::FrameView::make(c.camera, li == 0 ? c.sun : c.spot,
                                                               c.scene.origin, kWidth, kHeight);
        const shadow::HostGBuffer g = runner.readHostGBuffer(view);
        const ClosedFormOracle oracle(c.scene, view);
        for (int spp : spps) {
            const std::string what =
                c.name + (li == 0 ? " sun " : " spot ") + std::to_string(spp) + " spp";
            SCOPED_TRACE(what);
            const ClosedFormFrame f = oracle.evaluate(g, spp);
            const ViewBounds& vb = li == 0 ? sunBounds : spotBounds;
            const Agreement ref = agreement(f, referenceBits(es, g, view, spp));
            expectSoundOracle(f, g, ref, spp == 1 ? vb.one : vb.many, what);
            EXPECT_EQ(ref.mismatched, 0u) << "reference: " << ref.firstMismatches;
            for (const std::vector<std::string>& sets : configurations(spp)) {
                const Shadows s = izbShadows(device, runner, view, sets, g);
                expectExact(f, s.bits, joined(sets));
                if (std::find(sets.begin(), sets.end(), "izb.hotspot=2") != sets.end()) {
                    EXPECT_EQ(s.counters.at("layers"), 2.0) << joined(sets) << ": layer 1 active";
                }
                ++runs;
            }
        }
    }
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    std::printf("[ INFO     ] %s: the reference and %zu IZB runs in %.1f s\n", c.name.c_str(), runs,
                took.count());
}

// Measured on lavapipe (Mesa 22.3.6), occluded / excluded samples per view:
//                  sun 1 spp   sun 32 spp    spot 1 spp   spot 32 spp
//  square and box  168 / 2     5289 / 44     324 / 5      10341 / 210
//  thin bars        77 / 7     2458 / 152     85 / 18      2686 / 315
//  sphere          352 / 3    11161 / 55     436 / 9      14002 / 182
// The bounds: 80 % of the occluded count, twice the excluded count plus 4.
const ViewBounds kSquareSun{{134, 8}, {4231, 92}}, kSquareSpot{{259, 14}, {8272, 424}};
const ViewBounds kBarsSun{{61, 18}, {1966, 308}}, kBarsSpot{{68, 40}, {2148, 634}};
const ViewBounds kSphereSun{{281, 10}, {8928, 114}}, kSphereSpot{{348, 22}, {11201, 368}};

}  // namespace

class IzbClosedFormTest : public GpuTest {
  protected:
    std::function<Configurations(int)> exact() {
        return [this](int spp) { return exactConfigurations(device(), spp); };
    }
};

TEST_F(IzbClosedFormTest, SquareAndBoxOverThePlane) {
    checkScene(device(), squareAndBoxScene(), kSquareSun, kSquareSpot, {1, 32}, exact());
}

TEST_F(IzbClosedFormTest, ThinBars) {
    checkScene(device(), thinBarsScene(), kBarsSun, kBarsSpot, {1, 32}, exact());
}

TEST_F(IzbClosedFormTest, Sphere) {
    checkScene(device(), sphereScene(), kSphereSun, kSphereSpot, {1, 32}, exact());
}

// izb.fit=cascades at 32 spp: its near grids have texels several times finer than one grid's, so
// a pixel's footprint falls in more texels (one grid uses 2.9-3.1 nodes per pixel on these views,
// 4 cascades 4.5-5.4). With the one-grid pool of 4 per pixel every sun view's build ran out
// (1987-4348 pixels in insertion_overflows) and up to 715 occluded samples came out lit; layers
// now start with 8 per pixel (izb_lists.h), and the first frame must be exact.
TEST_F(IzbClosedFormTest, CascadesAt32Spp) {
    auto cascades = [](int) { return Configurations{{"izb.spp=32", "izb.fit=cascades"}}; };
    checkScene(device(), squareAndBoxScene(), kSquareSun, kSquareSpot, {32}, cascades);
    checkScene(device(), thinBarsScene(), kBarsSun, kBarsSpot, {32}, cascades);
    checkScene(device(), sphereScene(), kSphereSun, kSphereSpot, {32}, cascades);
}

}  // namespace shadowlab::test
