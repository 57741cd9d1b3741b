#include "framework/render/shade_pass.h"
#include "framework/render/render_interface.h"

#include "framework/gpu/device.h"
#include "framework/gpu/vk_check.h"
#include "framework/graph/typed_pass.h"
#include "shaders/shade_comp.h"

namespace shadowlab::render {

namespace {}  // namespace

graph::ImageHandle addConstantVisibility(graph::RenderGraph& graph, uint32_t width, uint32_t height,
                                         float value) {
    graph::ImageHandle vis =
        graph.createImage("visibility/none", {width, height, 1, kVisibilityFormat});
    struct Data {
        graph::ImageHandle out;
    };
    return graph::addTypedPass<Data>(
               graph, "visibility.constant", graph::PassKind::Transfer,
               [&](graph::PassBuilder& b, Data& d) {
                   d.out = b.write(vis, graph::Usage::TransferDst, graph::Contents::Discard);
               },
               [value](const Data& d, graph::PassContext& ctx) {
                   graph::ImageHandle out = d.out;
                   VkClearColorValue c{};
                   c.float32[0] = value;
                   VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                   vkCmdClearColorImage(ctx.commandBuffer(), ctx.image(out),
                                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &c, 1, &range);
               })
        .out;
}

ShadePass::ShadePass(gpu::Device& device) : m_device(device) {
    m_sampler = gpu::createNearestSampler(device);
    m_pipeline = gpu::createComputePipeline(device, kShadeCompSpv, sizeof(ShadePush));
}

ShadePass::~ShadePass() {
    vkDestroySampler(m_device.handle(), m_sampler, nullptr);
}

graph::ImageHandle ShadePass::add(graph::RenderGraph& graph, const GBuffer& gbuffer,
                                  graph::ImageHandle visibility, const FrameView& view) const {
    using graph::Usage;
    graph::ImageHandle lit = graph.createImage("lit", {view.width, view.height, 1, kLitFormat});
    struct Data {
        graph::ImageHandle out;
    };
    ShadePush pc{};
    const view::Light& L = view.light;
    if (L.type == view::LightType::Directional) {
        pc.light = glm::vec4(glm::normalize(L.direction), 0.0f);
    } else {
        pc.light = glm::vec4(glm::vec3(L.position - view.camera.position), 1.0f);
        pc.spotAxis = glm::vec4(glm::normalize(L.direction), std::cos(L.coneAngle));
    }
    pc.radiance = glm::vec4(L.color * L.intensity, 0.0f);
    pc.size = glm::uvec4(view.width, view.height, 0, 0);
    return graph::addTypedPass<Data>(
               graph, "shade", graph::PassKind::Compute,
               [&](graph::PassBuilder& b, Data& d) {
                   b.read(gbuffer.position, Usage::Sampled);
                   b.read(gbuffer.normal, Usage::Sampled);
                   b.read(gbuffer.albedo, Usage::Sampled);
                   b.read(visibility, Usage::Sampled);
                   d.out = b.write(lit, Usage::Storage, graph::Contents::Discard);
               },
               [this, pc, gbuffer, visibility](const Data& d, graph::PassContext& ctx) {
                   graph::ImageHandle out = d.out;
                   VkCommandBuffer cmd = ctx.commandBuffer();
                   constexpr VkImageLayout kRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
                   constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
                   m_pipeline.bind(cmd);
                   m_pipeline.pushImage(cmd, 0, kSampled, ctx.imageView(gbuffer.position), kRead,
                                        m_sampler);
                   m_pipeline.pushImage(cmd, 1, kSampled, ctx.imageView(gbuffer.normal), kRead,
                                        m_sampler);
                   m_pipeline.pushImage(cmd, 2, kSampled, ctx.imageView(gbuffer.albedo), kRead,
                                        m_sampler);
                   m_pipeline.pushImage(cmd, 3, kSampled, ctx.imageView(visibility), kRead,
                                        m_sampler);
                   m_pipeline.pushImage(cmd, 4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                        ctx.imageView(out), VK_IMAGE_LAYOUT_GENERAL);
                   m_pipeline.pushConstants(cmd, &pc, sizeof pc);
                   vkCmdDispatch(cmd, gpu::groupCount(pc.size.x, 8), gpu::groupCount(pc.size.y, 8),
                                 1);
               })
        .out;
}

}  // namespace shadowlab::render
