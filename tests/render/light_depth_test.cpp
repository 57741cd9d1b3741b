// The light depth pass against a CPU rasteriser: every triangle projected into light clip space
// in double, NDC depth interpolated at each texel centre (for an orthographic or perspective
// light NDC z is affine in screen space, so this is the exact ray/triangle depth), nearest kept.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/gpu/frame_submitter.h"
#include "framework/graph/executor.h"
#include "framework/render/light_depth_pass.h"
#include "framework/render/readback.h"
#include "framework/view/light_space.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/render/test_scenes.h"

namespace shadowlab::test {

namespace {

struct Reference {
    std::vector<double> depth;     // 1 where nothing covers the texel centre
    std::vector<bool> nearEdge;    // within a texel of some projected triangle edge
    std::vector<glm::dvec2> grad;  // winning triangle's depth per texel step (x, y)
};

double segmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    glm::dvec2 ab = b - a;
    double len2 = glm::dot(ab, ab);
    double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

// Fragment depths outside [0, 1] are clamped with `clamp`, dropped (clipped) without it.
Reference cpuReference(const scene::Scene& s, const glm::mat4& viewProj,
                       const glm::vec3& sceneOffset, uint32_t res, bool clamp) {
    const size_t n = size_t(res) * res;
    Reference ref{std::vector<double>(n, 1.0), std::vector<bool>(n, false),
                  std::vector<glm::dvec2>(n, glm::dvec2(0.0))};
    const glm::dmat4 m(viewProj);
    for (const auto& mesh : s.meshes) {
        for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            glm::dvec2 px[3];  // framebuffer position in texels
            double z[3];
            for (int k = 0; k < 3; ++k) {
                glm::dvec4 c = m * glm::dvec4(glm::dvec3(mesh.positions[mesh.indices[i + k]]) +
                                                  glm::dvec3(sceneOffset),
                                              1.0);
                px[k] = (glm::dvec2(c) / c.w + 1.0) * 0.5 * double(res);
                z[k] = c.z / c.w;
            }
            double area = (px[1].x - px[0].x) * (px[2].y - px[0].y) -
                          (px[2].x - px[0].x) * (px[1].y - px[0].y);
            // dz/dx, dz/dy of the triangle's depth plane, for the bias check.
            glm::dvec2 g(0.0);
            if (std::abs(area) > 1e-12) {
                g.x = ((z[1] - z[0]) * (px[2].y - px[0].y) - (z[2] - z[0]) * (px[1].y - px[0].y)) /
                      area;
                g.y = ((z[2] - z[0]) * (px[1].x - px[0].x) - (z[1] - z[0]) * (px[2].x - px[0].x)) /
                      area;
            }
            for (uint32_t y = 0; y < res; ++y) {
                for (uint32_t x = 0; x < res; ++x) {
                    const size_t t = size_t(y) * res + x;
                    const glm::dvec2 p(x + 0.5, y + 0.5);
                    for (int k = 0; k < 3; ++k)
                        if (segmentDistance(p, px[k], px[(k + 1) % 3]) < 1.0)
                            ref.nearEdge[t] = true;
                    if (std::abs(area) <= 1e-12) continue;  // edge-on: covers nothing
                    double w0 =
                        ((px[1].x - p.x) * (px[2].y - p.y) - (px[2].x - p.x) * (px[1].y - p.y)) /
                        area;
                    double w1 =
                        ((px[2].x - p.x) * (px[0].y - p.y) - (px[0].x - p.x) * (px[2].y - p.y)) /
                        area;
                    double w2 = 1.0 - w0 - w1;
                    if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
                    double d = w0 * z[0] + w1 * z[1] + w2 * z[2];
                    if (clamp) d = std::clamp(d, 0.0, 1.0);
                    if (d < 0.0 || d > 1.0) continue;
                    if (d < ref.depth[t]) {
                        ref.depth[t] = d;
                        ref.grad[t] = g;
                    }
                }
            }
        }
    }
    return ref;
}

// Renders one map and reads it back as floats (D16 converted from unorm).
std::vector<float> renderMap(gpu::Device& device, const scene::Scene& s, const glm::mat4& viewProj,
                             const glm::vec3& sceneOffset, const render::LightDepthOptions& o) {
    render::GpuScene gpuScene(device, s);
    render::LightDepthPass pass(device);
    graph::GraphExecutor exec(device);
    const uint32_t res = o.resolution;
    gpu::Buffer dst = render::makeReadbackBuffer(device, {res, res, 1, o.format});
    {
        graph::RenderGraph g;
        auto buffers = render::importScene(g, gpuScene);
        graph::ImageHandle depth = pass.add(g, gpuScene, buffers, viewProj, sceneOffset, o);
        render::addImageReadback(g, depth, dst);
        gpu::FrameSubmitter frames(device, 1);
        exec.record(g, frames.begin());
        frames.submit();
        frames.waitIdle();
    }
    std::vector<float> out(size_t(res) * res);
    if (o.format == VK_FORMAT_D16_UNORM) {
        const auto* d = static_cast<const uint16_t*>(dst.mapped());
        for (size_t i = 0; i < out.size(); ++i) out[i] = float(d[i]) / 65535.0f;
    } else {
        const auto* d = static_cast<const float*>(dst.mapped());
        std::copy(d, d + out.size(), out.begin());
    }
    return out;
}

// The plane-and-box scene far from the world origin, seen by an oblique directional light fitted
// to it: exercises the camera-relative offset as well as the projection.
struct ObliqueSetup {
    scene::Scene scene = planeAndBox();
    glm::vec3 sceneOffset{0.0f};
    view::LightSpace light;

