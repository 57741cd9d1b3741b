#pragma once
// The device limits every buffer and image is checked against before its Vulkan object or
// memory exists, so that a request the device cannot hold is refused with one sentence naming
// what was asked for, its size and the limit, never with a driver's result code. Pure functions
// of the limits: testable with made-up ones, no device needed.

#include <cstdint>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

#include "framework/gpu/vk_check.h"

namespace shadowlab::gpu {

// A limit of 0 is one the device does not report (not checked).
struct AllocationLimits {
    std::string deviceName;
    VkDeviceSize maxBufferSize = 0;            // maintenance4: the largest VkBuffer
    VkDeviceSize maxMemoryAllocationSize = 0;  // maintenance3: the largest vkAllocateMemory
    VkDeviceSize deviceLocalHeap = 0;          // the largest device-local memory heap
    VkDeviceSize hostVisibleHeap = 0;          // the largest heap of a host-visible memory type
    uint32_t maxImageDimension2D = 0;
    uint32_t maxImageArrayLayers = 0;
};

// A request the limits refuse (a GpuError, so callers that handle device errors see it too).
class AllocationRefused : public GpuError {
  public:
    explicit AllocationRefused(const std::string& what)
        : GpuError(what, VK_ERROR_OUT_OF_DEVICE_MEMORY) {}
};

// "4096 MiB" (rounded up: what is needed) or, with roundDown, rounded down (what is allowed),
// so a request one byte over a limit never reads as equal to it; below 1 MiB in bytes.
std::string formatBytes(VkDeviceSize bytes, bool roundDown = false);

// `what` names the buffer as the subject of a sentence ("the G-buffer position readback").
// Throws AllocationRefused when bytes is 0, over maxBufferSize, maxMemoryAllocationSize or the
// heap it goes to (hostVisible: upload and readback buffers; else device-local). What that heap
// has left is Device::allocateMemory's check.
void checkBuffer(const AllocationLimits& limits, std::string_view what, VkDeviceSize bytes,
                 bool hostVisible = false);

// Resources that are alive together (`what` is plural: "the G-buffer's five images"), `bytes`
// in all, against the heap they go to.
void checkTogether(const AllocationLimits& limits, std::string_view what, VkDeviceSize bytes,
                   bool hostVisible = false);

// The same for a 2D image (array) of `layers` layers: each side against maxImageDimension2D,
// layers against maxImageArrayLayers, and its texels' bytes (bytesPerTexel(format); formats the
// framework does not size are checked for their extent only) against maxMemoryAllocationSize
// and the device-local heap.
void checkImage(const AllocationLimits& limits, std::string_view what, uint32_t width,
                uint32_t height, uint32_t layers, VkFormat format);

}  // namespace shadowlab::gpu
