#include "framework/render/bounds_pass.h"

#include <cstring>

#include "framework/gpu/device.h"
#include "framework/gpu/vk_check.h"
#include "framework/graph/typed_pass.h"
#include "shaders/bounds_comp.h"

namespace shadowlab::render {

namespace {
struct BoundsPush {
    glm::mat4 transform;
    glm::uvec4 size;
};
}  // namespace

uint32_t encodeOrderedBits(float value) {
    uint32_t u;
    std::memcpy(&u, &value, 4);
    return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

float decodeOrderedBits(uint32_t bits) {
    uint32_t u = (bits & 0x80000000u) ? (bits & 0x7fffffffu) : ~bits;
    float f;
    std::memcpy(&f, &u, 4);
    return f;
}

BoundsPass::BoundsPass(gpu::Device& device) : m_device(device) {
    m_sampler = gpu::createNearestSampler(device);
    m_pipeline = gpu::createComputePipeline(device, kBoundsCompSpv, sizeof(BoundsPush));
}

BoundsPass::~BoundsPass() {
    vkDestroySampler(m_device.handle(), m_sampler, nullptr);
}

graph::BufferHandle BoundsPass::add(graph::RenderGraph& graph, graph::ImageHandle position,
                                    const glm::mat4& transform, const std::string& name) const {
    using graph::Usage;
    graph::BufferHandle buf = graph.createBuffer(name, {kSampleBoundsBytes});
    struct Data {
        graph::BufferHandle out;
    };
    graph::BufferHandle cleared =
        graph::addTypedPass<Data>(
            graph, name + ".clear", graph::PassKind::Transfer,
            [&](graph::PassBuilder& b, Data& d) {
                d.out = b.write(buf, Usage::TransferDst, graph::Contents::Discard);
            },
            [](const Data& d, graph::PassContext& ctx) {
                graph::BufferHandle cleared = d.out;
                // min fields start at the largest ordered value, max and count at 0.
                vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(cleared), 0, 12, 0xffffffffu);
                vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(cleared), 12, 20, 0u);
            })
            .out;
    BoundsPush pc{transform, glm::uvec4(0)};
    return graph::addTypedPass<Data>(
               graph, name, graph::PassKind::Compute,
               [&](graph::PassBuilder& b, Data& d) {
                   b.read(position, Usage::Sampled);
                   d.out = b.write(cleared, Usage::Storage);
               },
               [this, pc, position](const Data& data, graph::PassContext& ctx) mutable {
                   graph::BufferHandle out = data.out;
                   const graph::ImageDesc& d = ctx.imageDesc(position);
                   pc.size = glm::uvec4(d.width, d.height, 0, 0);
                   VkCommandBuffer cmd = ctx.commandBuffer();
                   m_pipeline.bind(cmd);
                   m_pipeline.pushImage(cmd, 0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                        ctx.imageView(position),
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, m_sampler);
                   m_pipeline.pushBuffer(cmd, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                         ctx.buffer(out));
                   m_pipeline.pushConstants(cmd, &pc, sizeof pc);
                   vkCmdDispatch(cmd, gpu::groupCount(d.width, 32), gpu::groupCount(d.height, 32),
                                 1);
               })
        .out;
}

}  // namespace shadowlab::render
