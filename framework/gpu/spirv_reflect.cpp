#include "framework/gpu/spirv_reflect.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include <spirv_cross/spirv_cross_c.h>

namespace shadowlab::gpu {

namespace {

// SPIRV-Cross's resource kinds as descriptor types. Separate images and samplers, texel
// buffers and input attachments are not used by this project's shaders (refused below).
struct Kind {
    spvc_resource_type resource;
    VkDescriptorType type;
};
constexpr Kind kKinds[] = {
    {SPVC_RESOURCE_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
    {SPVC_RESOURCE_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {SPVC_RESOURCE_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
    {SPVC_RESOURCE_TYPE_SAMPLED_IMAGE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
    {SPVC_RESOURCE_TYPE_SEPARATE_IMAGE, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE},
    {SPVC_RESOURCE_TYPE_SEPARATE_SAMPLERS, VK_DESCRIPTOR_TYPE_SAMPLER},
};

struct ContextDeleter {
    void operator()(spvc_context_s* c) const { spvc_context_destroy(c); }
};

[[noreturn]] void fail(spvc_context context, const std::string& what) {
    throw std::logic_error(
        "SPIR-V reflection: " + what +
        (context ? std::string(" (") + spvc_context_get_last_error_string(context) + ")"
                 : std::string()));
}

}  // namespace

void ShaderInterface::merge(const ShaderInterface& other) {
    for (const ReflectedBinding& b : other.bindings) {
        auto it = std::find_if(bindings.begin(), bindings.end(),
                               [&](const ReflectedBinding& x) { return x.binding == b.binding; });
        if (it == bindings.end()) {
            bindings.push_back(b);
        } else if (it->type != b.type) {
            throw std::logic_error("SPIR-V reflection: binding " + std::to_string(b.binding) +
                                   " is a " + toString(it->type) + " in one stage and a " +
                                   toString(b.type) + " in another");
        } else {
            it->stages |= b.stages;
        }
    }
    std::sort(
        bindings.begin(), bindings.end(),
        [](const ReflectedBinding& a, const ReflectedBinding& b) { return a.binding < b.binding; });
    pushConstantBytes = std::max(pushConstantBytes, other.pushConstantBytes);
}

ShaderInterface reflectShader(std::span<const uint32_t> spirv, VkShaderStageFlagBits stage) {
    spvc_context raw = nullptr;
    if (spvc_context_create(&raw) != SPVC_SUCCESS) fail(nullptr, "no context");
    const std::unique_ptr<spvc_context_s, ContextDeleter> context(raw);
    spvc_parsed_ir ir = nullptr;
    spvc_compiler compiler = nullptr;
    spvc_resources resources = nullptr;
    if (spvc_context_parse_spirv(raw, spirv.data(), spirv.size(), &ir) != SPVC_SUCCESS ||
        spvc_context_create_compiler(raw, SPVC_BACKEND_NONE, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP,
                                     &compiler) != SPVC_SUCCESS ||
        spvc_compiler_create_shader_resources(compiler, &resources) != SPVC_SUCCESS) {
        fail(raw, "the module does not parse");
    }
    ShaderInterface out;
    for (const Kind& kind : kKinds) {
        const spvc_reflected_resource* list = nullptr;
        size_t count = 0;
        spvc_resources_get_resource_list_for_type(resources, kind.resource, &list, &count);
        for (size_t i = 0; i < count; ++i) {
            const std::string name = list[i].name ? list[i].name : "?";
            if (spvc_compiler_get_decoration(compiler, list[i].id, SpvDecorationDescriptorSet) != 0)
                fail(nullptr, "'" + name + "' is not in descriptor set 0");
            const spvc_type type = spvc_compiler_get_type_handle(compiler, list[i].type_id);
            if (spvc_type_get_num_array_dimensions(type) != 0)
                fail(nullptr, "'" + name + "' is a descriptor array");
            out.bindings.push_back(
                {spvc_compiler_get_decoration(compiler, list[i].id, SpvDecorationBinding),
                 kind.type, VkShaderStageFlags(stage)});
        }
    }
    const spvc_reflected_resource* push = nullptr;
    size_t pushCount = 0;
    spvc_resources_get_resource_list_for_type(resources, SPVC_RESOURCE_TYPE_PUSH_CONSTANT, &push,
                                              &pushCount);
    if (pushCount > 0) {
        size_t bytes = 0;
        const spvc_type block = spvc_compiler_get_type_handle(compiler, push[0].base_type_id);
        if (spvc_compiler_get_declared_struct_size(compiler, block, &bytes) != SPVC_SUCCESS)
            fail(raw, "the push-constant block has no size");
        out.pushConstantBytes = uint32_t(bytes);
    }
    ShaderInterface sorted;
    sorted.merge(out);  // sorts, and refuses one binding number used twice with two types
    sorted.pushConstantBytes = out.pushConstantBytes;
    return sorted;
}

const char* toString(VkDescriptorType type) {
    switch (type) {
        case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER:
            return "uniform buffer";
        case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER:
            return "storage buffer";
        case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
            return "storage image";
        case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER:
            return "combined image sampler";
        case VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE:
            return "sampled image";
        case VK_DESCRIPTOR_TYPE_SAMPLER:
            return "sampler";
        default:
            return "descriptor";
    }
}

}  // namespace shadowlab::gpu
