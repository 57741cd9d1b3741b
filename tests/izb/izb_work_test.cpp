// izb.work: the warp model's counters recounted on the CPU from the lists the build left (the
// list_length / pixel_list_length debug images) and the scene's triangles, identical from run
// to run, consistent with the per-pixel view, and without effect on the visibility.

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "framework/render/light_xform.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

namespace {

class IzbWorkTest : public GpuTest {};

shadow::FrameResult frameOf(gpu::Device& device, shadow::FrameRunner& runner,
                            const render::FrameView& view, const std::vector<std::string>& sets) {
    shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
    for (const auto& s : sets) p.assign(s);
    auto t = shadow::Registry::instance().get("izb").create(device, p);
    shadow::FrameOutputs out;
    out.visibility = out.debug = true;
    return runner.run(view, t.get(), out);
}

const metrics::ImageF& debugImage(const shadow::FrameResult& r, const std::string& name) {
    for (const auto& [n, image] : r.debugImages)
        if (n == name) return image;
    throw std::runtime_error("no debug image " + name);
}

// izb_traverse_common.glsl's touchesTexel in double: the triangle's light-space projection
// (texel units) touches the square [t, t + 1]^2 grown by 1/256 texel.
bool touches(const glm::dvec2 q[3], glm::dvec2 t) {
    const double m = 1.0 / 256.0;
    glm::dvec2 lo = glm::min(glm::min(q[0], q[1]), q[2]), hi = glm::max(glm::max(q[0], q[1]), q[2]);
    if (lo.x > t.x + 1 + m || lo.y > t.y + 1 + m || hi.x < t.x - m || hi.y < t.y - m) return false;
    auto cross2 = [](glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; };
    const double s = cross2(q[1] - q[0], q[2] - q[0]) > 0 ? 1.0 : -1.0;
    for (int i = 0; i < 3; ++i) {
        glm::dvec2 e = q[(i + 1) % 3] - q[i];
        glm::dvec2 inward = s * glm::dvec2(-e.y, e.x);
        glm::dvec2 corner = t + glm::dvec2(inward.x > 0 ? 1 + m : -m, inward.y > 0 ? 1 + m : -m);
        if (glm::dot(inward, corner - q[i]) < 0) return false;
    }
    return true;
}

// izb_depth_plane.glsl in double: the traversal fragment's depth at a texel centre.
struct DepthPlane {
    DepthPlane(const glm::dvec2 t[3], const double z[3]) {
        nearest = std::min({z[0], z[1], z[2]});
        const glm::dvec2 e1 = t[1] - t[0], e2 = t[2] - t[0];
        const double det = e1.x * e2.y - e1.y * e2.x;
        a = ((z[1] - z[0]) * e2.y - (z[2] - z[0]) * e1.y) / det;
        b = ((z[2] - z[0]) * e1.x - (z[1] - z[0]) * e2.x) / det;
        c = z[0] - a * t[0].x - b * t[0].y;
        margin = 0.5 * (std::abs(a) + std::abs(b));
        usePlane = std::abs(det) > 1e-6 && margin < std::max({z[0], z[1], z[2]}) - nearest &&
                   std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
    }
    double at(glm::dvec2 p) const {
        return std::clamp(usePlane ? a * p.x + b * p.y + c - margin : nearest, 0.0, 1.0);
    }
    double a = 0, b = 0, c = 0, margin = 0, nearest = 0;
    bool usePlane = false;
};

struct Recount {
    double triangles = 0, fragments = 0, steps = 0, simt32 = 0, inserted = 0;
};

// Every triangle of the scene, in every texel of the grid it touches (izb.cull=false: no
// fragment is culled; the bbox cover holds every touched texel), walks its texel's list.
Recount recount(const scene::Scene& s, const render::FrameView& view, uint32_t grid,
                const metrics::ImageF& listLength) {
    const render::LightXform x = render::hostLightXform(view, s.bounds(), false);
    Recount r;
    for (float len : listLength.data) r.inserted += len;
    const glm::dvec3 light = glm::normalize(glm::dvec3(view.light.direction));
    for (const scene::Mesh& mesh : s.meshes) {
        for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            glm::dvec3 v[3];
            glm::dvec2 q[3];
            double z[3];
            for (int k = 0; k < 3; ++k) {
                v[k] = glm::dvec3(mesh.positions[mesh.indices[i + k]] + view.sceneOffset);
                glm::dvec4 c = glm::dmat4(x.viewProj) * glm::dvec4(v[k], 1.0);
                q[k] = (glm::dvec2(c) / c.w * 0.5 + 0.5) * double(grid);
                z[k] = c.z / c.w;
            }
            const DepthPlane plane(q, z);
            const glm::dvec2 lo = glm::min(glm::min(q[0], q[1]), q[2]);
            const glm::dvec2 hi = glm::max(glm::max(q[0], q[1]), q[2]);
            const glm::dvec4 cover(std::floor(lo.x), std::floor(lo.y), std::ceil(hi.x),
                                   std::ceil(hi.y));
            ++r.triangles;
            // makeShadowVolume: no shadow volume for triangles edge-on to the light.
            glm::dvec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
            if (!(glm::length(n) > 0) || std::abs(glm::dot(n / glm::length(n), light)) < 1e-7)
                continue;
            std::map<std::pair<int, int>, std::pair<double, double>> groups;  // tile: max, count
            for (uint32_t ty = 0; ty < grid; ++ty) {
                for (uint32_t tx = 0; tx < grid; ++tx) {
                    // The bbox cover (izb_traverse.geom): the texels whose centres lie in the
                    // projected bounds snapped outwards; the exact test then keeps those the
                    // triangle touches (1/256 texel of margin, which the cover can miss).
                    if (tx < cover.x || ty < cover.y || tx >= cover.z || ty >= cover.w) continue;
                    if (!touches(q, glm::dvec2(tx, ty))) continue;
                    // izb.cull=false clears the depth to 1: a fragment at the far plane fails
                    // the LESS test (depth clamp keeps it at 1).
                    if (plane.at(glm::dvec2(tx + 0.5, ty + 0.5)) >= 1.0) continue;
                    const double len = listLength.at(tx, ty, 0);
                    r.fragments += 1;
                    r.steps += len;
                    auto& g = groups[{int(tx / 8), int(ty / 4)}];
                    g.first = std::max(g.first, len);
                    g.second += 1;
                }
            }
            for (const auto& [tile, g] : groups) r.simt32 += g.first * g.second;
        }
    }
    return r;
}

