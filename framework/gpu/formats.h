#pragma once
// Facts about VkFormats that both the device layer and the logical render graph need. Only the
// Vulkan headers: the graph's logic uses it without a device.

#include <cstdint>

#include <vulkan/vulkan.h>

namespace shadowlab::gpu {

bool isDepthFormat(VkFormat format);
// Bytes of one texel; 0 for formats the framework does not use.
uint32_t bytesPerTexel(VkFormat format);

}  // namespace shadowlab::gpu
