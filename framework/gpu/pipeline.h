#pragma once
// Shader modules and pipelines. Resources are bound with push descriptors (one set, set 0):
// no descriptor pools, and a pass states its bindings where it records. A pipeline's
// descriptor layout is read from its shaders' SPIR-V (spirv_reflect.h), so a binding's number
// and type are written once, in the GLSL; pushing a descriptor the shader does not declare, or
// of another type, throws std::logic_error.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "framework/gpu/spirv_reflect.h"

namespace shadowlab::gpu {

class Device;

// Owns a pipeline, its layout and its push-descriptor set layout.
class Pipeline {
  public:
    Pipeline() = default;
    ~Pipeline();
    Pipeline(Pipeline&& other) noexcept { *this = std::move(other); }
    Pipeline& operator=(Pipeline&& other) noexcept;

    VkPipeline handle() const { return m_pipeline; }
    VkPipelineLayout layout() const { return m_layout; }
    VkPipelineBindPoint bindPoint() const { return m_bindPoint; }

    void bind(VkCommandBuffer cmd) const { vkCmdBindPipeline(cmd, m_bindPoint, m_pipeline); }
    void pushConstants(VkCommandBuffer cmd, const void* data, uint32_t size) const;
    // Does a shader of the pipeline declare `binding`? (For passes that bind one set of buffers
    // to variants using parts of it; pushing an undeclared binding throws.)
    [[nodiscard]] bool declares(uint32_t binding) const;
    void pushBuffer(VkCommandBuffer cmd, uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                    VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE) const;
    void pushImage(VkCommandBuffer cmd, uint32_t binding, VkDescriptorType type, VkImageView view,
                   VkImageLayout layout, VkSampler sampler = VK_NULL_HANDLE) const;

  private:
    friend Pipeline createComputePipeline(Device&, std::span<const uint32_t>, uint32_t);
    friend class GraphicsPipelineBuilder;
    // pushConstantBytes: what the C++ side pushes (sizeof its struct), which must be the
    // shaders' declared block size; `what` names the shader in a refusal.
    void createLayout(Device& device, const ShaderInterface& shaders, uint32_t pushConstantBytes,
                      const std::string& what);
    void checkPush(uint32_t binding, VkDescriptorType type) const;
    void destroy();
    std::vector<ReflectedBinding> m_bindings;
    Device* m_device = nullptr;
    VkDescriptorSetLayout m_setLayout = VK_NULL_HANDLE;
    VkPipelineLayout m_layout = VK_NULL_HANDLE;
    VkPipeline m_pipeline = VK_NULL_HANDLE;
    VkPipelineBindPoint m_bindPoint = VK_PIPELINE_BIND_POINT_COMPUTE;
};

VkShaderModule createShaderModule(Device& device, std::span<const uint32_t> spirv);

// Nearest filtering, clamp to edge: for passes that read images texel by texel with texelFetch.
// The caller destroys it (vkDestroySampler).
VkSampler createNearestSampler(Device& device);

// The layout from the shader's SPIR-V; pushConstantBytes must equal its push block's size.
Pipeline createComputePipeline(Device& device, std::span<const uint32_t> spirv,
                               uint32_t pushConstantBytes);

// Graphics pipelines for dynamic rendering. Defaults: triangle list, back faces not culled,
// depth test LESS with writes, no blending.
class GraphicsPipelineBuilder {
  public:
    explicit GraphicsPipelineBuilder(Device& device) : m_device(device) {}
    GraphicsPipelineBuilder& vertex(std::span<const uint32_t> spirv);
    GraphicsPipelineBuilder& geometry(std::span<const uint32_t> spirv);
    GraphicsPipelineBuilder& fragment(std::span<const uint32_t> spirv);
    // One interleaved vertex buffer at binding 0; attributes by (location, format, offset).
    GraphicsPipelineBuilder& vertexInput(uint32_t stride,
                                         std::vector<VkVertexInputAttributeDescription> attributes);
    GraphicsPipelineBuilder& colorFormats(std::vector<VkFormat> formats);
    GraphicsPipelineBuilder& depthFormat(VkFormat format);
    GraphicsPipelineBuilder& depthTest(bool test, bool write, VkCompareOp op = VK_COMPARE_OP_LESS);
    GraphicsPipelineBuilder& cullMode(VkCullModeFlags mode);
    // Clamp instead of clipping at the near/far planes (light-space passes: occluders nearer
    // than a fitted near plane still count, at depth 0). Needs the depthClamp feature.
    GraphicsPipelineBuilder& depthClamp(bool enable);
    // Depth bias enable and values as dynamic state (vkCmdSetDepthBiasEnable, vkCmdSetDepthBias;
    // both core in Vulkan 1.3), so one pipeline serves biased and unbiased shadow passes. A pass
    // using such a pipeline must set both before drawing.
    GraphicsPipelineBuilder& dynamicDepthBias(bool enable);
    // Over-estimating conservative rasterisation (VK_EXT_conservative_rasterization; the
    // device must have it: Features::conservativeRasterization).
    GraphicsPipelineBuilder& conservative(bool enable);
    GraphicsPipelineBuilder& pushConstantBytes(uint32_t bytes);
    Pipeline build();

  private:
    Device& m_device;
    std::vector<std::pair<VkShaderStageFlagBits, std::span<const uint32_t>>> m_stages;
    uint32_t m_stride = 0;
    std::vector<VkVertexInputAttributeDescription> m_attributes;
    std::vector<VkFormat> m_colorFormats;
    VkFormat m_depthFormat = VK_FORMAT_UNDEFINED;
    bool m_depthTest = true;
    bool m_depthWrite = true;
    VkCompareOp m_depthOp = VK_COMPARE_OP_LESS;
    VkCullModeFlags m_cull = VK_CULL_MODE_NONE;
    bool m_depthClamp = false;
    bool m_dynamicDepthBias = false;
    bool m_conservative = false;
    uint32_t m_pushBytes = 0;
};

// Dispatch helper: ceil(count / local) groups per dimension.
inline uint32_t groupCount(uint32_t count, uint32_t local) {
    return (count + local - 1) / local;
}

}  // namespace shadowlab::gpu
