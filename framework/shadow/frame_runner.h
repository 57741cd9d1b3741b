#pragma once
// Runs one frame: G-buffer, a technique's passes (or constant visibility without one), shading,
// and the readbacks asked for. Shared by `shadowlab render`, the tests, and later the viewer
// and the comparison reports, so every caller measures the same frame the same way.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/gpu/allocation_check.h"
#include "framework/gpu/frame_submitter.h"
#include "framework/gpu/resources.h"
#include "framework/graph/executor.h"
#include "framework/metrics/image.h"
#include "framework/render/gbuffer_pass.h"
#include "framework/render/shade_pass.h"
#include "framework/shadow/technique.h"

namespace shadowlab::shadow {

struct FrameOutputs {
    bool lit = false;         // RGB, sRGB-encoded 0..1
    bool visibility = false;  // 1 channel, 1 = lit
    bool gbuffer = false;     // 8 channels: P.XYZ, viewDepth, N.XYZ (shading), depth
    bool debug = false;       // the technique's debug images (1-channel R32_SFLOAT each)
};

struct PassStat {
    std::string name;
    double gpuMs = 0.0;  // GPU timestamps; a host pass (ShadowTechnique::hostPass): CPU wall time
    bool technique = false;  // added by the technique (counts towards its cost)
};

struct FrameResult {
    std::vector<PassStat> passes;
    metrics::ImageF lit, visibility, gbuffer;
    std::vector<std::pair<std::string, metrics::ImageF>> debugImages;  // name -> image
    std::map<std::string, double> counters;
    uint64_t techniqueBytes = 0;  // technique's transients (unaliased) + its persistent memory
    uint64_t transientBytes = 0;  // the whole graph's heap
    uint64_t aliasingSavedBytes = 0;
    std::string dot;  // the compiled graph
};

class FrameRunner {
  public:
    // Refuses (gpu::AllocationRefused) a frame size the device cannot hold before anything is
    // allocated: checkFrameSize first.
    FrameRunner(gpu::Device& device, const render::GpuScene& scene, uint32_t width,
                uint32_t height);
    ~FrameRunner();

    // technique may be null: visibility 1 everywhere (the unshadowed baseline).
    FrameResult run(const render::FrameView& view, ShadowTechnique* technique,
                    const FrameOutputs& outputs);

    // The following frames render `scene` (which must outlive them): a moving object's new
    // GPU copy. The runner keeps its transient heap and host buffers, as a player keeps its
    // frame resources while an object moves; techniques see another scene and rebuild what
    // they derive from it.
    void setScene(const render::GpuScene& scene) { m_scene = &scene; }

    // The G-buffer of a view on the host (what host techniques receive).
    HostGBuffer readHostGBuffer(const render::FrameView& view);

    // What every frame of width x height allocates whatever the technique: the G-buffer, the
    // visibility and lit images (each against the image limits, together against the
    // device-local heap, as the graph places them in one heap) and the host readback buffers.
    // Throws gpu::AllocationRefused with one sentence naming the first that does not fit. Needs
    // no GPU work: callers check a size before loading a scene.
    static void checkFrameSize(const gpu::AllocationLimits& limits, uint32_t width,
                               uint32_t height);

  private:
    void submit(graph::RenderGraph& graph);

    gpu::Device& m_device;
    const render::GpuScene* m_scene;  // never null
    uint32_t m_width, m_height;
    render::GBufferPass m_gbuffer;
    render::ShadePass m_shade;
    graph::GraphExecutor m_executor;
    gpu::FrameSubmitter m_submitter;
    gpu::Buffer m_litHost, m_visHost, m_posHost, m_normalHost, m_geoHost, m_depthHost;
};

}  // namespace shadowlab::shadow
