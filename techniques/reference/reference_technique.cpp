// The Embree reference as a shadow technique: its visibility is traced on the CPU (same samples
// as the G-buffer, or the independent antialiased truth), cached on disk, and uploaded into the
// frame's graph so it is shaded and compared like any GPU technique.

#include <array>
#include <chrono>

#include "framework/gpu/device.h"
#include "framework/shadow/registry.h"
#include "techniques/reference/host_technique.h"
#include "techniques/reference/reference_cache.h"
#include "techniques/reference/reference_tracer.h"

namespace shadowlab::reference {

namespace {

using shadow::ParamDecl;

// What the reference traces: the G-buffer's own samples, or the antialiased truth.
enum class Mode { SameSamples, Truth };
constexpr std::array<std::pair<Mode, const char*>, 2> enumNames(Mode) {
    return {{{Mode::SameSamples, "same-samples"}, {Mode::Truth, "truth"}}};
}

class ReferenceTechnique final : public shadow::ShadowTechnique {
  public:
    ReferenceTechnique(gpu::Device& device, const shadow::ParamSet& params)
        : m_device(device),
          m_mode(params.get<Mode>("mode")),
          m_spp(int(params.get<shadow::Spp>("spp"))),
          m_rays(int(params.getInt("rays"))),
          m_useCache(params.getBool("cache")) {
        m_options.threads = unsigned(params.getInt("threads"));
        m_options.stats = &m_stats;
        m_deviceName = device.info().name;
        m_options.progress = true;
    }

    shadow::HostNeeds hostNeeds() const override {
        return m_mode == Mode::Truth ? shadow::HostNeeds::Scene
                                     : shadow::HostNeeds::SceneAndGBuffer;
    }

    void runOnHost(const shadow::HostFrame& frame) override {
        auto start = std::chrono::steady_clock::now();
        // The BVH depends only on the scene; rebuilt when another scene (or an edited one)
        // comes in.
        if (!m_embree || m_scenePtr != &frame.scene) {
            m_embree = std::make_unique<EmbreeScene>(frame.scene);
            m_scenePtr = &frame.scene;
            m_buildMs = msSince(start);
        }
        m_cacheHit = false;
        m_stats = {};
        m_pureTraceMs = 0.0;
        m_hashMs = 0.0;
        CacheKey key;
        if (m_useCache) {
            key = cacheKey(frame);
            if (auto cached = m_cache.load(key)) {
                m_visibility = std::move(*cached);
                m_cacheHit = true;
            }
        }
        if (!m_cacheHit) {
            // trace_ms covers Embree alone; host_ms adds the G-buffer conversion (large
            // first-touch allocations) and the cache.
            if (m_mode == Mode::Truth) {
                auto traceStart = std::chrono::steady_clock::now();
                m_visibility = traceTruth(*m_embree, frame.view, m_rays, m_options);
                m_pureTraceMs = msSince(traceStart);
            } else {
                toTracer(*frame.gbuffer, m_tracerGBuffer);
                auto traceStart = std::chrono::steady_clock::now();
                m_visibility =
                    traceSameSamples(*m_embree, m_tracerGBuffer, frame.view, m_spp, m_options)
                        .visibility;
                m_pureTraceMs = msSince(traceStart);
            }
            if (m_useCache) m_cache.store(key, m_visibility);
        }
        m_traceMs = msSince(start);
        m_primaryRays = double(m_stats.primaryRays);
        m_shadowRays = double(m_stats.shadowRays);
    }

    shadow::TechniqueOutput addPasses(shadow::FrameContext& ctx) override {
        const uint32_t w = ctx.view.width, h = ctx.view.height;
        if (m_visibility.width != w || m_visibility.height != h) {
            throw std::logic_error("reference: runOnHost did not run for this frame size");
        }
        graph::ImageHandle vis =
            uploadVisibility(m_device, ctx.graph, "visibility/reference", m_visibility, m_staging);
        return {vis, {}};
    }

