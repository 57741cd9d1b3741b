#include "framework/gpu/frame_submitter.h"

#include "framework/gpu/device.h"
#include "framework/gpu/vk_check.h"

namespace shadowlab::gpu {

FrameSubmitter::FrameSubmitter(Device& device, uint32_t framesInFlight) : m_device(device) {
    if (framesInFlight == 0) throw GpuError("a frame submitter needs at least one frame in flight");
    m_cmds.resize(framesInFlight);
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = device.commandPool();
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = framesInFlight;
    SL_VK_CHECK(vkAllocateCommandBuffers(device.handle(), &ai, m_cmds.data()));
    for (uint32_t i = 0; i < framesInFlight; ++i) {
        VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fci.flags = VK_FENCE_CREATE_SIGNALED_BIT;  // the first begin() must not block
        VkFence f;
        SL_VK_CHECK(vkCreateFence(device.handle(), &fci, nullptr, &f));
        m_fences.push_back(f);
    }
}

FrameSubmitter::~FrameSubmitter() {
    vkDeviceWaitIdle(m_device.handle());
    for (VkFence f : m_fences) vkDestroyFence(m_device.handle(), f, nullptr);
    vkFreeCommandBuffers(m_device.handle(), m_device.commandPool(),
                         static_cast<uint32_t>(m_cmds.size()), m_cmds.data());
}

VkCommandBuffer FrameSubmitter::begin() {
    if (m_recording) throw GpuError("FrameSubmitter::begin called twice without submit");
    m_slot = static_cast<uint32_t>(m_frame % m_cmds.size());
    SL_VK_CHECK(m_device.waitForFences(1, &m_fences[m_slot]));
    SL_VK_CHECK(vkResetFences(m_device.handle(), 1, &m_fences[m_slot]));
    VkCommandBuffer cmd = m_cmds[m_slot];
    SL_VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    SL_VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
    m_recording = true;
    return cmd;
}

void FrameSubmitter::submit(VkSemaphore wait, VkPipelineStageFlags waitStage, VkSemaphore signal) {
    if (!m_recording) throw GpuError("FrameSubmitter::submit called without begin");
    VkCommandBuffer cmd = m_cmds[m_slot];
    SL_VK_CHECK(vkEndCommandBuffer(cmd));
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    if (wait) {
        si.waitSemaphoreCount = 1;
        si.pWaitSemaphores = &wait;
        si.pWaitDstStageMask = &waitStage;
    }
    if (signal) {
        si.signalSemaphoreCount = 1;
        si.pSignalSemaphores = &signal;
    }
    m_recording = false;
    SL_VK_CHECK(m_device.submit(si, m_fences[m_slot]));
    ++m_frame;
}

void FrameSubmitter::waitIdle() {
    SL_VK_CHECK(m_device.waitForFences(static_cast<uint32_t>(m_fences.size()), m_fences.data()));
}

}  // namespace shadowlab::gpu
