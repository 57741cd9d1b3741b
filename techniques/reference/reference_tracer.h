#pragma once
// The exact ray-traced reference (CPU, Embree). Two modes:
//  - same samples: the G-buffer's own samples (1 spp) or the 32 footprint samples of
//    framework/shadow/sampling.h (32 spp), so a GPU technique's error is measured on exactly the
//    points it shaded;
//  - truth: independent of the G-buffer, N primary rays per pixel, each followed by its shadow
//    ray.
// Both apply sampling.h's rules: shadow-ray origin p + ng * selfShadowEpsilon(p, radius), samples
// not facing the light or outside a spot cone are shadowed without tracing.
//
// Coordinates: samples are camera-relative (as in the G-buffer). Embree works in the scene's
// local coordinates: local = cameraRelative - view.sceneOffset, in fp32 exactly as the vertex
// shader's inverse. The spot light's local position is formed in double from the scene origin
// the EmbreeScene was built with: light.position - Scene::origin; its camera-relative position
// (for the facing and cone rules) is light.position - camera.position, also in double.
// Directional light: rays along -light.direction, tfar = +inf. Spot: rays to the light,
// tfar = distance - eps (the light itself never occludes).

#include <atomic>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "framework/metrics/image.h"
#include "framework/render/frame_view.h"
#include "techniques/reference/embree_scene.h"

namespace shadowlab::reference {

// A G-buffer read back from the GPU, row-major (row 0 = top). position: camera-relative xyz,
// w = linear view depth, w <= 0 = empty pixel. geoNormal: geometric normal facing the viewer
// (decoded from RGBA16F; need not be exactly unit).
struct HostGBuffer {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec4> position;
    std::vector<glm::vec3> geoNormal;
};

// Ray counts of one trace call (samples shadowed by rule or empty pixels shoot no ray).
struct TraceStats {
    uint64_t primaryRays = 0;  // truth only
    uint64_t shadowRays = 0;
};

struct TraceOptions {
    unsigned threads = 0;         // worker threads; 0 = all cores
    bool progress = false;        // print "% done" to stderr every ~2 s
    TraceStats* stats = nullptr;  // optional: receives the ray counts (overwritten)
    // For callers on another thread (the viewer): rows finished so far, and a flag that stops
    // the trace at the next row with reference::TraceCancelled (parallel_rows.h).
    std::atomic<uint32_t>* rowsDone = nullptr;
    const std::atomic<bool>* cancel = nullptr;
};

struct SameSamplesResult {
    metrics::ImageF visibility;   // 1 channel, 1 = lit; 32 spp: 1 - popcount(mask) / 32
    std::vector<uint32_t> masks;  // 32 spp only: per pixel, bit k = sample k shadowed
};

// spp: 1 (one ray per G-buffer sample) or 32 (the footprint samples). Empty pixels are lit
// (visibility 1, mask 0). Throws std::invalid_argument for another spp or a G-buffer whose size
// does not match view.width x view.height, std::runtime_error on an Embree error.
SameSamplesResult traceSameSamples(const EmbreeScene& scene, const HostGBuffer& gbuffer,
                                   const render::FrameView& view, int spp,
                                   const TraceOptions& options = {});

// raysPerPixel in [1, 256]. Ray i of a pixel goes through pixel offset truthSampleOffset(i, N);
// N = 1 is the pixel centre exactly. Primary rays span [near, far] in view depth, as the
// rasteriser clips; the hit's normal is Embree's Ng flipped to face the camera. Misses are lit.
// Returns the fraction of lit rays per pixel (1 channel).
metrics::ImageF traceTruth(const EmbreeScene& scene, const render::FrameView& view,
                           int raysPerPixel, const TraceOptions& options = {});

// Deterministic stratified pattern in [0, 1)^2 (Hammersley: x = (i + 0.5) / N, y = base-2
// radical inverse of i shifted by half a stratum): one point per column stratum, N = 1 -> centre.
glm::vec2 truthSampleOffset(int i, int n);

}  // namespace shadowlab::reference
