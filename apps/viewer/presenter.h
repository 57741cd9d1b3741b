#pragma once
// Puts one viewer frame on screen: the composed panes (uploaded when they changed) copied into
// the swapchain image, ImGui's draw data rendered over them, the presentation, and, when asked,
// a screenshot of exactly what was presented. One frame in flight.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/viewer/swapchain.h"
#include "framework/gpu/resources.h"

struct ImDrawData;

namespace shadowlab::viewer {

class Presenter {
  public:
    explicit Presenter(gpu::Device& device);
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    // The composed window, width x height x 4 bytes in the swapchain's channel order.
    void upload(const std::vector<uint8_t>& pixels, uint32_t width, uint32_t height);
    bool uploaded(uint32_t width, uint32_t height) const {
        return m_staging.size() == size_t(width) * height * 4;
    }

    enum class Outcome {
        Presented,
        Stale,    // presented, but the swapchain no longer fits the surface: recreate it
        Skipped,  // the image could not be acquired (out of date): recreate, nothing presented
    };
    // Presents the uploaded window with `gui` over it; with `keepShot` the presented image is
    // also kept for writeScreenshot.
    [[nodiscard]] Outcome present(const Swapchain& swapchain, ImDrawData* gui, bool keepShot);
    // The image the last present kept, as an 8-bit PNG (throws on a write error).
    void writeScreenshot(const std::filesystem::path& path) const;

  private:
    void record(VkCommandBuffer cmd, const Swapchain& swapchain, uint32_t index, ImDrawData* gui,
                bool shoot) const;

    gpu::Device& m_device;
    VkSemaphore m_acquired = VK_NULL_HANDLE, m_rendered = VK_NULL_HANDLE;
    gpu::Buffer m_staging, m_readback;
    VkExtent2D m_shotExtent{};  // of the image kept in m_readback
    bool m_shotBgra = false;
};

}  // namespace shadowlab::viewer
