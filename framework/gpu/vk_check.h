#pragma once
// Vulkan error handling: every failed call becomes a GpuError naming the call and the result.

#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace shadowlab::gpu {

class GpuError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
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
