#pragma once
// Shared helpers for the GPU-free render graph tests.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "framework/graph/render_graph.h"

namespace shadowlab::graph::test {

// Stands in for the executor: no command buffer, no physical resources.
class FakeContext : public PassContext {
  public:
    VkCommandBuffer commandBuffer() const override { return VK_NULL_HANDLE; }
    VkImage image(ImageHandle) const override { return VK_NULL_HANDLE; }
    VkImageView imageView(ImageHandle) const override { return VK_NULL_HANDLE; }
    VkImageView imageLayerView(ImageHandle, uint32_t) const override { return VK_NULL_HANDLE; }
    VkBuffer buffer(BufferHandle) const override { return VK_NULL_HANDLE; }
    const ImageDesc& imageDesc(ImageHandle) const override { return m_image; }
    const BufferDesc& bufferDesc(BufferHandle) const override { return m_buffer; }

  private:
    ImageDesc m_image;
    BufferDesc m_buffer;
};

// Runs the compiled passes in order, as the executor does.
inline void executeAll(const RenderGraph& graph, PassContext& context) {
    for (const CompiledPass& pass : graph.compiled().passes) graph.executePass(pass.pass, context);
}

inline std::vector<PassId> executionOrder(const CompiledGraph& compiled) {
    std::vector<PassId> order;
    for (const CompiledPass& pass : compiled.passes) order.push_back(pass.pass);
    return order;
}

inline const CompiledPass* findPass(const CompiledGraph& compiled, PassId pass) {
    for (const CompiledPass& p : compiled.passes) {
        if (p.pass == pass) return &p;
    }
    return nullptr;
}

inline std::vector<Barrier> barriersFor(const CompiledGraph& compiled, PassId pass,
                                        uint32_t resource) {
    std::vector<Barrier> result;
    const CompiledPass* p = findPass(compiled, pass);
    if (p == nullptr) return result;
    for (const Barrier& b : p->barriers) {
        if (b.resource == resource) result.push_back(b);
    }
    return result;
}

inline const Allocation* findAllocation(const CompiledGraph& compiled, uint32_t resource) {
    for (const Allocation& a : compiled.allocations) {
        if (a.resource == resource) return &a;
    }
    return nullptr;
}

inline ImageDesc colorDesc(uint32_t width = 64, uint32_t height = 64) {
    return ImageDesc{width, height, 1, VK_FORMAT_R8G8B8A8_UNORM};
}

inline ImageDesc depthDesc(uint32_t width = 64, uint32_t height = 64) {
    return ImageDesc{width, height, 1, VK_FORMAT_D32_SFLOAT};
}

inline constexpr VkImageUsageFlags kAllImageUsage =
    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
    VK_IMAGE_USAGE_TRANSFER_DST_BIT;

inline constexpr VkBufferUsageFlags kAllBufferUsage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT |
    VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT |
    VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
    VK_BUFFER_USAGE_TRANSFER_DST_BIT;

// The message of the GraphError `fn` throws; fails the test when it throws nothing.
template <typename Fn>
std::string errorOf(Fn&& fn) {
    try {
        fn();
    } catch (const GraphError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected a GraphError";
    return {};
}

}  // namespace shadowlab::graph::test
