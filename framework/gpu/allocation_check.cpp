#include "framework/gpu/allocation_check.h"

#include "framework/gpu/formats.h"

namespace shadowlab::gpu {

namespace {

constexpr VkDeviceSize kMiB = VkDeviceSize(1) << 20;

std::string onDevice(const AllocationLimits& limits) {
    return "device '" + limits.deviceName + "'";
}

// The first allocation limit `bytes` exceeds, as "allows at most N MiB in one ... (name)".
std::string allocationLimitExceeded(const AllocationLimits& limits, VkDeviceSize bytes,
                                    VkDeviceSize heap) {
    if (limits.maxMemoryAllocationSize && bytes > limits.maxMemoryAllocationSize) {
        return "allows at most " + formatBytes(limits.maxMemoryAllocationSize, true) +
               " in one allocation (maxMemoryAllocationSize)";
    }
    if (heap && bytes > heap) return "has a memory heap of " + formatBytes(heap, true) + " for it";
    return "";
}

}  // namespace

std::string formatBytes(VkDeviceSize bytes, bool roundDown) {
    if (bytes < kMiB) return std::to_string(bytes) + " bytes";
    const VkDeviceSize mib = roundDown ? bytes / kMiB : (bytes + kMiB - 1) / kMiB;
    return std::to_string(mib) + " MiB";
}

void checkBuffer(const AllocationLimits& limits, std::string_view what, VkDeviceSize bytes,
                 bool hostVisible) {
    const std::string subject(what);
    if (bytes == 0) throw AllocationRefused(subject + " would be a buffer of 0 bytes");
    if (limits.maxBufferSize && bytes > limits.maxBufferSize) {
        throw AllocationRefused(subject + " needs a buffer of " + formatBytes(bytes) + "; " +
                                onDevice(limits) + " allows at most " +
                                formatBytes(limits.maxBufferSize, true) +
                                " in one buffer (maxBufferSize)");
    }
    const VkDeviceSize heap = hostVisible ? limits.hostVisibleHeap : limits.deviceLocalHeap;
    if (std::string limit = allocationLimitExceeded(limits, bytes, heap); !limit.empty()) {
        throw AllocationRefused(subject + " needs a buffer of " + formatBytes(bytes) + "; " +
                                onDevice(limits) + " " + limit);
    }
}

void checkTogether(const AllocationLimits& limits, std::string_view what, VkDeviceSize bytes,
                   bool hostVisible) {
    const VkDeviceSize heap = hostVisible ? limits.hostVisibleHeap : limits.deviceLocalHeap;
    if (heap && bytes > heap) {
        throw AllocationRefused(std::string(what) + " need " + formatBytes(bytes) + " together; " +
                                onDevice(limits) + " has a memory heap of " +
                                formatBytes(heap, true) + " for them");
    }
}

void checkImage(const AllocationLimits& limits, std::string_view what, uint32_t width,
                uint32_t height, uint32_t layers, VkFormat format) {
    const std::string subject(what);
    const std::string extent = std::to_string(width) + "x" + std::to_string(height) +
                               (layers > 1 ? "x" + std::to_string(layers) : "");
    if (width == 0 || height == 0 || layers == 0)
        throw AllocationRefused(subject + " would be an empty image (" + extent + ")");
    const uint32_t maxSide = limits.maxImageDimension2D;
    if (maxSide && (width > maxSide || height > maxSide)) {
        throw AllocationRefused(subject + " is an image of " + extent + " texels; " +
                                onDevice(limits) + " allows at most " + std::to_string(maxSide) +
                                " per side (maxImageDimension2D)");
    }
    if (limits.maxImageArrayLayers && layers > limits.maxImageArrayLayers) {
        throw AllocationRefused(subject + " is an image of " + std::to_string(layers) +
                                " layers; " + onDevice(limits) + " allows at most " +
                                std::to_string(limits.maxImageArrayLayers) +
                                " (maxImageArrayLayers)");
    }
    // The texels alone: the driver's size (padding, alignment) can only be larger.
    const VkDeviceSize bytes = VkDeviceSize(width) * height * layers * bytesPerTexel(format);
    if (std::string limit = allocationLimitExceeded(limits, bytes, limits.deviceLocalHeap);
        !limit.empty()) {
        throw AllocationRefused(subject + " (" + extent + " texels) needs " + formatBytes(bytes) +
                                "; " + onDevice(limits) + " " + limit);
    }
}

}  // namespace shadowlab::gpu
