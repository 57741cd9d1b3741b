#include "techniques/izb/izb_pipelines.h"

#include <stdexcept>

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
#include "shaders/izb_traverse32_frag_exact_alpha.h"
#include "shaders/izb_traverse32_frag_exact_alpha_fragment.h"
#include "shaders/izb_traverse32_frag_exact_work.h"
#include "shaders/izb_traverse32_frag_exact_work_alpha.h"
#include "shaders/izb_traverse32_frag_exact_work_alpha_fragment.h"
#include "shaders/izb_traverse32_frag_lut.h"
#include "shaders/izb_traverse32_frag_lut_alpha.h"
#include "shaders/izb_traverse32_frag_lut_alpha_fragment.h"
#include "shaders/izb_traverse32_frag_lut_work.h"
#include "shaders/izb_traverse32_frag_lut_work_alpha.h"
#include "shaders/izb_traverse32_frag_lut_work_alpha_fragment.h"
#include "shaders/izb_traverse_comp_phase0_compact.h"
#include "shaders/izb_traverse_comp_phase0_compact_alpha.h"
#include "shaders/izb_traverse_comp_phase0_compact_alpha_fragment.h"
#include "shaders/izb_traverse_comp_phase0_linked.h"
#include "shaders/izb_traverse_comp_phase0_linked_alpha.h"
#include "shaders/izb_traverse_comp_phase0_linked_alpha_fragment.h"
#include "shaders/izb_traverse_comp_phase0_spp32.h"
#include "shaders/izb_traverse_comp_phase0_spp32_alpha.h"
#include "shaders/izb_traverse_comp_phase0_spp32_alpha_fragment.h"
#include "shaders/izb_traverse_comp_phase0_spp32_lut.h"
#include "shaders/izb_traverse_comp_phase0_spp32_lut_alpha.h"
#include "shaders/izb_traverse_comp_phase0_spp32_lut_alpha_fragment.h"
#include "shaders/izb_traverse_comp_phase1_compact.h"
#include "shaders/izb_traverse_comp_phase1_compact_alpha.h"
#include "shaders/izb_traverse_comp_phase1_compact_alpha_fragment.h"
#include "shaders/izb_traverse_comp_phase1_linked.h"
#include "shaders/izb_traverse_comp_phase1_linked_alpha.h"
#include "shaders/izb_traverse_comp_phase1_linked_alpha_fragment.h"
#include "shaders/izb_traverse_comp_phase1_spp32.h"
#include "shaders/izb_traverse_comp_phase1_spp32_alpha.h"
#include "shaders/izb_traverse_comp_phase1_spp32_alpha_fragment.h"
#include "shaders/izb_traverse_comp_phase1_spp32_lut.h"
#include "shaders/izb_traverse_comp_phase1_spp32_lut_alpha.h"
#include "shaders/izb_traverse_comp_phase1_spp32_lut_alpha_fragment.h"
#include "shaders/izb_traverse_compact_frag.h"
#include "shaders/izb_traverse_compact_frag_alpha.h"
#include "shaders/izb_traverse_compact_frag_alpha_fragment.h"
#include "shaders/izb_traverse_compact_frag_alpha_fragment_work.h"
#include "shaders/izb_traverse_compact_frag_alpha_work.h"
#include "shaders/izb_traverse_compact_frag_work.h"
#include "shaders/izb_traverse_frag.h"
#include "shaders/izb_traverse_frag_alpha.h"
#include "shaders/izb_traverse_frag_alpha_fragment.h"
#include "shaders/izb_traverse_frag_alpha_fragment_work.h"
#include "shaders/izb_traverse_frag_alpha_work.h"
#include "shaders/izb_traverse_frag_work.h"
#include "shaders/izb_traverse_geom.h"
#include "shaders/izb_traverse_geom_alpha.h"
#include "shaders/izb_traverse_geom_alpha_work.h"
#include "shaders/izb_traverse_geom_work.h"
#include "shaders/izb_traverse_tiles_comp.h"
#include "shaders/izb_traverse_tri_geom.h"
#include "shaders/izb_traverse_tri_geom_alpha.h"
#include "shaders/izb_traverse_tri_geom_alpha_work.h"
#include "shaders/izb_traverse_tri_geom_work.h"
#include "shaders/izb_traverse_vert.h"
#include "shaders/izb_traverse_vert_alpha.h"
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

// The traversal's shader for a scene without alpha-tested meshes, or with them under izb.alpha.
enum class AlphaVariant { None, Exact, Fragment };

