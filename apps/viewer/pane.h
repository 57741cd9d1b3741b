#pragma once
// One pane of the viewer: a technique configuration rendered on the shared scene and camera,
// what it shows (lit image, visibility or a debug image), and its GPU times and counters. A
// pane renders only when something it depends on changed (camera, light, parameters, size), so
// a slow technique on a CPU device costs nothing while the user looks at a still image.

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/viewer/reference_job.h"
#include "framework/metrics/visibility_error.h"
#include "framework/render/frame_view.h"
#include "framework/render/gpu_scene.h"
#include "framework/shadow/frame_runner.h"
#include "framework/shadow/params.h"
#include "framework/shadow/technique.h"

namespace shadowlab::viewer {

// Everything a pane's reference depends on, compared whole: a field added to the camera or to
// the light (of any type) is part of it without an edit here.
struct ReferenceKey {
    view::Camera camera;
    view::Light light;
    uint32_t width = 0, height = 0;
    int spp = 1;
    bool operator==(const ReferenceKey&) const = default;
};
ReferenceKey referenceKeyOf(const render::FrameView& view, int spp);

class Pane {
  public:
    // technique: a registered name or "none" (no shadows). Throws for an unknown one. `scene`
    // is the host scene `gpuScene` was made from (the reference traces it).
    Pane(gpu::Device& device, const render::GpuScene& gpuScene, const scene::Scene& scene,
         const std::string& technique);

    const std::string& technique() const { return m_technique; }
    shadow::ParamSet& params() { return m_params; }
    // Switches technique (its parameters start at the defaults).
    void setTechnique(const std::string& technique);
    // After a parameter change. Techniques read their parameters when they are created, so the
    // pane re-creates its technique (a camera or light change, invalidate(), only re-renders).
    void changed();
    void invalidate() { m_dirty = true; }

    std::string show = "lit";  // "lit", "visibility", "error" or "debug:<name>"

    // Renders `view` (its size is the pane's) when dirty or resized; returns whether it did.
    // A technique that throws leaves the pane showing its error instead. With show == "error"
    // the reference for the rendered frame is traced in the background once the view is still
    // (not `interactive`); until it is there the pane shows its visibility.
    bool render(const render::FrameView& view, bool interactive = false);

    // The error against the reference: tracing (progress 0..1), or its numbers once known.
    bool referenceRunning() const { return m_reference.running(); }
    float referenceProgress() const { return m_reference.progress(); }
    const std::optional<metrics::VisibilityError>& referenceError() const { return m_refError; }

    // RGB 0..1, display-encoded, of the last render (empty before the first).
    const metrics::ImageF& image() const { return m_image; }
    uint64_t imageVersion() const { return m_imageVersion; }  // changes whenever image() does
    const std::string& error() const { return m_error; }
    const metrics::ImageF& visibility() const { return m_last.visibility; }
    const std::vector<shadow::PassStat>& passes() const { return m_last.passes; }
    const std::map<std::string, double>& counters() const { return m_last.counters; }
    uint64_t memoryBytes() const { return m_last.techniqueBytes; }
    double techniqueMs() const;
    const std::deque<float>& history() const { return m_history; }  // technique ms, oldest first
    std::vector<std::string> debugNames() const;

  private:
    bool renderFrame(const render::FrameView& view);
    void rebuildImage();
    void updateReference(const render::FrameView& view, bool interactive);

    gpu::Device& m_device;
    const render::GpuScene& m_gpuScene;
    const scene::Scene& m_scene;
    std::string m_technique;
    shadow::ParamSet m_params;
    std::unique_ptr<shadow::ShadowTechnique> m_instance;
    std::unique_ptr<shadow::FrameRunner> m_runner;
    uint32_t m_width = 0, m_height = 0;
    bool m_dirty = true, m_recreate = true;
    shadow::FrameResult m_last;
    metrics::ImageF m_image;
    uint64_t m_imageVersion = 0;
    std::string m_error, m_shown;
    std::deque<float> m_history;
    // The reference of the frame last rendered: its key (camera, light, size, samples), the
    // traced visibility, the pixels that hold a sample, and the error numbers.
    ReferenceJob m_reference;
    std::optional<ReferenceKey> m_refKey, m_jobKey;  // of the reference shown, and traced
    metrics::ImageF m_refVisibility;
    metrics::PixelMask m_valid;
    std::optional<metrics::VisibilityError> m_refError;
};

}  // namespace shadowlab::viewer
