#pragma once
// The sequence of a view in motion (sweep_file.h's SequenceSpec): per frame, the camera and the
// light at t = frame / fps from the scene's animation, the moving object displaced (with its
// own GPU copy of the scene, rendered by one frame runner), and the truth and
// the same-samples reference of every frame, traced once per view (and samples per pixel) through
// the reference's disk cache. A run
// plays every frame with one technique instance (so whatever it keeps between frames counts)
// and gets the per-sequence metrics of results.h's "error_sequence".

#include <map>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/compare/sweep_file.h"
#include "apps/compare/video.h"
#include "apps/shadowlab/scene_setup.h"
#include "framework/metrics/image.h"
#include "framework/metrics/visibility_error.h"
#include "framework/render/gpu_scene.h"
#include "framework/shadow/frame_runner.h"

namespace shadowlab::compare {

// What a sequence run leaves besides its metrics: the frames of its videos (lit, and signed
// error against each frame's truth as run_images.h draws it) and the per-pixel excess flicker.
struct SequencePictures {
    VideoFrames lit, error;
    metrics::ImageF flicker;  // metrics::ExcessFlicker::perPixel, summed over the frame pairs
};

class SequenceContext {
  public:
    // `stillRunner` (the view's, on the scene as loaded) renders every frame when nothing in
    // the scene moves. The truth of every frame is traced with `truthRays` per pixel.
    SequenceContext(gpu::Device& device, const app::SceneSetup& setup,
                    shadow::FrameRunner& stillRunner, const ViewSpec& spec, int truthRays);

    // {"frames", "fps", "time_ms": {"median", "p95", "p99", "max", "cv", "per_frame"},
    // "error_same": {"mean_wrong_fraction", "worst_wrong_fraction", "worst_frame", "per_frame"},
    // "error_truth": {"mean_mae", "worst_mae", "worst_frame", "per_frame"}, "flicker":
    // metrics::ExcessFlicker as {"excess", "edge", "interior", "flickering"}, "counters":
    // {name: per_frame} for the technique's counters that change between frames, "time_drivers":
    // {name: Pearson correlation of the counter with the frame time}}. Frame 0 is warmed up
    // `warmup` times; each frame is then timed once. `pictures` (optional) receives the frames.
    nlohmann::json measure(shadow::ShadowTechnique* technique, int spp, int warmup,
                           SequencePictures* pictures = nullptr);

    // The truth's lit frames (traced on first use).
    VideoFrames truthVideo();

    size_t frames() const { return m_views.size(); }

  private:
    shadow::FrameRunner& runner(size_t frame);
    const std::vector<metrics::ImageF>& same(int spp);
    void traceTruth();

    gpu::Device& m_device;
    shadow::FrameRunner& m_stillRunner;
    SequenceSpec m_spec;
    int m_truthRays;
    std::vector<render::FrameView> m_views;
    // Per frame, traced with the truth: its visibility and lit image, pixels with geometry.
    std::vector<metrics::ImageF> m_truth, m_truthLit;
    std::vector<metrics::PixelMask> m_valid;
    // Only when an object moves: the scene and its GPU copy per frame, and one runner that
    // renders each (FrameRunner::setScene: its frame resources stay, as in a player; a runner
    // per frame put the first touch of fresh memory into every timed frame, 3-7x a shadow
    // map's time at 2048^2).
    std::vector<std::unique_ptr<scene::Scene>> m_hostScenes;
    std::vector<std::unique_ptr<render::GpuScene>> m_scenes;
    std::unique_ptr<shadow::FrameRunner> m_movingRunner;
    std::map<int, std::vector<metrics::ImageF>> m_same;  // by samples per pixel
};

// Pearson's correlation of x and y (one size); 0 when either is constant or fewer than 2.
double correlation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace shadowlab::compare
