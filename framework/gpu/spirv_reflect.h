#pragma once
// What a shader's SPIR-V declares of its interface, read with SPIRV-Cross (Debian's
// libspirv-cross-c-shared): its descriptor bindings (set 0, the only set: push descriptors) and
// the size of its push-constant block. Pipelines take their descriptor layouts from here, so a
// binding is written once, in the shader; the C++ side only says what it pushes where, and
// Pipeline::pushBuffer / pushImage check that against this. No device needed.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace shadowlab::gpu {

struct ReflectedBinding {
    uint32_t binding = 0;
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    VkShaderStageFlags stages = 0;
    bool operator==(const ReflectedBinding&) const = default;
};

struct ShaderInterface {
    std::vector<ReflectedBinding> bindings;  // ascending binding numbers
    uint32_t pushConstantBytes = 0;          // the declared block's size; 0 without one

    // Adds another stage's interface (a graphics pipeline's stages share one layout). Throws
    // std::logic_error when the two give one binding different types.
    void merge(const ShaderInterface& other);
};

// Throws std::logic_error (a build defect, never the user's input) for SPIR-V that does not
// parse, a descriptor set other than 0, or a descriptor array.
ShaderInterface reflectShader(std::span<const uint32_t> spirv, VkShaderStageFlagBits stage);

const char* toString(VkDescriptorType type);

}  // namespace shadowlab::gpu
