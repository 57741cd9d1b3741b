#pragma once
// The sequence of a view in motion (sweep_file.h's SequenceSpec): per frame, the camera and the
// light at t = frame / fps from the scene's animation, the moving object displaced (with its
// own GPU copy of the scene and frame runner, as a player would rebuild it), and the
// same-samples reference of every frame, traced once per view and samples per pixel. A run
// plays every frame with one technique instance (so whatever it keeps between frames counts)
// and gets the per-sequence metrics of results.h's "error_sequence".

#include <map>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/compare/sweep_file.h"
#include "apps/shadowlab/scene_setup.h"
#include "framework/metrics/image.h"
#include "framework/metrics/visibility_error.h"
#include "framework/render/gpu_scene.h"
#include "framework/shadow/frame_runner.h"

namespace shadowlab::compare {

class SequenceContext {
  public:
    // `stillRunner` (the view's, on the scene as loaded) renders every frame when nothing in
    // the scene moves.
    SequenceContext(gpu::Device& device, const app::SceneSetup& setup,
                    shadow::FrameRunner& stillRunner, const ViewSpec& spec);

    // {"frames", "fps", "time_ms": {"median", "p95", "p99", "max", "cv"}, "error_same":
    // {"mean_wrong_fraction", "worst_wrong_fraction", "worst_frame", "per_frame": [...]},
    // "flicker": metrics::ExcessFlicker as {"excess", "edge", "interior", "flickering"}}.
    // Frame 0 is warmed up `warmup` times; each frame is then timed once.
    nlohmann::json measure(shadow::ShadowTechnique* technique, int spp, int warmup);

    size_t frames() const { return m_views.size(); }

  private:
    shadow::FrameRunner& runner(size_t frame);
    const std::vector<metrics::ImageF>& same(int spp);

    gpu::Device& m_device;
    shadow::FrameRunner& m_stillRunner;
    SequenceSpec m_spec;
    std::vector<render::FrameView> m_views;
    std::vector<metrics::PixelMask> m_valid;  // per frame: pixels with geometry
    // Only when an object moves: the scene, its GPU copy and a runner per frame.
    std::vector<std::unique_ptr<scene::Scene>> m_hostScenes;
    std::vector<std::unique_ptr<render::GpuScene>> m_scenes;
    std::vector<std::unique_ptr<shadow::FrameRunner>> m_runners;
    std::map<int, std::vector<metrics::ImageF>> m_same;  // by samples per pixel
};

}  // namespace shadowlab::compare
