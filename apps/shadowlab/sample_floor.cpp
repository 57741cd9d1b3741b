#include "apps/shadowlab/sample_floor.h"

#include <glm/glm.hpp>

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"
#include "shaders/sample_floor_comp.h"

namespace shadowlab::app {

SampleFloorPass::SampleFloorPass(gpu::Device& device) : m_device(device) {
    m_sampler = gpu::createNearestSampler(device);
    m_pipeline = gpu::createComputePipeline(device, kSampleFloorCompSpv, sizeof(glm::uvec4));
}

SampleFloorPass::~SampleFloorPass() {
    vkDestroySampler(m_device.handle(), m_sampler, nullptr);
}

graph::BufferHandle SampleFloorPass::add(graph::RenderGraph& graph, const render::GBuffer& gbuffer,
                                         const std::string& name) const {
    using graph::Usage;
    struct Data {
        graph::BufferHandle out;
    };
    graph::BufferHandle cleared =
        graph::addTypedPass<Data>(
            graph, name + ".clear", graph::PassKind::Transfer,
            [&](graph::PassBuilder& b, Data& d) {
                d.out = b.write(graph.createBuffer(name, {8}), Usage::TransferDst,
                                graph::Contents::Discard);
            },
            [](const Data& d, graph::PassContext& ctx) {
                vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(d.out), 0, 8, 0u);
            })
            .out;
    const render::GBuffer g = gbuffer;
    return graph::addTypedPass<Data>(
               graph, name, graph::PassKind::Compute,
               [&](graph::PassBuilder& b, Data& d) {
                   b.read(g.position, Usage::Sampled);
                   b.read(g.geoNormal, Usage::Sampled);
                   d.out = b.write(cleared, Usage::Storage);
               },
               [this, g](const Data& data, graph::PassContext& ctx) {
                   const graph::ImageDesc& d = ctx.imageDesc(g.position);
                   const glm::uvec4 size(d.width, d.height, 0, 0);
                   VkCommandBuffer cmd = ctx.commandBuffer();
                   m_pipeline.bind(cmd);
                   m_pipeline.pushImage(cmd, 0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                        ctx.imageView(g.position),
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, m_sampler);
                   m_pipeline.pushImage(cmd, 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                        ctx.imageView(g.geoNormal),
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, m_sampler);
                   m_pipeline.pushBuffer(cmd, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                         ctx.buffer(data.out));
                   m_pipeline.pushConstants(cmd, &size, sizeof size);
                   // 8x8 invocations of 4 pixels each: a group covers 32x8 pixels.
                   vkCmdDispatch(cmd, gpu::groupCount(d.width, 32), gpu::groupCount(d.height, 8),
                                 1);
               })
        .out;
}

}  // namespace shadowlab::app
