#include "framework/render/light_depth_pass.h"
#include "framework/render/render_interface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"
#include "shaders/light_depth_alpha_frag.h"
#include "shaders/light_depth_vert.h"
#include "shaders/light_depth_vert_alpha.h"
#include "shaders/light_depth_xform_vert.h"
#include "shaders/light_depth_xform_vert_alpha.h"

namespace shadowlab::render {

void beginSquareDepthRendering(VkCommandBuffer cmd, VkImageView view, uint32_t resolution,
                               DepthTarget target, uint32_t layers) {
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = view;
    if (target == DepthTarget::Clear) {
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        depth.clearValue.depthStencil = {1.0f, 0};
    } else if (target == DepthTarget::Keep) {
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    } else {
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_NONE;
    }
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {resolution, resolution}};
    ri.layerCount = layers;
    ri.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &ri);
    VkViewport vp{0.0f, 0.0f, float(resolution), float(resolution), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {resolution, resolution}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

namespace {

bool isDepthOnlyFormat(VkFormat format) {
    // Stencil formats would need a stencil attachment and aspect handling nobody here wants.
    return format == VK_FORMAT_D16_UNORM || format == VK_FORMAT_X8_D24_UNORM_PACK32 ||
           format == VK_FORMAT_D32_SFLOAT;
}

struct LightDepthData {
    graph::ImageHandle depth;
};

}  // namespace

LightDepthPass::LightDepthPass(gpu::Device& device) : m_device(device) {
    // The default format's pipelines up front, so the common case builds nothing mid-frame.
    pipeline({VK_FORMAT_D32_SFLOAT, false, false, false});
    if (device.features().depthClamp) pipeline({VK_FORMAT_D32_SFLOAT, true, false, false});
}

void LightDepthPass::checkOptions(const gpu::Features& features, const LightDepthOptions& options) {
    if (options.resolution == 0 ||
        (features.maxImageDimension2D && options.resolution > features.maxImageDimension2D)) {
        throw std::runtime_error("light depth: resolution " + std::to_string(options.resolution) +
                                 " is outside [1, " + std::to_string(features.maxImageDimension2D) +
                                 "]");
    }
    if (!isDepthOnlyFormat(options.format)) {
        throw std::runtime_error("light depth: format " + std::to_string(int(options.format)) +
                                 " is not a depth-only format (D16, X8_D24 or D32_SFLOAT)");
    }
    if (!std::isfinite(options.depthBiasConstant) || !std::isfinite(options.depthBiasSlope)) {
        throw std::runtime_error("light depth: depth bias must be finite");
    }
    if (options.depthClamp && !features.depthClamp) {
        throw std::runtime_error(
            "light depth: depth clamp was requested but the device lacks the depthClamp "
            "feature; set LightDepthOptions::depthClamp = false (occluders in front of the near "
            "plane are then clipped away)");
    }
}

const gpu::Pipeline& LightDepthPass::pipeline(const PipelineKey& key) const {
    std::lock_guard lock(m_mutex);
    auto it = m_pipelines.find(key);
    if (it != m_pipelines.end()) return it->second;
    using Spirv = std::span<const uint32_t>;
    const Spirv vertex =
        key.fromBuffer
            ? (key.alpha ? Spirv(kLightDepthXformVertAlphaSpv) : Spirv(kLightDepthXformVertSpv))
            : (key.alpha ? Spirv(kLightDepthVertAlphaSpv) : Spirv(kLightDepthVertSpv));
    // Positions only (location 0 of the 24-byte Vertex); no fragment stage (but for the alpha
    // test) and no colour attachment. Bias is dynamic so biased and unbiased maps share one
    // pipeline; clamp cannot be dynamic without VK_EXT_extended_dynamic_state3, hence one
    // pipeline per setting.
    gpu::GraphicsPipelineBuilder builder(m_device);
    builder.vertex(vertex)
        .vertexInput(sizeof(Vertex), {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}})
        .depthFormat(key.format)
        .depthTest(true, true, VK_COMPARE_OP_LESS)
        .depthClamp(key.clamp)
        .dynamicDepthBias(true)
        .pushConstantBytes(sizeof(LightDepthPush));
    if (key.alpha) builder.fragment(kLightDepthAlphaFragSpv);
    return m_pipelines.emplace(key, builder.build()).first->second;
}

graph::ImageHandle LightDepthPass::add(graph::RenderGraph& graph, const GpuScene& scene,
                                       const SceneBuffers& buffers, const glm::mat4& viewProj,
                                       const glm::vec3& sceneOffset,
                                       const LightDepthOptions& options,
                                       const std::string& name) const {
    return addImpl(graph, scene, buffers, viewProj, Layers{}, sceneOffset, options, name);
}

graph::ImageHandle LightDepthPass::add(graph::RenderGraph& graph, const GpuScene& scene,
                                       const SceneBuffers& buffers, graph::BufferHandle xform,
                                       const glm::vec3& sceneOffset,
                                       const LightDepthOptions& options,
                                       const std::string& name) const {
    if (!xform.valid()) throw std::invalid_argument("light depth: the transform buffer is unset");
    return add(graph, scene, buffers, Layers{xform, 1, {}, 0}, sceneOffset, options, name);
}

