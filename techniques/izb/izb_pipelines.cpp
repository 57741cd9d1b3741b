#include "techniques/izb/izb_pipelines.h"

#include "framework/gpu/device.h"
#include "framework/render/gpu_scene.h"
#include "shaders/izb_build32_comp_approx.h"
#include "shaders/izb_build32_comp_approx_layered.h"
#include "shaders/izb_build32_comp_exact.h"
#include "shaders/izb_build32_comp_exact_layered.h"
#include "shaders/izb_build_comp_layered.h"
#include "shaders/izb_build_comp_single.h"
#include "shaders/izb_count_comp.h"
#include "shaders/izb_duality_comp.h"
#include "shaders/izb_hotspot_count_comp.h"
#include "shaders/izb_hotspot_setup_comp.h"
#include "shaders/izb_mask_image_comp.h"
#include "shaders/izb_resolve_comp.h"
#include "shaders/izb_scatter_comp.h"
#include "shaders/izb_stats_comp.h"
#include "shaders/izb_traverse32_frag_exact.h"
#include "shaders/izb_traverse32_frag_exact_work.h"
#include "shaders/izb_traverse32_frag_lut.h"
#include "shaders/izb_traverse32_frag_lut_work.h"
#include "shaders/izb_traverse_compact_frag.h"
#include "shaders/izb_traverse_compact_frag_work.h"
#include "shaders/izb_traverse_frag.h"
#include "shaders/izb_traverse_frag_work.h"
#include "shaders/izb_traverse_geom.h"
#include "shaders/izb_traverse_geom_work.h"
#include "shaders/izb_traverse_tri_geom.h"
#include "shaders/izb_traverse_tri_geom_work.h"
#include "shaders/izb_traverse_vert.h"
#include "shaders/izb_work_lengths_comp.h"
#include "shaders/izb_work_pixels_comp.h"
#include "shaders/izb_work_reduce_comp.h"

namespace shadowlab::izb {

namespace {

// Every IZB compute shader takes IzbPush (izb_interface.h); its bindings come from its SPIR-V.
gpu::Pipeline compute(gpu::Device& device, std::span<const uint32_t> spirv) {
    return gpu::createComputePipeline(device, spirv, sizeof(IzbPush));
}

using Spv = std::span<const uint32_t>;

Spv traverseFragment(const PipelineOptions& o) {
    if (o.layout == Layout::Compact)
        return o.work ? Spv(kIzbTraverseCompactFragWorkSpv) : Spv(kIzbTraverseCompactFragSpv);
    if (!o.spp32) return o.work ? Spv(kIzbTraverseFragWorkSpv) : Spv(kIzbTraverseFragSpv);
    if (o.lut) return o.work ? Spv(kIzbTraverse32FragLutWorkSpv) : Spv(kIzbTraverse32FragLutSpv);
    return o.work ? Spv(kIzbTraverse32FragExactWorkSpv) : Spv(kIzbTraverse32FragExactSpv);
}

Spv traverseGeometry(const PipelineOptions& o) {
    if (o.path == Path::Bbox)
        return o.work ? Spv(kIzbTraverseGeomWorkSpv) : Spv(kIzbTraverseGeomSpv);
    return o.work ? Spv(kIzbTraverseTriGeomWorkSpv) : Spv(kIzbTraverseTriGeomSpv);
}
}  // namespace

IzbPipelines::IzbPipelines(gpu::Device& dev, const PipelineOptions& o) : device(dev) {
    const Layout layout = o.layout;
    const bool spp32 = o.spp32, approx = o.approx, layered = o.layered;
    sampler = gpu::createNearestSampler(device);
    if (layout == Layout::Linked) {
        // Same bindings at 1 and 32 spp (binding 6: shadowed flags or masks).
        const Spv spv =
            !spp32 ? (layered ? Spv(kIzbBuildCompLayeredSpv) : Spv(kIzbBuildCompSingleSpv))
            : approx
                ? (layered ? Spv(kIzbBuild32CompApproxLayeredSpv) : Spv(kIzbBuild32CompApproxSpv))
                : (layered ? Spv(kIzbBuild32CompExactLayeredSpv) : Spv(kIzbBuild32CompExactSpv));
        build = compute(device, spv);
    } else {
        count = compute(device, kIzbCountCompSpv);
        scatter = compute(device, kIzbScatterCompSpv);
    }
    resolve = compute(device, kIzbResolveCompSpv);
    if (o.stats) {
        stats = compute(device, kIzbStatsCompSpv);
        if (!spp32) duality = compute(device, kIzbDualityCompSpv);
    }
    if (spp32) maskImage = compute(device, kIzbMaskImageCompSpv);
    if (o.work) {
        workLengths = compute(device, kIzbWorkLengthsCompSpv);
        workReduce = compute(device, kIzbWorkReduceCompSpv);
        if (!spp32) workPixels = compute(device, kIzbWorkPixelsCompSpv);
    }
    if (o.hotspot) {
        hotspotCount = compute(device, kIzbHotspotCountCompSpv);
        hotspotSetup = compute(device, kIzbHotspotSetupCompSpv);
    }
    // Test only (no writes): a fragment survives when the triangle's nearest depth is less
    // than the texel's farthest sample depth (empty texels hold 0: never).
    traverse = gpu::GraphicsPipelineBuilder(device)
                   .vertex(kIzbTraverseVertSpv)
                   .geometry(traverseGeometry(o))
                   .fragment(traverseFragment(o))
                   .vertexInput(sizeof(render::Vertex), {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}})
                   .depthFormat(kLightDepthFormat)
                   .depthTest(true, false, VK_COMPARE_OP_LESS)
                   .depthClamp(true)
                   .conservative(o.path == Path::Hardware)
                   .pushConstantBytes(sizeof(IzbPush))
                   .build();
}

IzbPipelines::~IzbPipelines() {
    vkDestroySampler(device.handle(), sampler, nullptr);
}

}  // namespace shadowlab::izb
