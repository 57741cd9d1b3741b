#pragma once
// The IZB technique's pipelines, created once per technique instance for its layout and
// conservative path (and the statistics passes only when izb.stats is on).

#include "framework/gpu/pipeline.h"
#include "techniques/izb/izb_types.h"

namespace shadowlab::izb {

struct IzbPipelines {
    // approx, lut: 32 spp insertion and coverage modes (each its own shader variant); layered:
    // the build routes pixels to layers (fit = cascades, hot spot), else its one-grid variant.
    IzbPipelines(gpu::Device& device, Layout layout, Path path, bool stats, bool spp32, bool approx,
                 bool lut, bool layered, bool hotspot);
    ~IzbPipelines();
    IzbPipelines(const IzbPipelines&) = delete;
    IzbPipelines& operator=(const IzbPipelines&) = delete;

    gpu::Device& device;
    VkSampler sampler = VK_NULL_HANDLE;  // nearest: the passes read the G-buffer texel by texel
    gpu::Pipeline build;                 // linked (1 or 32 spp)
    gpu::Pipeline count, scatter;        // compact (with render::PrefixSum between them)
    gpu::Pipeline traverse, resolve;
    gpu::Pipeline stats, duality;              // izb.stats (duality: 1 spp)
    gpu::Pipeline maskImage;                   // 32 spp: the masks as debug images
    gpu::Pipeline hotspotCount, hotspotSetup;  // izb.hotspot (izb_hotspot.h)
};

}  // namespace shadowlab::izb
