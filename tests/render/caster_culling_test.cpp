// Caster clusters: they partition every mesh's triangles, with bounds that hold them.

#include <gtest/gtest.h>

#include "framework/render/caster_culling.h"
#include "framework/scene/procedural.h"
#include "tests/gpu/gpu_test_env.h"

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
    std::vector<render::CasterCluster> clusters = render::makeClusters(gpu);
    ASSERT_FALSE(clusters.empty());
    size_t total = 0;
    for (const render::DrawRange& d : gpu.draws()) total += d.indexCount;
    size_t covered = 0;
    uint32_t next = clusters.front().firstIndex;
    for (const render::CasterCluster& c : clusters) {
        EXPECT_EQ(c.firstIndex, next) << "clusters are consecutive";
        EXPECT_LE(c.indexCount, 3 * render::kClusterTriangles);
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
    for (const render::CasterCluster& c : clusters) {
        if (c.vertexOffset != gpu.draws().front().vertexOffset) break;
        for (uint32_t i = c.firstIndex; i < c.firstIndex + c.indexCount; ++i) {
            glm::vec3 p = m->positions[m->indices[i - gpu.draws().front().firstIndex]];
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, glm::vec3(c.lo))) &&
                        glm::all(glm::lessThanEqual(p, glm::vec3(c.hi))));
        }
    }
}

}  // namespace shadowlab::test
