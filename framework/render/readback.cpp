#include "framework/render/readback.h"

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"

namespace shadowlab::render {
namespace {
struct ImageData {
    graph::ImageHandle out;
};
struct BufferData {
    graph::BufferHandle out;
};
}  // namespace
}  // namespace shadowlab::render

namespace shadowlab::render {

gpu::Buffer makeReadbackBuffer(gpu::Device& device, const graph::ImageDesc& desc,
                               std::string_view what) {
    VkDeviceSize bytes = VkDeviceSize(desc.width) * desc.height * gpu::bytesPerTexel(desc.format);
    return gpu::Buffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback,
                       what);
}

void addImageReadback(graph::RenderGraph& graph, graph::ImageHandle image, const gpu::Buffer& dst,
                      uint32_t layer) {
    using graph::Usage;
    std::string name = "readback." + graph.resourceName(image.resource);
    graph::BufferHandle target = graph.importBuffer(
        name, {dst.size()}, {dst.handle(), dst.usage() | VK_BUFFER_USAGE_TRANSFER_DST_BIT});
    graph::addTypedPass<BufferData>(
        graph, name, graph::PassKind::Transfer,
        [&](graph::PassBuilder& b, BufferData& d) {
            b.read(image, Usage::TransferSrc);
            d.out = b.write(target, Usage::TransferDst, graph::Contents::Discard);
            b.sideEffect();
        },
        [image, layer](const BufferData& data, graph::PassContext& ctx) {
            graph::BufferHandle out = data.out;
            const graph::ImageDesc& d = ctx.imageDesc(image);
            VkBufferImageCopy copy{};
            VkImageAspectFlags aspect = gpu::isDepthFormat(d.format) ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                                     : VK_IMAGE_ASPECT_COLOR_BIT;
            copy.imageSubresource = {aspect, 0, layer, 1};
            copy.imageExtent = {d.width, d.height, 1};
            vkCmdCopyImageToBuffer(ctx.commandBuffer(), ctx.image(image),
                                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, ctx.buffer(out), 1, &copy);
            // Host reads after the fence; the barrier makes the transfer writes visible to it.
            VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
            host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
            host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
            vkCmdPipelineBarrier(ctx.commandBuffer(), VK_PIPELINE_STAGE_TRANSFER_BIT,
                                 VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0, nullptr, 0, nullptr);
        });
}

graph::ImageHandle addImageUpload(graph::RenderGraph& graph, const std::string& name,
                                  const graph::ImageDesc& desc, const gpu::Buffer& src) {
    using graph::Usage;
    graph::BufferHandle source =
        graph.importBuffer("upload." + name, {src.size()},
                           {src.handle(), src.usage() | VK_BUFFER_USAGE_TRANSFER_SRC_BIT});
    graph::ImageHandle image = graph.createImage(name, desc);
    return graph::addTypedPass<ImageData>(
               graph, "upload." + name, graph::PassKind::Transfer,
               [&](graph::PassBuilder& b, ImageData& d) {
                   b.read(source, Usage::TransferSrc);
                   d.out = b.write(image, Usage::TransferDst, graph::Contents::Discard);
               },
               [source](const ImageData& d, graph::PassContext& ctx) {
                   const graph::ImageDesc& id = ctx.imageDesc(d.out);
                   VkBufferImageCopy copy{};
                   copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                   copy.imageExtent = {id.width, id.height, 1};
                   vkCmdCopyBufferToImage(ctx.commandBuffer(), ctx.buffer(source), ctx.image(d.out),
                                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
               })
        .out;
}

void addBufferReadback(graph::RenderGraph& graph, graph::BufferHandle buffer,
                       const gpu::Buffer& dst) {
    using graph::Usage;
    std::string name = "readback." + graph.resourceName(buffer.resource);
    graph::BufferHandle target = graph.importBuffer(
        name, {dst.size()}, {dst.handle(), dst.usage() | VK_BUFFER_USAGE_TRANSFER_DST_BIT});
    graph::addTypedPass<BufferData>(
        graph, name, graph::PassKind::Transfer,
        [&](graph::PassBuilder& b, BufferData& d) {
            b.read(buffer, Usage::TransferSrc);
            d.out = b.write(target, Usage::TransferDst, graph::Contents::Discard);
            b.sideEffect();
        },
        [buffer](const BufferData& data, graph::PassContext& ctx) {
            graph::BufferHandle out = data.out;
            VkBufferCopy copy{0, 0,
                              std::min(ctx.bufferDesc(buffer).size, ctx.bufferDesc(out).size)};
            vkCmdCopyBuffer(ctx.commandBuffer(), ctx.buffer(buffer), ctx.buffer(out), 1, &copy);
            VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
            host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
            host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
            vkCmdPipelineBarrier(ctx.commandBuffer(), VK_PIPELINE_STAGE_TRANSFER_BIT,
                                 VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0, nullptr, 0, nullptr);
        });
}

}  // namespace shadowlab::render
