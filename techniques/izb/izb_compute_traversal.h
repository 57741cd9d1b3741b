#pragma once
// izb.traverse = compute (izb_traverse.comp): the traversal as two compute dispatches over the
// scene's triangles instead of a conservative raster, walking the same lists with the same code.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "framework/gpu/resources.h"
#include "framework/render/gpu_scene.h"
#include "techniques/izb/izb_pipelines.h"

namespace shadowlab::izb {

// Coarse tiles the queue holds at first (8 bytes each: 512 KiB). A frame that asked for more
// than half of it doubles the next frame's, up to a storage binding's limit; tiles beyond it
// are walked by the invocation that queued them (correct, slower), counted as
// traverse_queue_spills.
constexpr uint32_t kQueueChunks = 1u << 16;
// Persistent workgroups of phase 1; their subgroups take the queued tiles in turn.
constexpr uint32_t kQueueGroups = 256;

// The draw table the shader finds each triangle's draw in (IZB_COMPUTE_DRAWS_MEMBERS): built
// once per scene on the host; its header's z (the queue's capacity) is set per frame.
struct ComputeDraws {
    std::vector<glm::uvec4> words;  // the header, then one uvec4 per draw
    uint32_t triangles = 0;
};
[[nodiscard]] ComputeDraws makeComputeDraws(const render::GpuScene& scene);

// The frame's inputs beyond the lists: the draw table and the layers' activity (per layer a
// uint, 0 = no samples: nothing walked), both imported into the graph.
struct ComputeInputs {
    graph::BufferHandle draws, active;
    uint32_t triangles = 0;
    uint32_t queueChunks = kQueueChunks;  // as in the draw table's header
};

struct ComputeTraversal {
    Lists lists;
    graph::BufferHandle queue;  // begins with IZB_COMPUTE_QUEUE_MEMBERS (the counters)
};

// izb.traverse.clear (the queue's header), izb.traverse.tiles (izb_traverse_tiles.comp) and
// izb.traverse (both phases).
[[nodiscard]] ComputeTraversal addComputeTraversal(IzbFrame& frame, const IzbPipelines& pipes,
                                                   Layout layout, const Lists& lists,
                                                   const render::SceneBuffers& sceneBuffers,
                                                   const ComputeInputs& inputs);

// Bytes of a chunk queue of `chunks` tiles (reported as bytes_traverse_queue).
constexpr VkDeviceSize queueBytes(uint32_t chunks) {
    return 16 + VkDeviceSize(chunks) * 8;
}

// What the compute traversal keeps across frames: the draw table (built for the first frame's
// scene and again when the scene changes), every layer's activity as 1 for fittings without
// per-layer activity, and the queue's header, read back for the counters.
class ComputeTraverser {
  public:
    explicit ComputeTraverser(gpu::Device& device);

    // The frame's traversal passes; `active` is the layers' activity (invalid: every layer).
    // The frame's push constants must already carry izb.cull's flag (kFlagCull).
    [[nodiscard]] Lists add(IzbFrame& frame, const IzbPipelines& pipes, Layout layout,
                            const Lists& lists, const render::GpuScene& scene,
                            const render::SceneBuffers& sceneBuffers, graph::BufferHandle active);
    // traverse_queue_tiles (coarse tiles asked for, spilled ones too), traverse_queue_spills,
    // bytes_traverse_queue; grows the next frame's queue (kQueueChunks).
    void addCounters(std::map<std::string, double>& counters) const;
    [[nodiscard]] VkDeviceSize persistentBytes() const {
        return m_draws.size() + m_allActive.size() + m_queueHost.size();
    }

  private:
    gpu::Device& m_device;
    gpu::Buffer m_draws, m_allActive, m_queueHost;
    const render::GpuScene* m_scene = nullptr;  // the draw table's
    uint32_t m_triangles = 0;
    mutable uint32_t m_queueChunks = kQueueChunks;  // the next frame's capacity
    uint32_t m_frameQueueChunks = kQueueChunks;     // the last recorded frame's
};

}  // namespace shadowlab::izb
