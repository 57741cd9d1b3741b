#include "apps/viewer/presenter.h"

#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include "framework/gpu/vk_check.h"
#include "framework/metrics/image_io.h"

namespace shadowlab::viewer {

namespace {

void barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
             VkPipelineStageFlags src, VkAccessFlags srcAccess, VkPipelineStageFlags dst,
             VkAccessFlags dstAccess) {
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.oldLayout = from;
    b.newLayout = to;
    b.srcAccessMask = srcAccess;
    b.dstAccessMask = dstAccess;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cmd, src, dst, 0, 0, nullptr, 0, nullptr, 1, &b);
}

VkBufferImageCopy wholeImage(VkExtent2D extent) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    return region;
}

}  // namespace

Presenter::Presenter(gpu::Device& device) : m_device(device) {
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    SL_VK_CHECK(vkCreateSemaphore(device.handle(), &si, nullptr, &m_acquired));
    SL_VK_CHECK(vkCreateSemaphore(device.handle(), &si, nullptr, &m_rendered));
}

Presenter::~Presenter() {
    vkDeviceWaitIdle(m_device.handle());
    vkDestroySemaphore(m_device.handle(), m_acquired, nullptr);
    vkDestroySemaphore(m_device.handle(), m_rendered, nullptr);
}

void Presenter::upload(const std::vector<uint8_t>& pixels, uint32_t width, uint32_t height) {
    const size_t bytes = size_t(width) * height * 4;
    if (m_staging.size() != bytes)
        m_staging =
            gpu::Buffer(m_device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUse::Upload);
    m_staging.upload(pixels.data(), bytes);
}

// The staging copy, ImGui's render pass over it, the screenshot copy, the present layout.
void Presenter::record(VkCommandBuffer cmd, const Swapchain& swapchain, uint32_t index,
                       ImDrawData* gui, bool shoot) const {
    const VkImage image = swapchain.image(index);
    const VkBufferImageCopy region = wholeImage(swapchain.extent());
    barrier(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
            VK_ACCESS_TRANSFER_WRITE_BIT);
    vkCmdCopyBufferToImage(cmd, m_staging.handle(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                           &region);
    barrier(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderPassBeginInfo rb{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    rb.renderPass = swapchain.renderPass();
    rb.framebuffer = swapchain.framebuffer(index);
    rb.renderArea = {{0, 0}, swapchain.extent()};
    vkCmdBeginRenderPass(cmd, &rb, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(gui, cmd);
    vkCmdEndRenderPass(cmd);  // leaves TRANSFER_SRC_OPTIMAL
    if (shoot)
        vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               m_readback.handle(), 1, &region);
    barrier(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
            VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
            VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0);
}

Presenter::Outcome Presenter::present(const Swapchain& swapchain, ImDrawData* gui, bool shoot) {
    const VkExtent2D extent = swapchain.extent();
    const size_t bytes = size_t(extent.width) * extent.height * 4;
    if (shoot && m_readback.size() != bytes)
        m_readback = gpu::Buffer(m_device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 gpu::MemoryUse::Readback);
    uint32_t index = 0;
    const VkResult ar = vkAcquireNextImageKHR(m_device.handle(), swapchain.handle(), UINT64_MAX,
                                              m_acquired, VK_NULL_HANDLE, &index);
    if (ar == VK_ERROR_OUT_OF_DATE_KHR) return Outcome::Skipped;
    if (ar != VK_SUBOPTIMAL_KHR) SL_VK_CHECK(ar);
    if (shoot) {
        m_shotExtent = extent;
        m_shotBgra = swapchain.bgra();
    }
    VkCommandBuffer cmd = m_device.beginOneShot();
    record(cmd, swapchain, index, gui, shoot);
    SL_VK_CHECK(vkEndCommandBuffer(cmd));
    VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &m_acquired;
    submit.pWaitDstStageMask = &waitStage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &m_rendered;
    SL_VK_CHECK(m_device.submit(submit, VK_NULL_HANDLE));
    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &m_rendered;
    present.swapchainCount = 1;
    VkSwapchainKHR sc = swapchain.handle();
    present.pSwapchains = &sc;
    present.pImageIndices = &index;
    const VkResult pr = vkQueuePresentKHR(m_device.queue(), &present);
    // One frame in flight: the CPU-side panes dominate anyway, and this keeps every buffer
    // (staging, readback, the command buffer) free to reuse at the next frame.
    vkQueueWaitIdle(m_device.queue());
    vkFreeCommandBuffers(m_device.handle(), m_device.commandPool(), 1, &cmd);
    if (pr == VK_ERROR_OUT_OF_DATE_KHR || pr == VK_SUBOPTIMAL_KHR) return Outcome::Stale;
    SL_VK_CHECK(pr);
    return Outcome::Presented;
}

void Presenter::writeScreenshot(const std::filesystem::path& path) const {
    const VkExtent2D extent = m_shotExtent;
    std::vector<uint8_t> raw(size_t(extent.width) * extent.height * 4);
    m_readback.download(raw.data(), raw.size());
    metrics::ImageF png(extent.width, extent.height, 3);
    for (size_t i = 0; i < png.pixelCount(); ++i)
        for (int c = 0; c < 3; ++c)
            png.data[i * 3 + c] = float(raw[i * 4 + (m_shotBgra ? 2 - c : c)]) / 255.0f;
    metrics::writePng8(path, png);
}

}  // namespace shadowlab::viewer