const char* const kModelCounters[] = {"triangles_drawn", "traverse_fragments", "list_steps",
                                      "simt_steps_w32",  "simt_steps_wN",      "samples_inserted",
                                      "build_atomics",   "warp_groups"};

}  // namespace

TEST_F(IzbWorkTest, CountersMatchACpuRecount) {
    Fixture f(device(), 64, 64);
    const uint32_t grid = 64;
    for (glm::vec3 dir : {glm::vec3(-0.6f, -0.65f, -0.45f), glm::vec3(0.3f, -1.0f, 0.1f)}) {
        const render::FrameView view = f.view(sun(dir));
        const shadow::FrameResult r =
            frameOf(device(), f.runner, view,
                    {"izb.work=true", "izb.stats=true", "izb.fit=scene", "izb.grid=64",
                     "izb.cull=false", "izb.conservative=bbox"});
        const Recount cpu = recount(f.scene, view, grid, debugImage(r, "list_length"));
        const auto& c = r.counters;
        ASSERT_GT(cpu.inserted, 500) << "the lists should hold the samples that face the sun";
        EXPECT_EQ(c.at("samples_inserted"), cpu.inserted);
        EXPECT_EQ(c.at("triangles_drawn"), cpu.triangles);
        EXPECT_EQ(c.at("traverse_fragments"), cpu.fragments);
        EXPECT_EQ(c.at("list_steps"), cpu.steps);
        EXPECT_EQ(c.at("simt_steps_w32"), cpu.simt32);
        EXPECT_GT(cpu.simt32, cpu.steps) << "lists of unequal length share warp tiles";
        // The device's subgroups: between the walks alone and every lane waiting for the
        // longest list of the frame.
        EXPECT_GE(c.at("simt_steps_wN"), cpu.steps);
        double longest = 0;
        for (float v : debugImage(r, "list_length").data) longest = std::max<double>(longest, v);
        EXPECT_LE(c.at("simt_steps_wN"), cpu.fragments * longest);
        EXPECT_EQ(c.at("warp_group_overflows"), 0);
        // The linked build: per inserted sample a farthest-depth max and a head exchange, per
        // subgroup holding one the samples_inserted add. Subgroups take consecutive local
        // indices (y * 8 + x) of the 8x8 workgroups, as on lavapipe and the desktop drivers.
        const metrics::ImageF& perPixel = debugImage(r, "pixel_list_length");
        const uint32_t lanes = uint32_t(c.at("subgroup_size"));
        ASSERT_GT(lanes, 0u);
        double groups = 0;
        for (uint32_t gy = 0; gy < 64; gy += 8)
            for (uint32_t gx = 0; gx < 64; gx += 8)
                for (uint32_t first = 0; first < 64; first += lanes) {
                    bool any = false;
                    for (uint32_t i = first; i < std::min(first + lanes, 64u); ++i)
                        any = any || perPixel.at(gx + i % 8, gy + i / 8, 0) > 0;
                    groups += any;
                }
        EXPECT_EQ(c.at("build_atomics"), 2 * cpu.inserted + groups);
        // The per-pixel view spreads each warp tile's cost over its samples.
        double share = 0;
        for (float v : debugImage(r, "pixel_warp_steps").data) share += v;
        EXPECT_NEAR(share, cpu.simt32, 1e-4 * cpu.simt32);
    }
}

TEST_F(IzbWorkTest, CountersAreIdenticalFromRunToRun) {
    Fixture f(device(), 160, 90);
    const render::FrameView view = f.view(sun({-0.6f, -0.65f, -0.45f}));
    const std::vector<std::vector<std::string>> configs = {
        {},
        {"izb.spp=32"},
        {"izb.layout=compact"},
        {"izb.fit=cascades"},
        {"izb.hotspot=2"},
        {"izb.conservative=bbox"},
        {"izb.spp=32", "izb.insert=approx"},
        {"izb.earlyout=false", "izb.cull=false"}};
    for (const auto& config : configs) {
        std::vector<std::string> sets = config;
        sets.push_back("izb.work=true");
        const shadow::FrameResult a = frameOf(device(), f.runner, view, sets);
        const shadow::FrameResult b = frameOf(device(), f.runner, view, sets);
        std::string name;
        for (const auto& s : config) name += s + " ";
        for (const char* k : kModelCounters) {
            ASSERT_TRUE(a.counters.count(k)) << name << k;
            EXPECT_EQ(a.counters.at(k), b.counters.at(k)) << name << k;
        }
        EXPECT_GT(a.counters.at("simt_steps_w32"), 0) << name;
        EXPECT_GE(a.counters.at("simt_steps_w32"), a.counters.at("list_steps")) << name;
        EXPECT_EQ(a.counters.at("warp_group_overflows"), 0) << name;
        // Counting changes nothing that is seen.
        sets.pop_back();
        EXPECT_EQ(frameOf(device(), f.runner, view, sets).visibility.data, a.visibility.data)
            << name;
    }
}

}  // namespace shadowlab::test
