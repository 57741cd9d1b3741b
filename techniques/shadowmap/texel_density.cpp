#include "techniques/shadowmap/texel_density.h"

#include <glm/glm.hpp>

#include "framework/graph/typed_pass.h"
#include "shaders/texel_density_comp_cascades.h"
#include "shaders/texel_density_comp_single.h"

namespace shadowlab::shadowmap {

namespace {
using graph::Usage;
constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr auto kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
constexpr auto kImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
constexpr auto kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkFormat kDebugFormat = VK_FORMAT_R32_SFLOAT;
}  // namespace

TexelDensityPass::TexelDensityPass(gpu::Device& device, Source source)
    : m_pipe(gpu::createComputePipeline(
          device,
          source == Source::CascadeSet ? std::span<const uint32_t>(kTexelDensityCompCascadesSpv)
                                       : std::span<const uint32_t>(kTexelDensityCompSingleSpv),
          sizeof(glm::uvec4))) {}

graph::ImageHandle TexelDensityPass::add(shadow::FrameContext& ctx, graph::BufferHandle xforms,
                                         uint32_t res, uint32_t maps, VkSampler nearest,
                                         const std::string& prefix) const {
    graph::RenderGraph& g = ctx.graph;
    const uint32_t w = ctx.view.width, h = ctx.view.height;
    const render::GBuffer gb = ctx.gbuffer;
    graph::BufferHandle counts =
        g.createBuffer(prefix + ".density_counts", {VkDeviceSize(maps) * res * res * 4});
    graph::ImageHandle image = g.createImage(prefix + ".texel_density", {w, h, 1, kDebugFormat});
    struct Cleared {
        graph::BufferHandle counts;
    };
    counts = graph::addTypedPass<Cleared>(
                 g, prefix + ".density.clear", graph::PassKind::Transfer,
                 [&](graph::PassBuilder& b, Cleared& d) {
                     d.counts = b.write(counts, Usage::TransferDst, graph::Contents::Discard);
                 },
                 [](const Cleared& d, graph::PassContext& c) {
                     vkCmdFillBuffer(c.commandBuffer(), c.buffer(d.counts), 0, VK_WHOLE_SIZE, 0u);
                 })
                 .counts;
    struct Data {
        graph::BufferHandle counts;
        graph::ImageHandle image;
    };
    for (uint32_t mode = 0; mode < 2; ++mode) {
        const glm::uvec4 pc(w, h, res, mode);
        const Data out = graph::addTypedPass<Data>(
            g, prefix + (mode == 0 ? ".density.count" : ".density"), graph::PassKind::Compute,
            [&](graph::PassBuilder& b, Data& d) {
                b.read(xforms, Usage::Storage);
                b.read(gb.position, Usage::Sampled);
                d.counts = b.write(counts, Usage::Storage);
                d.image = b.write(image, Usage::Storage,
                                  mode == 0 ? graph::Contents::Discard : graph::Contents::Keep);
            },
            [this, xforms, gb, pc, nearest](const Data& d, graph::PassContext& c) {
                VkCommandBuffer cmd = c.commandBuffer();
                m_pipe.bind(cmd);
                m_pipe.pushBuffer(cmd, 0, kSsbo, c.buffer(xforms));
                m_pipe.pushImage(cmd, 1, kTex, c.imageView(gb.position),
                                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, nearest);
                m_pipe.pushBuffer(cmd, 2, kSsbo, c.buffer(d.counts));
                m_pipe.pushImage(cmd, 3, kImage, c.imageView(d.image), VK_IMAGE_LAYOUT_GENERAL,
                                 VK_NULL_HANDLE);
                m_pipe.pushConstants(cmd, &pc, sizeof pc);
                vkCmdDispatch(cmd, gpu::groupCount(pc.x, 8), gpu::groupCount(pc.y, 8), 1);
            });
        counts = out.counts;
        image = out.image;
    }
    return image;
}

}  // namespace shadowlab::shadowmap
