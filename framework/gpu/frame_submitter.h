#pragma once
// Per-frame command submission: a ring of command buffers, each with a fence, so the CPU can
// record frame N+1 while the device still runs frame N (the viewer), or wait per frame (reports).

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

namespace shadowlab::gpu {

class Device;

class FrameSubmitter {
  public:
    FrameSubmitter(Device& device, uint32_t framesInFlight = 2);
    ~FrameSubmitter();
    FrameSubmitter(const FrameSubmitter&) = delete;
    FrameSubmitter& operator=(const FrameSubmitter&) = delete;

    // Waits until this slot's previous submission finished, then begins recording.
    VkCommandBuffer begin();
    // Ends and submits; optional semaphores for presentation.
    void submit(VkSemaphore wait = VK_NULL_HANDLE, VkPipelineStageFlags waitStage = 0,
                VkSemaphore signal = VK_NULL_HANDLE);
    void waitIdle();  // every slot finished
    uint32_t slot() const { return m_slot; }
    uint64_t frameIndex() const { return m_frame; }

  private:
    Device& m_device;
    std::vector<VkCommandBuffer> m_cmds;
    std::vector<VkFence> m_fences;
    uint32_t m_slot = 0;
    uint64_t m_frame = 0;
    bool m_recording = false;
};

}  // namespace shadowlab::gpu