    ObliqueSetup() {
        scene.origin = {1000.0, 0.0, 2000.0};
        const glm::dvec3 camera = scene.origin + glm::dvec3(3.0, 2.0, 5.0);
        sceneOffset = glm::vec3(scene.origin - camera);
        view::Box box;
        for (const auto& m : scene.meshes)
            for (const glm::vec3& p : m.positions) box.extend(p + sceneOffset);
        view::Light l;
        l.direction = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f));
        light = view::fitLight(l, camera, box);
    }
};

void expectMatchesReference(const std::vector<float>& got, const Reference& ref, float tol) {
    size_t compared = 0, empty = 0;
    const uint32_t res = uint32_t(std::lround(std::sqrt(double(got.size()))));
    for (size_t i = 0; i < got.size(); ++i) {
        if (ref.nearEdge[i]) continue;  // coverage of a grazed edge is the rasteriser's call
        if (ref.depth[i] == 1.0) {
            ++empty;
            EXPECT_EQ(got[i], 1.0f) << "uncovered texel " << i % res << "," << i / res;
        } else {
            ++compared;
            EXPECT_NEAR(got[i], ref.depth[i], tol) << "texel " << i % res << "," << i / res;
        }
    }
    EXPECT_GT(compared, got.size() / 4) << "the scene should cover much of the map";
    EXPECT_GT(empty, size_t(0)) << "the oblique plane should leave the map's corners empty";
}

}  // namespace

using LightDepthTest = GpuTest;

TEST_F(LightDepthTest, MatchesCpuRasterOfPlaneAndBox) {
    ObliqueSetup setup;
    render::LightDepthOptions o;
    o.resolution = 128;
    o.depthClamp = device().features().depthClamp;
    std::vector<float> got =
        renderMap(device(), setup.scene, setup.light.viewProj, setup.sceneOffset, o);
    Reference ref =
        cpuReference(setup.scene, setup.light.viewProj, setup.sceneOffset, 128, o.depthClamp);
    expectMatchesReference(got, ref, 1e-5f);
}

TEST_F(LightDepthTest, D16MatchesCpuRasterWithinQuantisation) {
    ObliqueSetup setup;
    render::LightDepthOptions o;
    o.resolution = 128;
    o.format = VK_FORMAT_D16_UNORM;
    o.depthClamp = device().features().depthClamp;
    std::vector<float> got =
        renderMap(device(), setup.scene, setup.light.viewProj, setup.sceneOffset, o);
    Reference ref =
        cpuReference(setup.scene, setup.light.viewProj, setup.sceneOffset, 128, o.depthClamp);
    expectMatchesReference(got, ref, 1.0f / 65535.0f + 1e-6f);
}

TEST_F(LightDepthTest, SlopeAndConstantBiasPushDepthAway) {
    ObliqueSetup setup;
    render::LightDepthOptions o;
    o.resolution = 128;
    o.depthClamp = device().features().depthClamp;
    o.depthBiasConstant = 4.0f;
    o.depthBiasSlope = 2.0f;
    std::vector<float> got =
        renderMap(device(), setup.scene, setup.light.viewProj, setup.sceneOffset, o);
    Reference ref =
        cpuReference(setup.scene, setup.light.viewProj, setup.sceneOffset, 128, o.depthClamp);
    size_t compared = 0;
    for (size_t i = 0; i < got.size(); ++i) {
        if (ref.nearEdge[i]) continue;
        if (ref.depth[i] == 1.0) {
            EXPECT_EQ(got[i], 1.0f);
            continue;
        }
        // Vulkan: o = m * slope + r * constant, m = the max depth slope (sqrt(dx^2 + dy^2) or an
        // approximation between max(|dx|, |dy|) and |dx| + |dy|), r <= 2^-23 for D32 depths < 1.
        const glm::dvec2 g = glm::abs(ref.grad[i]);
        const double lo = std::max(g.x, g.y) * o.depthBiasSlope;
        const double hi =
            (g.x + g.y) * o.depthBiasSlope + std::ldexp(1.0, -23) * o.depthBiasConstant;
        const double expLo = std::min(1.0, ref.depth[i] + lo) - 1e-5;
        const double expHi = std::min(1.0, ref.depth[i] + hi) + 1e-5;
        EXPECT_GE(got[i], expLo) << "texel " << i;
        EXPECT_LE(got[i], expHi) << "texel " << i;
        if (lo > 1e-4 && ref.depth[i] + hi < 1.0) ++compared;  // the bias is clearly visible here
    }
    EXPECT_GT(compared, got.size() / 8) << "the oblique plane should have a measurable slope";
}