AlphaVariant alphaVariant(const PipelineOptions& o, bool alpha) {
    if (!alpha) return AlphaVariant::None;
    switch (o.alpha) {
        case AlphaTest::Exact:
            return AlphaVariant::Exact;
        case AlphaTest::Fragment:
            return AlphaVariant::Fragment;
    }
    return AlphaVariant::Exact;
}

// A geometry or vertex shader's variants: plain, izb.work's counts, alpha-testing (its UVs and
// material passed on, for either izb.alpha mode), both.
struct Variants {
    Spv plain, work, alpha, alphaWork;
    Spv pick(bool w, AlphaVariant a) const {
        return a != AlphaVariant::None ? (w ? alphaWork : alpha) : (w ? work : plain);
    }
};

// A fragment shader's variants: each izb.alpha mode is its own (IZB_ALPHA=1 or 2).
struct FragmentVariants {
    Variants exact;
    Spv fragment, fragmentWork;
    Spv pick(bool w, AlphaVariant a) const {
        return a == AlphaVariant::Fragment ? (w ? fragmentWork : fragment) : exact.pick(w, a);
    }
};

Spv traverseFragment(const PipelineOptions& o, AlphaVariant a) {
    if (o.layout == Layout::Compact)
        return FragmentVariants{
            {kIzbTraverseCompactFragSpv, kIzbTraverseCompactFragWorkSpv,
             kIzbTraverseCompactFragAlphaSpv, kIzbTraverseCompactFragAlphaWorkSpv},
            kIzbTraverseCompactFragAlphaFragmentSpv,
            kIzbTraverseCompactFragAlphaFragmentWorkSpv}
            .pick(o.work, a);
    if (!o.spp32)
        return FragmentVariants{{kIzbTraverseFragSpv, kIzbTraverseFragWorkSpv,
                                 kIzbTraverseFragAlphaSpv, kIzbTraverseFragAlphaWorkSpv},
                                kIzbTraverseFragAlphaFragmentSpv,
                                kIzbTraverseFragAlphaFragmentWorkSpv}
            .pick(o.work, a);
    if (o.lut)
        return FragmentVariants{{kIzbTraverse32FragLutSpv, kIzbTraverse32FragLutWorkSpv,
                                 kIzbTraverse32FragLutAlphaSpv, kIzbTraverse32FragLutWorkAlphaSpv},
                                kIzbTraverse32FragLutAlphaFragmentSpv,
                                kIzbTraverse32FragLutWorkAlphaFragmentSpv}
            .pick(o.work, a);
    return FragmentVariants{{kIzbTraverse32FragExactSpv, kIzbTraverse32FragExactWorkSpv,
                             kIzbTraverse32FragExactAlphaSpv, kIzbTraverse32FragExactWorkAlphaSpv},
                            kIzbTraverse32FragExactAlphaFragmentSpv,
                            kIzbTraverse32FragExactWorkAlphaFragmentSpv}
        .pick(o.work, a);
}

Spv traverseGeometry(const PipelineOptions& o, AlphaVariant a) {
    if (o.path == Path::Bbox)
        return Variants{kIzbTraverseGeomSpv, kIzbTraverseGeomWorkSpv, kIzbTraverseGeomAlphaSpv,
                        kIzbTraverseGeomAlphaWorkSpv}
            .pick(o.work, a);
    return Variants{kIzbTraverseTriGeomSpv, kIzbTraverseTriGeomWorkSpv, kIzbTraverseTriGeomAlphaSpv,
                    kIzbTraverseTriGeomAlphaWorkSpv}
        .pick(o.work, a);
}

// Test only (no writes): a fragment survives when the triangle's nearest depth is less than the
// texel's farthest sample depth (empty texels hold 0: never).
gpu::Pipeline traversalPipeline(gpu::Device& device, const PipelineOptions& o, bool alpha) {
    const AlphaVariant a = alphaVariant(o, alpha);
    return gpu::GraphicsPipelineBuilder(device)
        .vertex(alpha ? Spv(kIzbTraverseVertAlphaSpv) : Spv(kIzbTraverseVertSpv))
        .geometry(traverseGeometry(o, a))
        .fragment(traverseFragment(o, a))
        .vertexInput(sizeof(render::Vertex), {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}})
        .depthFormat(kLightDepthFormat)
        .depthTest(true, false, VK_COMPARE_OP_LESS)
        .depthClamp(true)
        .conservative(o.path == Path::Hardware)
        .pushConstantBytes(sizeof(IzbPush))
        .build();
}
// izb.traverse = compute: izb_traverse.comp's variant for the phase, the list walk and the alpha
// mode (izb.work has none: checkIzb refuses it).
struct ComputeWalk {
    Spv plain, exact, fragment;
    Spv pick(AlphaVariant a) const {
        return a == AlphaVariant::Exact ? exact : a == AlphaVariant::Fragment ? fragment : plain;
    }
};

