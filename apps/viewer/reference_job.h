#pragma once
// The error against the reference, on demand and off the interface's thread: the Embree
// same-samples trace of a pane's G-buffer runs on a worker thread (CPU only: it never touches
// the Vulkan device), reports its progress in rows, and is cancelled when the camera, light,
// scene or pane size changes, since its answer would belong to another frame.

#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include "framework/metrics/image.h"
#include "framework/render/frame_view.h"
#include "framework/scene/scene.h"
#include "framework/shadow/technique.h"
#include "techniques/reference/embree_scene.h"

namespace shadowlab::viewer {

class ReferenceJob {
  public:
    ReferenceJob() = default;
    ~ReferenceJob() { cancel(); }
    ReferenceJob(const ReferenceJob&) = delete;
    ReferenceJob& operator=(const ReferenceJob&) = delete;

    // Starts tracing `gbuffer`'s samples (1 or 32 per pixel) for `view`; a job already running
    // is cancelled first. The scene's BVH is built once per scene and kept.
    void start(const scene::Scene& scene, const shadow::HostGBuffer& gbuffer,
               const render::FrameView& view, int spp);
    void cancel();

    bool running() const { return m_thread.joinable() && !m_finished.load(); }
    float progress() const;  // 0..1
    // The visibility once the trace finished (then the worker is joined); empty otherwise.
    std::optional<metrics::ImageF> take();
    const std::string& error() const { return m_error; }

  private:
    std::thread m_thread;
    std::atomic<bool> m_cancel{false}, m_finished{false};
    std::atomic<uint32_t> m_rows{0};
    uint32_t m_totalRows = 1;
    metrics::ImageF m_result;
    std::string m_error;
    const scene::Scene* m_scenePtr = nullptr;
    std::shared_ptr<reference::EmbreeScene> m_embree;
};

}  // namespace shadowlab::viewer