    int samplesPerPixel() const override { return m_mode == Mode::Truth ? m_rays : m_spp; }
    std::map<std::string, double> counters() const override {
        return {{"host_ms", m_traceMs},
                {"trace_ms", m_pureTraceMs},
                {"bvh_build_ms", m_buildMs},
                {"gbuffer_hash_ms", m_hashMs},
                {"primary_rays", m_primaryRays},
                {"shadow_rays", m_shadowRays},
                {"cache_hit", m_cacheHit ? 1.0 : 0.0}};
    }
    uint64_t persistentBytes() const override { return m_staging.handle() ? m_staging.size() : 0; }

  private:
    // Same samples: the key holds a hash of the very samples traced (counter gbuffer_hash_ms).
    CacheKey cacheKey(const shadow::HostFrame& frame) {
        KeyInputs in{m_embree->contentHash(),
                     m_mode == Mode::Truth ? "truth" : "same",
                     m_mode == Mode::Truth ? m_rays : m_spp,
                     m_deviceName,
                     {}};
        if (m_mode == Mode::SameSamples) {
            auto start = std::chrono::steady_clock::now();
            const shadow::HostGBuffer& g = *frame.gbuffer;
            in.gbuffer =
                gbufferHash(g.position.width, g.position.height, g.position.data, g.geoNormal.data);
            m_hashMs = msSince(start);
        }
        return ReferenceCache::key(in, frame.view);
    }

    static double msSince(std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t)
            .count();
    }

    gpu::Device& m_device;
    Mode m_mode;
    int m_spp;
    int m_rays;
    bool m_useCache;
    TraceOptions m_options;
    ReferenceCache m_cache;
    std::unique_ptr<EmbreeScene> m_embree;
    const scene::Scene* m_scenePtr = nullptr;
    metrics::ImageF m_visibility;
    HostGBuffer m_tracerGBuffer;
    gpu::Buffer m_staging;
    std::string m_deviceName;
    TraceStats m_stats;
    double m_traceMs = 0.0, m_pureTraceMs = 0.0, m_buildMs = 0.0, m_hashMs = 0.0,
           m_primaryRays = 0.0, m_shadowRays = 0.0;
    bool m_cacheHit = false;
};

const shadow::TechniqueInfo kReference{
    "reference",
    "exact visibility by Embree ray tracing on the CPU (the ground truth every technique is judged "
    "against)",
    {
        ParamDecl::enumeration(
            "mode", Mode::SameSamples,
            "same-samples: the G-buffer's own samples; truth: N primary rays per pixel, each "
            "with its shadow ray (antialiased ground truth)"),
        ParamDecl::enumeration(
            "spp", shadow::Spp::One,
            "same-samples: 1 ray per pixel, or the 32 footprint samples the 32-spp IZB tests")
            .when("mode", {"same-samples"}),
        ParamDecl::integer("rays", 32, 1, 256, "truth: primary rays per pixel")
            .when("mode", {"truth"}),
        ParamDecl::boolean("cache", true,
                           "reuse traced results from the disk cache ($SHADOWLAB_CACHE)"),
        ParamDecl::integer("threads", 0, 0, 256, "worker threads, 0 = all cores"),
    },
    [](gpu::Device& device, const shadow::ParamSet& p) {
        return std::make_unique<ReferenceTechnique>(device, p);
    },
    {
        shadow::OutputDecl::counter("host_ms", "ms",
                                    "the host stage: trace, conversion, cache and its key"),
        shadow::OutputDecl::counter("trace_ms", "ms", "Embree alone (0 on a cache hit)"),
        shadow::OutputDecl::counter("bvh_build_ms", "ms", "the BVH build when a scene came in"),
        shadow::OutputDecl::counter(
            "gbuffer_hash_ms", "ms",
            "same samples with the cache: hashing the G-buffer for its key"),
        shadow::OutputDecl::counter("primary_rays", "rays", "truth: primary rays"),
        shadow::OutputDecl::counter("shadow_rays", "rays", "shadow rays traced"),
        shadow::OutputDecl::counter("cache_hit", "0 or 1", "1: read from the disk cache"),
    }};
SHADOWLAB_REGISTER_TECHNIQUE(kReference);

}  // namespace

}  // namespace shadowlab::reference