TEST_F(LightDepthTest, DepthClampKeepsOccludersInFrontOfNearPlane) {
    if (!device().features().depthClamp) GTEST_SKIP() << "device lacks depthClamp";
    // Ground at y = 0 and an occluder at y = 5, but the light is fitted to y in [-1, 1] only,
    // so the occluder lies in front of the near plane (the IZB fits to receivers like this).
    scene::Scene s;
    s.materials.push_back({});
    scene::Mesh mesh;
    addQuad(mesh, {-4, 0, -4}, {-4, 0, 4}, {4, 0, 4}, {4, 0, -4});
    addQuad(mesh, {-1, 5, -1}, {-1, 5, 1}, {1, 5, 1}, {1, 5, -1});
    s.meshes.push_back(std::move(mesh));
    view::Box box;
    box.extend({-4, -1, -4});
    box.extend({4, 1, 4});
    view::Light l;
    l.direction = {0.0f, -1.0f, 0.0f};
    view::LightSpace ls = view::fitLight(l, glm::dvec3(0.0), box);

    const uint32_t res = 64;
    render::LightDepthOptions o;
    o.resolution = res;
    std::vector<float> clamped = renderMap(device(), s, ls.viewProj, glm::vec3(0.0f), o);
    o.depthClamp = false;
    std::vector<float> clipped = renderMap(device(), s, ls.viewProj, glm::vec3(0.0f), o);
    // The occluder covers the middle quarter of the map (x, z in [-1, 1] of [-4, 4]).
    for (uint32_t y = 0; y < res; ++y) {
        for (uint32_t x = 0; x < res; ++x) {
            const size_t i = size_t(y) * res + x;
            const bool inner = x >= res * 3 / 8 + 1 && x < res * 5 / 8 - 1 &&
                               y >= res * 3 / 8 + 1 && y < res * 5 / 8 - 1;
            const bool outer = x < res * 3 / 8 - 1 || x >= res * 5 / 8 + 1 || y < res * 3 / 8 - 1 ||
                               y >= res * 5 / 8 + 1;
            if (inner) {
                EXPECT_EQ(clamped[i], 0.0f) << "occluder clamped to 0, " << x << "," << y;
            }
            if (inner || outer) {
                EXPECT_NEAR(clipped[i], 0.5f, 1e-5f)
                    << "ground, occluder clipped, " << x << "," << y;
            }
            if (outer) {
                EXPECT_NEAR(clamped[i], 0.5f, 1e-5f) << "ground, " << x << "," << y;
            }
        }
    }
}

TEST_F(LightDepthTest, RefusesDepthClampWithoutTheFeature) {
    gpu::Features noClamp = device().features();
    noClamp.depthClamp = false;
    render::LightDepthOptions o;
    o.depthClamp = true;
    try {
        render::LightDepthPass::checkOptions(noClamp, o);
        ADD_FAILURE() << "depth clamp without the feature was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("depthClamp"), std::string::npos) << e.what();
    }
    o.depthClamp = false;
    EXPECT_NO_THROW(render::LightDepthPass::checkOptions(noClamp, o));

    // On a device that really lacks it, add() itself refuses.
    if (!device().features().depthClamp) {
        scene::Scene s = planeAndBox();
        render::GpuScene gpuScene(device(), s);
        render::LightDepthPass pass(device());
        graph::RenderGraph g;
        auto buffers = render::importScene(g, gpuScene);
        o.depthClamp = true;
        EXPECT_THROW(pass.add(g, gpuScene, buffers, glm::mat4(1.0f), glm::vec3(0.0f), o),
                     std::runtime_error);
    }
}

TEST_F(LightDepthTest, RefusesBadResolutionFormatAndBias) {
    const gpu::Features& f = device().features();
    render::LightDepthOptions o;
    o.depthClamp = false;
    o.resolution = 0;
    EXPECT_THROW(render::LightDepthPass::checkOptions(f, o), std::runtime_error);
    o.resolution = f.maxImageDimension2D + 1;
    EXPECT_THROW(render::LightDepthPass::checkOptions(f, o), std::runtime_error);
    o.resolution = 256;
    o.format = VK_FORMAT_D24_UNORM_S8_UINT;
    EXPECT_THROW(render::LightDepthPass::checkOptions(f, o), std::runtime_error);
    o.format = VK_FORMAT_R32_SFLOAT;
    EXPECT_THROW(render::LightDepthPass::checkOptions(f, o), std::runtime_error);
    o.format = VK_FORMAT_D32_SFLOAT;
    o.depthBiasSlope = std::numeric_limits<float>::infinity();
    EXPECT_THROW(render::LightDepthPass::checkOptions(f, o), std::runtime_error);
    o.depthBiasSlope = 1.0f;
    EXPECT_NO_THROW(render::LightDepthPass::checkOptions(f, o));
}

}  // namespace shadowlab::test
