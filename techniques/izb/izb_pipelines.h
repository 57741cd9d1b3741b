#pragma once
// The IZB technique's pipelines, created once per technique instance for its layout and
// conservative path (and the statistics passes only when izb.stats is on).

#include <optional>

#include "framework/gpu/pipeline.h"
#include "techniques/izb/izb_types.h"

namespace shadowlab::izb {

// Which pipelines a technique instance needs (each a shader variant of its own where lavapipe
// would pay for the unused code).
struct PipelineOptions {
    Layout layout = Layout::Linked;
    Path path = Path::Geometry;
    bool stats = false;    // izb.stats
    bool spp32 = false;    // 32 samples per pixel
    bool approx = false;   // 32 spp: the paper's approximate insertion
    bool lut = false;      // 32 spp: the coverage table
    bool layered = false;  // the build routes pixels to layers (fit = cascades, hot spot)
    bool hotspot = false;  // izb.hotspot
    bool work = false;     // izb.work: the traversal's counting variants and the work passes
    AlphaTest alpha = AlphaTest::Exact;  // izb.alpha: the traversal's variant for alpha scenes
    bool compute = false;  // izb.traverse resolved to compute: izb_traverse.comp, no raster
};

struct IzbPipelines {
    IzbPipelines(gpu::Device& device, const PipelineOptions& options);
    ~IzbPipelines();
    IzbPipelines(const IzbPipelines&) = delete;
    IzbPipelines& operator=(const IzbPipelines&) = delete;

    // The traversal for a scene with alpha-tested meshes (options.alpha's variant) or without;
    // the alpha variant is built on the first frame that needs it.
    const gpu::Pipeline& traversal(bool alpha) const;
    // The same for the compute path (options.compute): phase 0 (per triangle) or 1 (queued tiles).
    const gpu::Pipeline& computeTraversal(bool alpha, int phase) const;

    gpu::Device& device;
    PipelineOptions options;
    VkSampler sampler = VK_NULL_HANDLE;  // nearest: the passes read the G-buffer texel by texel
    gpu::Pipeline build;                 // linked (1 or 32 spp)
    gpu::Pipeline count, scatter;        // compact (with render::PrefixSum between them)
    gpu::Pipeline traverse, resolve;     // traverse: the raster traversal or the compute phase 0
    gpu::Pipeline traverseQueued, traverseTiles;        // compute: phase 1, izb_traverse_tiles.comp
    gpu::Pipeline stats, duality;                       // izb.stats (duality: 1 spp)
    gpu::Pipeline maskImage;                            // 32 spp: the masks as debug images
    gpu::Pipeline hotspotCount, hotspotSetup;           // izb.hotspot (izb_hotspot.h)
    gpu::Pipeline workLengths, workReduce, workPixels;  // izb.work (izb_work_passes.h)

  private:
    mutable std::optional<gpu::Pipeline> m_traverseAlpha;  // either path's
    mutable std::optional<gpu::Pipeline> m_traverseQueuedAlpha;
};

}  // namespace shadowlab::izb
