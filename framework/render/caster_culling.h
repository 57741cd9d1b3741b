#pragma once
// Caster culling against light frusta on the GPU: the scene's triangles in clusters (runs of
// kClusterTriangles consecutive triangles of one mesh; spatially sorted meshes make them
// compact), each cluster's box tested against every view's light volume (a LightXform buffer
// fitted the same frame, so the test cannot run on the host), giving one indirect draw per
// cluster and view (instanceCount 0 when culled). Used by shadow maps and, one view per
// cascade, by cascades (which also skip views that hold no sample).

#include <cstdint>
#include <string>
#include <vector>

#include "framework/gpu/pipeline.h"
#include "framework/gpu/resources.h"
#include "framework/graph/render_graph.h"
#include "framework/render/gpu_scene.h"

namespace shadowlab::render {

inline constexpr uint32_t kClusterTriangles = 2048;  // the default cluster size

// One cluster as caster_cull.comp reads it (std430, 48 bytes): local-space bounds.
struct CasterCluster {
    uint32_t firstIndex = 0, indexCount = 0;
    int32_t vertexOffset = 0;
    uint32_t pad = 0;
    glm::vec4 lo{0.0f}, hi{0.0f};
};

// The clusters of a scene in GpuScene's index order, at most `triangles` each (pure: tested
// without a device).
std::vector<CasterCluster> makeClusters(const render::GpuScene& scene,
                                        uint32_t triangles = kClusterTriangles);

struct CullResult {
    graph::BufferHandle indirect;  // views x clusters VkDrawIndexedIndirectCommand, view-major
    graph::BufferHandle stats;     // per view: {clusters drawn, triangles drawn}
};

class CasterCulling {
  public:
    // clusterTriangles: smaller clusters cull closer to the frusta (fewer triangles drawn) for
    // more cluster tests and indirect commands.
    CasterCulling(gpu::Device& device, const render::GpuScene& scene,
                  uint32_t clusterTriangles = kClusterTriangles);

    // xforms: `views` LightXform. active (optional): per view a uint, 0 = the view holds no
    // sample and draws nothing. frustumTest false: every cluster of an active view is drawn
    // (culling off, the views' gating kept). viewAsInstance: each command's firstInstance is its
    // view (needs drawIndirectFirstInstance), so one multi-draw can route every view's draws by
    // gl_InstanceIndex (the IZB's layers); otherwise 0. The pass is `<name>`.
    CullResult add(graph::RenderGraph& graph, graph::BufferHandle xforms, uint32_t views,
                   graph::BufferHandle active, const glm::vec3& sceneOffset,
                   const std::string& name, bool frustumTest = true,
                   bool viewAsInstance = false) const;

    uint32_t clusterCount() const { return m_count; }
    uint64_t persistentBytes() const { return m_clusters.size(); }

  private:
    gpu::Pipeline m_pipeline;
    gpu::Buffer m_clusters;
    uint32_t m_count = 0;
};

}  // namespace shadowlab::render
