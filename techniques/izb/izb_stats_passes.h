#pragma once
// izb.stats: list-length statistics over the built lists (before the traversal changes them)
// and the two debug images: `list_length` per light texel, and `pixel_list_length`, per eye
// pixel the length of the list its sample joined (the duality view).

#include "framework/shadow/technique.h"
#include "techniques/izb/izb_pipelines.h"

namespace shadowlab::izb {

// 32 spp masks (the resolve's input) as the debug images mask_low / mask_high (bits 0-15 and
// 16-31 as exact integers in float images).
std::vector<std::pair<std::string, graph::ImageHandle>> addMaskImages(IzbFrame& frame,
                                                                      const IzbPipelines& pipes,
                                                                      graph::BufferHandle masks);

// Adds the passes; `statsHost` (host-visible, sizeof(ListStats)) holds the statistics once the
// frame completed. Returns the debug images.
std::vector<std::pair<std::string, graph::ImageHandle>> addStatistics(IzbFrame& frame,
                                                                      const IzbPipelines& pipes,
                                                                      const Lists& lists,
                                                                      const gpu::Buffer& statsHost);

}  // namespace shadowlab::izb
