#pragma once
// The one interface every shadow technique implements. A technique adds its passes to the
// frame's render graph and returns its visibility image (fraction of the pixel's samples that
// see the light, 1 = lit, format render::kVisibilityFormat). Name its passes "<technique>.<pass>"
// so timings and reports group them.

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/graph/render_graph.h"
#include "framework/metrics/image.h"
#include "framework/render/frame_view.h"
#include "framework/render/gbuffer_pass.h"
#include "framework/render/gpu_scene.h"
#include "framework/shadow/params.h"

namespace shadowlab::gpu {
class Device;
}

namespace shadowlab::shadow {

// Everything a technique may read while adding passes for one frame.
struct FrameContext {
    gpu::Device& device;
    graph::RenderGraph& graph;
    const render::GpuScene& scene;
    render::SceneBuffers sceneBuffers;
    render::GBuffer gbuffer;
    const render::FrameView& view;
};

// The G-buffer on the host, for techniques that compute on the CPU (the Embree reference).
struct HostGBuffer {
    metrics::ImageF position;   // 4 channels: camera-relative xyz, view depth (0 = empty pixel)
    metrics::ImageF geoNormal;  // 3 channels, facing the viewer
};

// What a host (CPU) stage of a technique needs before its GPU passes are added.
enum class HostNeeds { None, Scene, SceneAndGBuffer };

// Samples per pixel a technique evaluates: the G-buffer's one, or the pixel's 32 footprint
// samples (sampling.h). A parameter of this type is written "1" or "32"; the value is the count.
enum class Spp { One = 1, ThirtyTwo = 32 };
constexpr std::array<std::pair<Spp, const char*>, 2> enumNames(Spp) {
    return {{{Spp::One, "1"}, {Spp::ThirtyTwo, "32"}}};
}

struct HostFrame {
    const scene::Scene& scene;
    const render::FrameView& view;
    const HostGBuffer* gbuffer = nullptr;  // set for HostNeeds::SceneAndGBuffer
};

struct TechniqueOutput {
    graph::ImageHandle visibility;
    // Technique-specific images (list lengths, cascade index, ...), by name.
    std::vector<std::pair<std::string, graph::ImageHandle>> debugImages;
};

class ShadowTechnique {
  public:
    virtual ~ShadowTechnique() = default;

    // Host stages run before addPasses; with SceneAndGBuffer the runner renders the frame's
    // G-buffer and reads it back first. GPU techniques keep None and never pay for a readback.
    virtual HostNeeds hostNeeds() const { return HostNeeds::None; }
    virtual void runOnHost(const HostFrame& /*frame*/) {}
    // The host stage as a pass of the technique's per-frame cost ("<technique>.<pass>"): the
    // frame runner times runOnHost (wall clock, the G-buffer readback left out) and reports it
    // among the GPU passes, so a CPU technique's time stands beside the raster ones. Empty:
    // the host stage is not a frame cost (the reference: the judge, cached on disk).
    virtual std::string hostPass() const { return {}; }

    virtual TechniqueOutput addPasses(FrameContext& ctx) = 0;

    // After the frame's submission completed: the technique's counters (list lengths,
    // fragments, rays, ...) and the bytes it holds outside the graph's transient heap.
    virtual std::map<std::string, double> counters() const { return {}; }
    // The samples per pixel its visibility is made of (1: the G-buffer's sample; 32: the
    // footprint samples of sampling.h): comparisons pick the same-samples reference by it.
    virtual int samplesPerPixel() const { return 1; }
    virtual uint64_t persistentBytes() const { return 0; }
};

}  // namespace shadowlab::shadow
