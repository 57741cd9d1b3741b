// Caster culling: the clusters partition every mesh's triangles with bounds that hold them, and
// culling against the fitted light frustum changes which clusters are drawn, never a pixel.

#include <gtest/gtest.h>

#include "framework/scene/procedural.h"
#include "techniques/shadowmap/caster_culling.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

class CasterCullingTest : public GpuTest {};

// Every index of every draw in exactly one cluster, clusters in order and at most
// kClusterTriangles long, each cluster's box holding its triangles.
TEST_F(CasterCullingTest, ClustersPartitionTheDrawsWithTightBounds) {
    scene::ProceduralParams params;
    params.seed = 3;
    params.triangleBudget = 20000;
    scene::Scene s = scene::makeProcedural("grassField", params);
    render::GpuScene gpu(device(), s);
    std::vector<shadowmap::CasterCluster> clusters = shadowmap::makeClusters(gpu);
    ASSERT_FALSE(clusters.empty());
    size_t total = 0;
    for (const render::DrawRange& d : gpu.draws()) total += d.indexCount;
    size_t covered = 0;
    uint32_t next = clusters.front().firstIndex;
    for (const shadowmap::CasterCluster& c : clusters) {
        EXPECT_EQ(c.firstIndex, next) << "clusters are consecutive";
        EXPECT_LE(c.indexCount, 3 * shadowmap::kClusterTriangles);
        EXPECT_EQ(c.indexCount % 3, 0u);
        next = c.firstIndex + c.indexCount;
        covered += c.indexCount;
        EXPECT_TRUE(c.lo.x <= c.hi.x && c.lo.y <= c.hi.y && c.lo.z <= c.hi.z);
    }
    EXPECT_EQ(covered, total);
    // Bounds hold their triangles: check the first mesh's clusters against its positions.
    const scene::Mesh* m = nullptr;
    for (const scene::Mesh& mesh : s.meshes)
        if (!mesh.indices.empty()) {
            m = &mesh;
            break;
        }
    ASSERT_NE(m, nullptr);
    for (const shadowmap::CasterCluster& c : clusters) {
        if (c.vertexOffset != gpu.draws().front().vertexOffset) break;
        for (uint32_t i = c.firstIndex; i < c.firstIndex + c.indexCount; ++i) {
            glm::vec3 p = m->positions[m->indices[i - gpu.draws().front().firstIndex]];
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, glm::vec3(c.lo))) &&
                        glm::all(glm::lessThanEqual(p, glm::vec3(c.hi))));
        }
    }
}

// Close to a grass field fitted to the visible samples, most clusters lie outside the light's
// volume: fewer triangles drawn, the same visibility bit for bit.
TEST_F(CasterCullingTest, CullingChangesDrawnTrianglesNotVisibility) {
    GeneratedView g(device(), "grassField", 3, 40000, {-0.5f, -0.7f, -0.4f}, 240, 135);
    view::Camera cam = g.view.camera;
    // Most of the way to the framing camera's target: most of the field leaves the view.
    scene::Bounds b = g.scene.bounds();
    const glm::dvec3 target = g.scene.origin + glm::dvec3(b.center());
    cam.position = cam.position + 0.93 * (target - cam.position);
    render::FrameView view =
        render::FrameView::make(cam, g.view.light, g.scene.origin, g.view.width, g.view.height);
    auto run = [&](bool cull, std::map<std::string, double>& counters) {
        shadow::ParamSet p = shadow::Registry::instance().defaults("shadowmap");
        p.assign(std::string("shadowmap.cull=") + (cull ? "true" : "false"));
        auto t = shadow::Registry::instance().get("shadowmap").create(device(), p);
        shadow::FrameOutputs out;
        out.visibility = true;
        shadow::FrameResult r = g.runner.run(view, t.get(), out);
        counters = r.counters;
        return r.visibility;
    };
    std::map<std::string, double> on, off;
    metrics::ImageF culled = run(true, on), all = run(false, off);
    EXPECT_EQ(culled.data, all.data);
    ASSERT_TRUE(on.count("caster_triangles_drawn"));
    std::printf("[ INFO     ] triangles drawn: %.0f of %zu (clusters %.0f of %.0f)\n",
                on["caster_triangles_drawn"], g.scene.triangleCount(), on["caster_clusters_drawn"],
                on["caster_clusters"]);
    EXPECT_LT(on["caster_triangles_drawn"], 0.9 * double(g.scene.triangleCount()));
    EXPECT_GT(on["caster_triangles_drawn"], 0.0);
}

}  // namespace shadowlab::test
