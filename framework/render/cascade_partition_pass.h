#pragma once
// The visible samples partitioned into cascades by view depth (DESIGN's `bounds` stage, per
// partition): the host's CascadeSet for the frame (split depths, host-fitted transforms), then
// on the GPU the SDSM splits (from the samples' depth range), each partition's sample count and
// light-view bounds, and the per-partition fit (fit = samples) with the active flags that skip
// empty cascades. Shared by techniques/cascades and (issue 7) the cascade-fitted IZB.

#include <cstdint>
#include <optional>
#include <string>

#include "framework/gpu/pipeline.h"
#include "framework/graph/render_graph.h"
#include "framework/render/bounds_pass.h"
#include "framework/render/cascade_set.h"

namespace shadowlab::render {

struct CascadeLayoutOptions {
    int count = 4;                                // cascades, 1..kMaxCascades
    SplitScheme splits = SplitScheme::Practical;  // Sdsm needs fit = Samples
    float lambda = 0.7f;                          // practical / sdsm weight of the log split
    CascadeFit fit = CascadeFit::Stable;
    float blend = 0.1f;          // blend band, fraction of a cascade (its samples count twice)
    uint32_t resolution = 2048;  // texels per side of each cascade's map or grid
    float marginTexels = 2.0f;   // fit = samples: whole texels around the partition
};

// Refuses combinations that cannot work (std::invalid_argument, one sentence): SDSM with a host
// fit, a count outside [1, kMaxCascades], lambda or blend out of range.
void checkCascadeLayout(const CascadeLayoutOptions& options);

// The frame's CascadeSet as the host knows it: splits of the camera depth range the scene
// reaches (not for SDSM, whose splits the GPU replaces), host fits (stable, tight) with slices
// reaching back over the previous blend band, statistics reset. Throws std::invalid_argument
// for a bad count or lambda (splitDistances) and for SDSM with a host fit.
CascadeSet hostCascadeSet(const FrameView& view, const scene::Bounds& localBounds,
                          const CascadeLayoutOptions& options);

class CascadePartitionPass {
  public:
    CascadePartitionPass(gpu::Device& device, bool sdsm);
    ~CascadePartitionPass();
    CascadePartitionPass(const CascadePartitionPass&) = delete;
    CascadePartitionPass& operator=(const CascadePartitionPass&) = delete;

    struct Result {
        graph::BufferHandle set;     // the CascadeSet, completed on the GPU
        graph::BufferHandle active;  // kMaxCascades uints: 1 = the cascade holds samples
    };
    // `set` holds hostCascadeSet's result (uploaded). Passes `<name>.depth_range` and
    // `<name>.splits` (SDSM), `<name>.partition`, `<name>.setup`.
    Result add(graph::RenderGraph& graph, const FrameView& view, graph::ImageHandle position,
               graph::BufferHandle set, const std::string& name) const;

  private:
    gpu::Device& m_device;
    bool m_sdsm;
    std::optional<BoundsPass> m_bounds;  // SDSM: the samples' view-depth range
    gpu::Pipeline m_splits, m_partition, m_setup;
    VkSampler m_sampler = VK_NULL_HANDLE;
};

}  // namespace shadowlab::render
