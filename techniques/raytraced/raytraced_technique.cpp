// A ray tracer as a contender: every frame, one Embree shadow ray per G-buffer sample (or the
// 32 footprint samples of sampling.h) on the CPU's cores, timed as the technique's pass
// `raytraced.trace`, so a report puts a CPU ray tracer's cost beside the raster techniques on
// the same machine. It shares the reference's tracer (the same shadow-ray origins, the same
// answers) but is not the judge: no disk cache, and its time counts.

#include <chrono>

#include "framework/gpu/device.h"
#include "framework/shadow/registry.h"
#include "techniques/reference/embree_scene.h"
#include "techniques/reference/host_technique.h"

namespace shadowlab::raytraced {

namespace {

using shadow::ParamDecl;

class RaytracedTechnique final : public shadow::ShadowTechnique {
  public:
    RaytracedTechnique(gpu::Device& device, const shadow::ParamSet& params)
        : m_device(device), m_spp(int(params.get<shadow::Spp>("spp"))) {
        m_options.threads = unsigned(params.getInt("threads"));
        m_options.stats = &m_stats;
    }

    shadow::HostNeeds hostNeeds() const override { return shadow::HostNeeds::SceneAndGBuffer; }
    std::string hostPass() const override { return "raytraced.trace"; }

    void runOnHost(const shadow::HostFrame& frame) override {
        // The BVH is built when a scene comes in (bvh_build_ms: the one cost carried across
        // frames, left out of the pass's time after the first frame); a moving object comes in
        // as another scene.
        if (!m_embree || m_scene != &frame.scene) {
            const auto start = std::chrono::steady_clock::now();
            m_embree = std::make_unique<reference::EmbreeScene>(frame.scene);
            m_scene = &frame.scene;
            m_buildMs =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
        }
        reference::toTracer(*frame.gbuffer, m_gbuffer);
        m_visibility =
            reference::traceSameSamples(*m_embree, m_gbuffer, frame.view, m_spp, m_options)
                .visibility;
    }

    shadow::TechniqueOutput addPasses(shadow::FrameContext& ctx) override {
        if (m_visibility.width != ctx.view.width || m_visibility.height != ctx.view.height)
            throw std::logic_error("raytraced: runOnHost did not run for this frame size");
        return {reference::uploadVisibility(m_device, ctx.graph, "visibility/raytraced",
                                            m_visibility, m_staging),
                {}};
    }

    int samplesPerPixel() const override { return m_spp; }
    std::map<std::string, double> counters() const override {
        return {{"shadow_rays", double(m_stats.shadowRays)}, {"bvh_build_ms", m_buildMs}};
    }
    uint64_t persistentBytes() const override { return m_staging.handle() ? m_staging.size() : 0; }

  private:
    gpu::Device& m_device;
    int m_spp;
    reference::TraceOptions m_options;
    reference::TraceStats m_stats;
    std::unique_ptr<reference::EmbreeScene> m_embree;
    const scene::Scene* m_scene = nullptr;
    reference::HostGBuffer m_gbuffer;
    metrics::ImageF m_visibility;
    gpu::Buffer m_staging;
    double m_buildMs = 0.0;
};

const shadow::TechniqueInfo kRaytraced{
    "raytraced",
    "Embree shadow rays on the CPU every frame, timed (a ray tracer as a contender; the "
    "reference's tracer without its cache)",
    {
        ParamDecl::enumeration(
            "spp", shadow::Spp::One,
            "1 ray per G-buffer sample, or one per footprint sample (as izb.spp)", true),
        ParamDecl::integer("threads", 0, 0, 256, "worker threads, 0 = all cores"),
    },
    [](gpu::Device& device, const shadow::ParamSet& p) {
        return std::make_unique<RaytracedTechnique>(device, p);
    },
    {
        shadow::OutputDecl::counter("shadow_rays", "rays", "shadow rays traced this frame"),
        shadow::OutputDecl::counter("bvh_build_ms", "ms",
                                    "the BVH build when the scene came in (not a frame cost)"),
    }};
SHADOWLAB_REGISTER_TECHNIQUE(kRaytraced);

}  // namespace

}  // namespace shadowlab::raytraced
