#pragma once
// One pane of the viewer: a technique configuration rendered on the shared scene and camera,
// what it shows (lit image, visibility, error, flicker or a debug image), and its GPU times and
// counters. A pane renders only when something it depends on changed (camera, light,
// parameters, size), so a slow technique on a CPU device costs nothing while the user looks at
// a still image.

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "apps/viewer/flicker_window.h"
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

// What a pane recorded over its renders. The viewer makes its panes again for every frame in
// which the animation moves an object (viewer_state.h's advance); the new pane takes the old
// one's record, so the timing history and the flicker window follow the animation.
struct PaneRecord {
    std::deque<float> history;
    FlickerWindow flicker;
};

// The debug heat map's colour at v in [0, 1]: black at 0, then purple, red, orange, and pale
// yellow at 1 (long lists stand out); the colour bars draw the same ramp.
glm::vec3 heatColour(float v);

class Pane {
  public:
    // technique: a registered name or "none" (no shadows). Throws for an unknown one. `scene`
    // is the host scene `gpuScene` was made from (the reference traces it).
    Pane(gpu::Device& device, const render::GpuScene& gpuScene, const scene::Scene& scene,
         const std::string& technique);

    const std::string& technique() const { return m_technique; }
    shadow::ParamSet& params() { return m_params; }
    const shadow::ParamSet& params() const { return m_params; }
    // Switches technique (its parameters start at the defaults).
    void setTechnique(const std::string& technique);
    // After a parameter change. Techniques read their parameters when they are created, so the
    // pane re-creates its technique (a camera or light change, invalidate(), only re-renders),
    // and the flicker window starts again (its frames were another configuration's).
    void changed();
    void invalidate() { m_dirty = true; }

    std::string show = "lit";  // "lit", "visibility", "error", "flicker" or "debug:<name>"

    // Renders `view` (its size is the pane's) when dirty or resized; returns whether it did.
    // A technique that throws leaves the pane showing its error instead. With show == "error"
    // the reference for the rendered frame is traced in the background once the view is still
    // (not `interactive`); until it is there the pane shows its visibility. With show ==
    // "flicker" every rendered frame is judged at once against its own same-samples reference
    // (shadow::kJudgeTechnique, traced here, synchronously) and goes into the flicker window;
    // a frame rendered while the pane shows something else restarts the window (the frames in
    // it must be consecutive), as does a size or parameter change; a new camera or light, such
    // as the animation's next frame, is a new frame. Switched to "flicker" on a still view, the
    // pane renders once to have a first frame.
    bool render(const render::FrameView& view, bool interactive = false);

    // The flicker view: the window (its map, frames) and the pixels with a sample in the last
    // frame judged (the map outside them shows the background).
    const FlickerWindow& flicker() const { return m_flicker; }
    const metrics::PixelMask& flickerValid() const { return m_flickerValid; }
    PaneRecord takeRecord();
    void restoreRecord(PaneRecord record);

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
    const std::vector<std::pair<std::string, metrics::ImageF>>& debugImages() const {
        return m_last.debugImages;
    }
    // The same-samples reference of the frame shown, once traced (show == "error"), else null.
    const metrics::ImageF* reference() const;
    // The value the debug heat map's top colour stands for (its image's maximum; 1 before).
    float heatTop() const { return m_heatTop; }
    // Why the pane shows nothing, in one sentence, when it shows a debug image its technique
    // does not draw as configured ("list_length needs izb.stats=true"); empty otherwise.
    std::string missingView() const;

  private:
    bool renderFrame(const render::FrameView& view);
    void rebuildImage();
    void updateReference(const render::FrameView& view, bool interactive);
    void updateFlicker(const render::FrameView& view);
    shadow::ShadowTechnique& judge(int spp);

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
    float m_heatTop = 1.0f;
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
    // The flicker view: the reference technique at the pane technique's samples per pixel (made
    // when first needed, again when that changes), the window and the last judged frame's mask.
    std::unique_ptr<shadow::ShadowTechnique> m_judge;
    int m_judgeSpp = 0;
    FlickerWindow m_flicker;
    metrics::PixelMask m_flickerValid;
};

}  // namespace shadowlab::viewer