graph::ImageHandle LightDepthPass::add(graph::RenderGraph& graph, const GpuScene& scene,
                                       const SceneBuffers& buffers, const Layers& layers,
                                       const glm::vec3& sceneOffset,
                                       const LightDepthOptions& options,
                                       const std::string& name) const {
    if (!layers.xforms.valid())
        throw std::invalid_argument("light depth: the transform buffer is unset");
    if (layers.layers == 0 || (m_device.features().maxImageArrayLayers &&
                               layers.layers > m_device.features().maxImageArrayLayers)) {
        throw std::runtime_error("light depth: " + std::to_string(layers.layers) +
                                 " layers is outside [1, " +
                                 std::to_string(m_device.features().maxImageArrayLayers) + "]");
    }
    return addImpl(graph, scene, buffers, glm::mat4(1.0f), layers, sceneOffset, options, name);
}

graph::ImageHandle LightDepthPass::addImpl(graph::RenderGraph& graph, const GpuScene& scene,
                                           const SceneBuffers& buffers, const glm::mat4& viewProj,
                                           const Layers& layers, const glm::vec3& sceneOffset,
                                           const LightDepthOptions& options,
                                           const std::string& name) const {
    using graph::Usage;
    checkOptions(m_device.features(), options);
    VkFormatProperties fp{};
    vkGetPhysicalDeviceFormatProperties(m_device.physical(), options.format, &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)) {
        throw std::runtime_error("light depth: device '" + m_device.info().name +
                                 "' cannot render to depth format " +
                                 std::to_string(int(options.format)));
    }
    // Resolved here, at graph-building time: the exec callback must not build pipelines.
    const bool fromBuffer = layers.xforms.valid();
    const graph::BufferHandle xform = layers.xforms, indirect = layers.indirect;
    const uint32_t layerCount = std::max(layers.layers, 1u), perLayer = layers.drawsPerLayer;
    const bool multiDraw = m_device.features().multiDrawIndirect;
    const bool alpha = buffers.hasAlpha();
    const gpu::Pipeline* pipe = &pipeline({options.format, options.depthClamp, fromBuffer, alpha});
    const uint32_t res = options.resolution;
    graph::ImageHandle image =
        graph.createImage(name + ".depth", {res, res, layerCount, options.format, layers.array});
    LightDepthPush pc{viewProj, glm::vec4(sceneOffset, 0.0f), 0u};
    const bool bias = options.depthBiasConstant != 0.0f || options.depthBiasSlope != 0.0f;
    return graph::addTypedPass<LightDepthData>(
               graph, name, graph::PassKind::Graphics,
               [&](graph::PassBuilder& b, LightDepthData& d) {
                   b.read(buffers.vertices, Usage::Vertex);
                   b.read(buffers.indices, Usage::Index);
                   if (fromBuffer) b.read(xform, Usage::Storage);
                   if (indirect.valid()) b.read(indirect, Usage::Indirect);
                   if (alpha)
                       for (graph::BufferHandle h :
                            {buffers.alphaMaterials, buffers.alphaTexels, buffers.alphaVertices})
                           b.read(h, Usage::Storage);
                   d.depth = b.write(image, Usage::DepthAttachment, graph::Contents::Discard);
               },
               [=, &scene](const LightDepthData& d, graph::PassContext& ctx) mutable {
                   VkCommandBuffer cmd = ctx.commandBuffer();
                   for (uint32_t layer = 0; layer < layerCount; ++layer) {
                       VkImageView view = layerCount > 1 ? ctx.imageLayerView(d.depth, layer)
                                                         : ctx.imageView(d.depth);
                       beginSquareDepthRendering(cmd, view, res, DepthTarget::Clear);
                       pipe->bind(cmd);
                       constexpr VkDescriptorType kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
                       if (xform.valid()) pipe->pushBuffer(cmd, 0, kSsbo, ctx.buffer(xform));
                       if (alpha) {
                           pipe->pushBuffer(cmd, 1, kSsbo, ctx.buffer(buffers.alphaMaterials));
                           pipe->pushBuffer(cmd, 2, kSsbo, ctx.buffer(buffers.alphaTexels));
                           pipe->pushBuffer(cmd, 3, kSsbo, ctx.buffer(buffers.alphaVertices));
                       }
                       // Bias off is a disabled stage, not a zero bias, so unbiased depths are
                       // exact. Clamp 0 = no bias clamp (no depthBiasClamp feature needed).
                       vkCmdSetDepthBiasEnable(cmd, bias ? VK_TRUE : VK_FALSE);
                       vkCmdSetDepthBias(cmd, options.depthBiasConstant, 0.0f,
                                         options.depthBiasSlope);
                       pc.layer = layer;
                       pipe->pushConstants(cmd, &pc, sizeof pc);
                       VkDeviceSize zero = 0;
                       VkBuffer vb = ctx.buffer(buffers.vertices);
                       vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
                       vkCmdBindIndexBuffer(cmd, ctx.buffer(buffers.indices), 0,
                                            VK_INDEX_TYPE_UINT32);
                       if (indirect.valid()) {
                           constexpr uint32_t kStride = sizeof(VkDrawIndexedIndirectCommand);
                           const VkDeviceSize first = VkDeviceSize(layer) * perLayer * kStride;
                           if (multiDraw) {
                               vkCmdDrawIndexedIndirect(cmd, ctx.buffer(indirect), first, perLayer,
                                                        kStride);
                           } else {
                               for (uint32_t k = 0; k < perLayer; ++k)
                                   vkCmdDrawIndexedIndirect(cmd, ctx.buffer(indirect),
                                                            first + k * kStride, 1, kStride);
                           }
                       } else {
                           for (const DrawRange& r : scene.draws()) {
                               if (r.indexCount == 0) continue;
                               vkCmdDrawIndexed(cmd, r.indexCount, 1, r.firstIndex, r.vertexOffset,
                                                0);
                           }
                       }
                       vkCmdEndRendering(cmd);
                   }
               })
        .depth;
}

}  // namespace shadowlab::render
