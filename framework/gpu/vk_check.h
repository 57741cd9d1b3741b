#pragma once
// Vulkan error handling: every failed call becomes a GpuError naming the call and the result.

#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace shadowlab::gpu {

class GpuError : public std::runtime_error {
  public:
    explicit GpuError(const std::string& what, VkResult result = VK_ERROR_UNKNOWN)
        : std::runtime_error(what), m_result(result) {}
    VkResult result() const { return m_result; }

  private:
    VkResult m_result;
};

// VK_ERROR_DEVICE_LOST: nothing more can run on this device (callers stop and keep what they
// have; see the compare tool).
class DeviceLost : public GpuError {
  public:
    using GpuError::GpuError;
};

const char* resultString(VkResult result);

[[noreturn]] void throwVkError(VkResult result, const char* call, const char* file, int line);

}  // namespace shadowlab::gpu

#define SL_VK_CHECK(call)                                                           \
    do {                                                                            \
        VkResult slVkResult_ = (call);                                              \
        if (slVkResult_ != VK_SUCCESS)                                              \
            ::shadowlab::gpu::throwVkError(slVkResult_, #call, __FILE__, __LINE__); \
    } while (0)
