#include "apps/viewer/swapchain.h"

#include "framework/gpu/vk_check.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace shadowlab::viewer {

namespace {

// UNORM, not SRGB: the composed panes are already display-encoded (the frame runner's lit image
// is sRGB-encoded), and a plain copy must not encode them twice.
VkSurfaceFormatKHR pickFormat(VkPhysicalDevice physical, VkSurfaceKHR surface) {
    uint32_t n = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &n, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(n);
    vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &n, formats.data());
    for (const VkSurfaceFormatKHR& f : formats)
        if (f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) return f;
    if (formats.empty()) throw std::runtime_error("the window surface offers no image format");
    throw std::runtime_error("the window surface offers no 8-bit UNORM RGBA/BGRA format");
}

}  // namespace

Swapchain::Swapchain(gpu::Device& device, VkSurfaceKHR surface)
    : m_device(device), m_surface(surface) {
    VkBool32 supported = VK_FALSE;
    vkGetPhysicalDeviceSurfaceSupportKHR(device.physical(), device.queueFamily(), surface,
                                         &supported);
    if (!supported) throw std::runtime_error("the device's queue cannot present to this window");
    const VkSurfaceFormatKHR format = pickFormat(device.physical(), surface);
    m_format = format.format;

    // Loads the copied panes, draws the interface over them, leaves the image ready to be read
    // back (screenshots) and presented.
    VkAttachmentDescription color{};
    color.format = m_format;
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &ref;
    VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    rp.attachmentCount = 1;
    rp.pAttachments = &color;
    rp.subpassCount = 1;
    rp.pSubpasses = &subpass;
    SL_VK_CHECK(vkCreateRenderPass(device.handle(), &rp, nullptr, &m_renderPass));
}

Swapchain::~Swapchain() {
    destroyViews();
    if (m_swapchain) vkDestroySwapchainKHR(m_device.handle(), m_swapchain, nullptr);
    if (m_renderPass) vkDestroyRenderPass(m_device.handle(), m_renderPass, nullptr);
}

void Swapchain::destroyViews() {
    for (VkFramebuffer f : m_framebuffers) vkDestroyFramebuffer(m_device.handle(), f, nullptr);
    for (VkImageView v : m_views) vkDestroyImageView(m_device.handle(), v, nullptr);
    m_framebuffers.clear();
    m_views.clear();
}

bool Swapchain::bgra() const {
    return m_format == VK_FORMAT_B8G8R8A8_UNORM;
}

void Swapchain::recreate(uint32_t width, uint32_t height) {
    vkDeviceWaitIdle(m_device.handle());
    destroyViews();
    VkSurfaceCapabilitiesKHR caps{};
    vkGetPhysicalDeviceSurfaceCapabilitiesKHR(m_device.physical(), m_surface, &caps);
    if (caps.currentExtent.width != UINT32_MAX) {
        m_extent = caps.currentExtent;
    } else {
        m_extent = {std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width),
                    std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height)};
    }
    uint32_t count = std::max(2u, caps.minImageCount + 1);
    if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if ((caps.supportedUsageFlags & usage) != usage)
        throw std::runtime_error("the window's images cannot be copied to and from");
    VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    ci.surface = m_surface;
    ci.minImageCount = count;
    ci.imageFormat = m_format;
    ci.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    ci.imageExtent = m_extent;
    ci.imageArrayLayers = 1;
    ci.imageUsage = usage;
    ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.preTransform = caps.currentTransform;
    ci.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    ci.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available
    ci.clipped = VK_TRUE;
    ci.oldSwapchain = m_swapchain;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    SL_VK_CHECK(vkCreateSwapchainKHR(m_device.handle(), &ci, nullptr, &created));
    if (m_swapchain) vkDestroySwapchainKHR(m_device.handle(), m_swapchain, nullptr);
    m_swapchain = created;

    uint32_t n = 0;
    vkGetSwapchainImagesKHR(m_device.handle(), m_swapchain, &n, nullptr);
    m_images.resize(n);
    vkGetSwapchainImagesKHR(m_device.handle(), m_swapchain, &n, m_images.data());
    for (VkImage image : m_images) {
        VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        vi.image = image;
        vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
        vi.format = m_format;
        vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view = VK_NULL_HANDLE;
        SL_VK_CHECK(vkCreateImageView(m_device.handle(), &vi, nullptr, &view));
        m_views.push_back(view);
        VkFramebufferCreateInfo fi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        fi.renderPass = m_renderPass;
        fi.attachmentCount = 1;
        fi.pAttachments = &view;
        fi.width = m_extent.width;
        fi.height = m_extent.height;
        fi.layers = 1;
        VkFramebuffer fb = VK_NULL_HANDLE;
        SL_VK_CHECK(vkCreateFramebuffer(m_device.handle(), &fi, nullptr, &fb));
        m_framebuffers.push_back(fb);
    }
}

}  // namespace shadowlab::viewer
