#include "framework/gpu/pipeline.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "framework/gpu/device.h"
#include "framework/gpu/vk_check.h"

namespace shadowlab::gpu {

VkShaderModule createShaderModule(Device& device, std::span<const uint32_t> spirv) {
    VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    ci.codeSize = spirv.size_bytes();
    ci.pCode = spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    SL_VK_CHECK(vkCreateShaderModule(device.handle(), &ci, nullptr, &module));
    return module;
}

VkSampler createNearestSampler(Device& device) {
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = si.minFilter = VK_FILTER_NEAREST;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler = VK_NULL_HANDLE;
    SL_VK_CHECK(vkCreateSampler(device.handle(), &si, nullptr, &sampler));
    return sampler;
}

Pipeline::~Pipeline() {
    destroy();
}

void Pipeline::destroy() {
    if (!m_device) return;
    VkDevice d = m_device->handle();
    if (m_pipeline) vkDestroyPipeline(d, m_pipeline, nullptr);
    if (m_layout) vkDestroyPipelineLayout(d, m_layout, nullptr);
    if (m_setLayout) vkDestroyDescriptorSetLayout(d, m_setLayout, nullptr);
    m_pipeline = VK_NULL_HANDLE;
    m_layout = VK_NULL_HANDLE;
    m_setLayout = VK_NULL_HANDLE;
}

Pipeline& Pipeline::operator=(Pipeline&& other) noexcept {
    if (this != &other) {
        destroy();
        m_device = std::exchange(other.m_device, nullptr);
        m_setLayout = std::exchange(other.m_setLayout, VK_NULL_HANDLE);
        m_layout = std::exchange(other.m_layout, VK_NULL_HANDLE);
        m_pipeline = std::exchange(other.m_pipeline, VK_NULL_HANDLE);
        m_bindPoint = other.m_bindPoint;
        m_bindings = std::move(other.m_bindings);
    }
    return *this;
}

bool Pipeline::declares(uint32_t binding) const {
    return std::any_of(m_bindings.begin(), m_bindings.end(),
                       [&](const ReflectedBinding& b) { return b.binding == binding; });
}

void Pipeline::checkPush(uint32_t binding, VkDescriptorType type) const {
    const auto it = std::find_if(m_bindings.begin(), m_bindings.end(),
                                 [&](const ReflectedBinding& b) { return b.binding == binding; });
    if (it == m_bindings.end())
        throw std::logic_error("a pass pushes binding " + std::to_string(binding) +
                               ", which its shaders do not declare");
    if (it->type != type)
        throw std::logic_error("a pass pushes a " + std::string(toString(type)) + " at binding " +
                               std::to_string(binding) + ", which its shaders declare as a " +
                               toString(it->type));
}

void Pipeline::createLayout(Device& device, const ShaderInterface& shaders,
                            uint32_t pushConstantBytes, const std::string& what) {
    if (shaders.pushConstantBytes != pushConstantBytes) {
        throw std::logic_error(what + " declares " + std::to_string(shaders.pushConstantBytes) +
                               " bytes of push constants, but its pass pushes " +
                               std::to_string(pushConstantBytes));
    }
    m_device = &device;
    m_bindings = shaders.bindings;
    std::vector<VkDescriptorSetLayoutBinding> b;
    for (const ReflectedBinding& x : shaders.bindings)
        b.push_back({x.binding, x.type, 1, x.stages, nullptr});
    VkDescriptorSetLayoutCreateInfo sci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    sci.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    sci.bindingCount = static_cast<uint32_t>(b.size());
    sci.pBindings = b.data();
    SL_VK_CHECK(vkCreateDescriptorSetLayout(device.handle(), &sci, nullptr, &m_setLayout));
    VkPushConstantRange range{VK_SHADER_STAGE_ALL, 0, pushConstantBytes};
    VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    lci.setLayoutCount = 1;
    lci.pSetLayouts = &m_setLayout;
    lci.pushConstantRangeCount = pushConstantBytes ? 1 : 0;
    lci.pPushConstantRanges = &range;
    SL_VK_CHECK(vkCreatePipelineLayout(device.handle(), &lci, nullptr, &m_layout));
}

void Pipeline::pushConstants(VkCommandBuffer cmd, const void* data, uint32_t size) const {
    vkCmdPushConstants(cmd, m_layout, VK_SHADER_STAGE_ALL, 0, size, data);
}

void Pipeline::pushBuffer(VkCommandBuffer cmd, uint32_t binding, VkDescriptorType type,
                          VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range) const {
    checkPush(binding, type);
    VkDescriptorBufferInfo info{buffer, offset, range};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pBufferInfo = &info;
    m_device->cmdPushDescriptorSet(cmd, m_bindPoint, m_layout, 0, 1, &w);
}

void Pipeline::pushImage(VkCommandBuffer cmd, uint32_t binding, VkDescriptorType type,
                         VkImageView view, VkImageLayout layout, VkSampler sampler) const {
    checkPush(binding, type);
    VkDescriptorImageInfo info{sampler, view, layout};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pImageInfo = &info;
    m_device->cmdPushDescriptorSet(cmd, m_bindPoint, m_layout, 0, 1, &w);
}

Pipeline createComputePipeline(Device& device, std::span<const uint32_t> spirv,
                               uint32_t pushConstantBytes) {
    Pipeline p;
    p.m_bindPoint = VK_PIPELINE_BIND_POINT_COMPUTE;
    p.createLayout(device, reflectShader(spirv, VK_SHADER_STAGE_COMPUTE_BIT), pushConstantBytes,
                   "a compute shader");
    VkShaderModule module = createShaderModule(device, spirv);
    VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    ci.stage.module = module;
    ci.stage.pName = "main";
    ci.layout = p.m_layout;
    VkResult r =
        vkCreateComputePipelines(device.handle(), VK_NULL_HANDLE, 1, &ci, nullptr, &p.m_pipeline);
    vkDestroyShaderModule(device.handle(), module, nullptr);
    SL_VK_CHECK(r);
    return p;
}

GraphicsPipelineBuilder& GraphicsPipelineBuilder::vertex(std::span<const uint32_t> spirv) {
    m_stages.emplace_back(VK_SHADER_STAGE_VERTEX_BIT, spirv);
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::geometry(std::span<const uint32_t> spirv) {
    m_stages.emplace_back(VK_SHADER_STAGE_GEOMETRY_BIT, spirv);
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::fragment(std::span<const uint32_t> spirv) {
    m_stages.emplace_back(VK_SHADER_STAGE_FRAGMENT_BIT, spirv);
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::vertexInput(
    uint32_t stride, std::vector<VkVertexInputAttributeDescription> attributes) {
    m_stride = stride;
    m_attributes = std::move(attributes);
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::colorFormats(std::vector<VkFormat> formats) {
    m_colorFormats = std::move(formats);
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::depthFormat(VkFormat format) {
    m_depthFormat = format;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::depthTest(bool test, bool write, VkCompareOp op) {
    m_depthTest = test;
    m_depthWrite = write;
    m_depthOp = op;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::cullMode(VkCullModeFlags mode) {
    m_cull = mode;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::depthClamp(bool enable) {
    m_depthClamp = enable;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::dynamicDepthBias(bool enable) {
    m_dynamicDepthBias = enable;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::conservative(bool enable) {
    m_conservative = enable;
    return *this;
}
GraphicsPipelineBuilder& GraphicsPipelineBuilder::pushConstantBytes(uint32_t bytes) {
    m_pushBytes = bytes;
    return *this;
}

Pipeline GraphicsPipelineBuilder::build() {
    Pipeline p;
    p.m_bindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    ShaderInterface shaders;
    for (const auto& [stage, code] : m_stages) shaders.merge(reflectShader(code, stage));
    p.createLayout(m_device, shaders, m_pushBytes, "a graphics pipeline's shaders");

    std::vector<VkShaderModule> modules;
    std::vector<VkPipelineShaderStageCreateInfo> stages;
    for (auto& [stage, code] : m_stages) {
        modules.push_back(createShaderModule(m_device, code));
        VkPipelineShaderStageCreateInfo s{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        s.stage = stage;
        s.module = modules.back();
        s.pName = "main";
        stages.push_back(s);
    }

    VkVertexInputBindingDescription vb{0, m_stride, VK_VERTEX_INPUT_RATE_VERTEX};
    VkPipelineVertexInputStateCreateInfo vi{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    if (m_stride) {
        vi.vertexBindingDescriptionCount = 1;
        vi.pVertexBindingDescriptions = &vb;
        vi.vertexAttributeDescriptionCount = static_cast<uint32_t>(m_attributes.size());
        vi.pVertexAttributeDescriptions = m_attributes.data();
    }
    VkPipelineInputAssemblyStateCreateInfo ia{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    vp.viewportCount = 1;
    vp.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo rs{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    rs.polygonMode = VK_POLYGON_MODE_FILL;
    rs.depthClampEnable = m_depthClamp ? VK_TRUE : VK_FALSE;
    VkPipelineRasterizationConservativeStateCreateInfoEXT cons{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_CONSERVATIVE_STATE_CREATE_INFO_EXT};
    cons.conservativeRasterizationMode = VK_CONSERVATIVE_RASTERIZATION_MODE_OVERESTIMATE_EXT;
    if (m_conservative) {
        if (!m_device.features().conservativeRasterization) {
            throw GpuError(
                "conservative rasterisation was requested but the device lacks "
                "VK_EXT_conservative_rasterization");
        }
        rs.pNext = &cons;
    }
    rs.cullMode = m_cull;
    rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    rs.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo ms{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo ds{
        VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    ds.depthTestEnable = m_depthFormat != VK_FORMAT_UNDEFINED && m_depthTest;
    ds.depthWriteEnable = m_depthFormat != VK_FORMAT_UNDEFINED && m_depthWrite;
    ds.depthCompareOp = m_depthOp;
    std::vector<VkPipelineColorBlendAttachmentState> blends(m_colorFormats.size());
    for (auto& b : blends) b.colorWriteMask = 0xF;
    VkPipelineColorBlendStateCreateInfo cb{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    cb.attachmentCount = static_cast<uint32_t>(blends.size());
    cb.pAttachments = blends.data();
    std::vector<VkDynamicState> dyn = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    if (m_dynamicDepthBias) {
        dyn.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS_ENABLE);
        dyn.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
    }
    VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dy.dynamicStateCount = static_cast<uint32_t>(dyn.size());
    dy.pDynamicStates = dyn.data();
    VkPipelineRenderingCreateInfo ri{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    ri.colorAttachmentCount = static_cast<uint32_t>(m_colorFormats.size());
    ri.pColorAttachmentFormats = m_colorFormats.data();
    ri.depthAttachmentFormat = m_depthFormat;

    VkGraphicsPipelineCreateInfo ci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    ci.pNext = &ri;
    ci.stageCount = static_cast<uint32_t>(stages.size());
    ci.pStages = stages.data();
    ci.pVertexInputState = &vi;
    ci.pInputAssemblyState = &ia;
    ci.pViewportState = &vp;
    ci.pRasterizationState = &rs;
    ci.pMultisampleState = &ms;
    ci.pDepthStencilState = &ds;
    ci.pColorBlendState = &cb;
    ci.pDynamicState = &dy;
    ci.layout = p.m_layout;
    VkResult r = vkCreateGraphicsPipelines(m_device.handle(), VK_NULL_HANDLE, 1, &ci, nullptr,
                                           &p.m_pipeline);
    for (VkShaderModule m : modules) vkDestroyShaderModule(m_device.handle(), m, nullptr);
    SL_VK_CHECK(r);
    return p;
}

}  // namespace shadowlab::gpu
