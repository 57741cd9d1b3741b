#pragma once
// The window's swapchain: images the viewer fills by a copy (the composed panes) and then draws
// the ImGui interface on with a render pass that loads them. FIFO presentation; recreated when
// the window's size changes or the surface says it is out of date.

#include <vector>

#include <vulkan/vulkan.h>

#include "framework/gpu/device.h"

namespace shadowlab::viewer {

class Swapchain {
  public:
    Swapchain(gpu::Device& device, VkSurfaceKHR surface);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // (Re)creates everything for a framebuffer of width x height (both > 0).
    void recreate(uint32_t width, uint32_t height);

    VkSwapchainKHR handle() const { return m_swapchain; }
    VkRenderPass renderPass() const { return m_renderPass; }
    VkFormat format() const { return m_format; }
    VkExtent2D extent() const { return m_extent; }
    uint32_t imageCount() const { return uint32_t(m_images.size()); }
    VkImage image(uint32_t i) const { return m_images[i]; }
    VkFramebuffer framebuffer(uint32_t i) const { return m_framebuffers[i]; }
    // True when the format's bytes are B, G, R, A (else R, G, B, A).
    bool bgra() const;

  private:
    void destroyViews();

    gpu::Device& m_device;
    VkSurfaceKHR m_surface;
    VkSwapchainKHR m_swapchain = VK_NULL_HANDLE;
    VkRenderPass m_renderPass = VK_NULL_HANDLE;
    VkFormat m_format = VK_FORMAT_UNDEFINED;
    VkExtent2D m_extent{};
    std::vector<VkImage> m_images;
    std::vector<VkImageView> m_views;
    std::vector<VkFramebuffer> m_framebuffers;
};

}  // namespace shadowlab::viewer
