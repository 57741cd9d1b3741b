#pragma once
// After the build: the culling prepass (light-space depth = farthest sample depth per texel),
// the conservative light-space traversal of every occluder, and the resolve to visibility.

#include "framework/gpu/queries.h"
#include "framework/render/gpu_scene.h"
#include "techniques/izb/izb_pipelines.h"
#include "techniques/izb/izb_work_passes.h"

namespace shadowlab::izb {

// The light depth buffer the traversal tests against: each texel's farthest sample depth, 0
// where the list is empty. Switched off (cull = false) it is cleared to 1, so every traversal
// fragment passes: same visibility, more work.
graph::ImageHandle addCullPrepass(IzbFrame& frame, const Lists& lists, bool cull);

// Returns the lists after the traversal (shadowed flags set, shadowed samples unlinked or
// marked). `fragments`, when supported, counts the traversal's fragment-shader invocations.
// With layers: the traversal's draws per layer, from render::CasterCulling with the layer as
// each command's first instance (the clusters inside each layer's frustum; none for a layer
// without samples).
struct LayerDraws {
    graph::BufferHandle indirect;  // layers x perLayer VkDrawIndexedIndirectCommand
    uint32_t perLayer = 0;
    bool multiDraw = false;      // the device draws them with one call
    graph::BufferHandle active;  // per layer a uint, 0 = no samples (the compute path reads it)
};

// Without layerDraws every draw of the scene, instanced once per layer. With `work` (izb.work)
// the traversal's counting variants add to its counters and groups (their new versions are
// written back into *work).
[[nodiscard]] Lists addTraversal(IzbFrame& frame, const IzbPipelines& pipes, Layout layout,
                                 const Lists& lists, graph::ImageHandle lightDepth,
                                 const render::GpuScene& scene,
                                 const render::SceneBuffers& sceneBuffers,
                                 gpu::PipelineStatsQuery* fragments, const LayerDraws* layerDraws,
                                 WorkBuffers* work);

// The walk's bindings (izb_walk_*.glsl), the same in both traversals: the transform and the
// lists of the layout (bindings 0-7), and the scene's alpha tables where it has alpha-tested
// materials (11-13).
void bindWalk(const gpu::Pipeline& p, VkCommandBuffer cmd, graph::PassContext& c,
              const IzbFrame& frame, const IzbPipelines& pipes, bool linked, const Lists& lists,
              const render::SceneBuffers& sceneBuffers);

// The visibility image (render::kVisibilityFormat, 1 = lit).
graph::ImageHandle addResolve(IzbFrame& frame, const IzbPipelines& pipes,
                              graph::BufferHandle shadowed);

}  // namespace shadowlab::izb