Spv traverseCompute(const PipelineOptions& o, AlphaVariant a, int phase) {
    const bool compact = o.layout == Layout::Compact;
    if (phase == 0) {
        const ComputeWalk w = compact    ? ComputeWalk{kIzbTraverseCompPhase0CompactSpv,
                                                    kIzbTraverseCompPhase0CompactAlphaSpv,
                                                    kIzbTraverseCompPhase0CompactAlphaFragmentSpv}
                              : !o.spp32 ? ComputeWalk{kIzbTraverseCompPhase0LinkedSpv,
                                                       kIzbTraverseCompPhase0LinkedAlphaSpv,
                                                       kIzbTraverseCompPhase0LinkedAlphaFragmentSpv}
                              : o.lut    ? ComputeWalk{kIzbTraverseCompPhase0Spp32LutSpv,
                                                    kIzbTraverseCompPhase0Spp32LutAlphaSpv,
                                                    kIzbTraverseCompPhase0Spp32LutAlphaFragmentSpv}
                                         : ComputeWalk{kIzbTraverseCompPhase0Spp32Spv,
                                                    kIzbTraverseCompPhase0Spp32AlphaSpv,
                                                    kIzbTraverseCompPhase0Spp32AlphaFragmentSpv};
        return w.pick(a);
    }
    const ComputeWalk w =
        compact
            ? ComputeWalk{kIzbTraverseCompPhase1CompactSpv, kIzbTraverseCompPhase1CompactAlphaSpv,
                          kIzbTraverseCompPhase1CompactAlphaFragmentSpv}
        : !o.spp32
            ? ComputeWalk{kIzbTraverseCompPhase1LinkedSpv, kIzbTraverseCompPhase1LinkedAlphaSpv,
                          kIzbTraverseCompPhase1LinkedAlphaFragmentSpv}
        : o.lut
            ? ComputeWalk{kIzbTraverseCompPhase1Spp32LutSpv, kIzbTraverseCompPhase1Spp32LutAlphaSpv,
                          kIzbTraverseCompPhase1Spp32LutAlphaFragmentSpv}
            : ComputeWalk{kIzbTraverseCompPhase1Spp32Spv, kIzbTraverseCompPhase1Spp32AlphaSpv,
                          kIzbTraverseCompPhase1Spp32AlphaFragmentSpv};
    return w.pick(a);
}

// The raster traversal, or the compute path's phase 0.
gpu::Pipeline anyTraversal(gpu::Device& device, const PipelineOptions& o, bool alpha) {
    if (o.compute) return compute(device, traverseCompute(o, alphaVariant(o, alpha), 0));
    return traversalPipeline(device, o, alpha);
}
}  // namespace

IzbPipelines::IzbPipelines(gpu::Device& dev, const PipelineOptions& o) : device(dev), options(o) {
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
    traverse = anyTraversal(device, o, false);
    if (o.compute) {
        traverseTiles = compute(device, kIzbTraverseTilesCompSpv);
        traverseQueued = compute(device, traverseCompute(o, AlphaVariant::None, 1));
    }
}

const gpu::Pipeline& IzbPipelines::traversal(bool alpha) const {
    if (!alpha) return traverse;
    if (!m_traverseAlpha) m_traverseAlpha = anyTraversal(device, options, true);
    return *m_traverseAlpha;
}

const gpu::Pipeline& IzbPipelines::computeTraversal(bool alpha, int phase) const {
    if (!options.compute) throw std::logic_error("izb: the compute traversal was not built");
    if (phase == 0) return traversal(alpha);
    if (!alpha) return traverseQueued;
    if (!m_traverseQueuedAlpha)
        m_traverseQueuedAlpha =
            compute(device, traverseCompute(options, alphaVariant(options, true), 1));
    return *m_traverseQueuedAlpha;
}

IzbPipelines::~IzbPipelines() {
    vkDestroySampler(device.handle(), sampler, nullptr);
}

}  // namespace shadowlab::izb
