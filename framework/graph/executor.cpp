#include "framework/graph/executor.h"

#include <algorithm>
#include <sstream>

#include "framework/gpu/device.h"
#include "framework/gpu/queries.h"
#include "framework/gpu/resources.h"
#include "framework/gpu/vk_check.h"

namespace shadowlab::graph {

namespace {
constexpr uint32_t kMaxTimedPasses = 256;
}

struct GraphExecutor::Physical {
    gpu::Image image;                       // transient image
    VkBuffer ownedBuffer = VK_NULL_HANDLE;  // transient buffer bound into the heap
    VkImage vkImage = VK_NULL_HANDLE;
    VkImageView vkView = VK_NULL_HANDLE;
    VkBuffer vkBuffer = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    ~Physical() {
        if (ownedBuffer) vkDestroyBuffer(device, ownedBuffer, nullptr);
    }
};

namespace {

class Context final : public PassContext {
  public:
    Context(const RenderGraph& graph, const GraphExecutor& exec, VkCommandBuffer cmd)
        : m_graph(graph), m_exec(exec), m_cmd(cmd) {}
    VkCommandBuffer commandBuffer() const override { return m_cmd; }
    VkImage image(ImageHandle h) const override {
        return check(m_exec.image(h.resource), h, "image");
    }
    VkImageView imageView(ImageHandle h) const override {
        return check(m_exec.imageView(h.resource), h, "image view");
    }
    VkImageView imageLayerView(ImageHandle h, uint32_t layer) const override {
        return check(m_exec.imageLayerView(h.resource, layer), h, "layer view");
    }
    VkBuffer buffer(BufferHandle h) const override {
        return check(m_exec.buffer(h.resource), h, "buffer");
    }
    const ImageDesc& imageDesc(ImageHandle h) const override {
        return m_graph.imageDesc(h.resource);
    }
    const BufferDesc& bufferDesc(BufferHandle h) const override {
        return m_graph.bufferDesc(h.resource);
    }

  private:
    // A pass may only touch what it declared; anything else has no physical object here.
    template <typename T>
    T check(T object, Handle h, const char* what) const {
        if (object == VK_NULL_HANDLE) {
            std::string name =
                h.resource < m_graph.resourceCount() ? m_graph.resourceName(h.resource) : "?";
            throw GraphError("resource '" + name + "' has no physical " + what + " in this frame");
        }
        return object;
    }
    const RenderGraph& m_graph;
    const GraphExecutor& m_exec;
    VkCommandBuffer m_cmd;
};

VkImageAspectFlags aspectOf(VkFormat format) {
    return gpu::isDepthFormat(format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

VkBufferCreateInfo bufferInfo(VkDeviceSize size, VkBufferUsageFlags usage) {
    VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    ci.size = std::max<VkDeviceSize>(size, 4);
    // Transfers both ways so passes may clear, fill and read back any transient.
    ci.usage = usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    return ci;
}

gpu::ImageCreate imageCreate(const ImageDesc& d, VkImageUsageFlags usage) {
    // TRANSFER_SRC so any graph image can be read back by tests and reports.
    return {d.width, d.height, d.layers, d.format, usage | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
            d.array};
}

// Every transient against the device's limits before Vulkan sees its description (the memory
// requirement queries of the second compile included), named as the graph names it.
void checkTransients(const gpu::AllocationLimits& limits, const RenderGraph& graph,
                     const CompiledGraph& c) {
    for (const Allocation& a : c.allocations) {
        const std::string& name = graph.resourceName(a.resource);
        if (graph.resourceType(a.resource) == ResourceType::Image) {
            const ImageDesc& d = graph.imageDesc(a.resource);
            gpu::checkImage(limits, "the frame's image '" + name + "'", d.width, d.height, d.layers,
                            d.format);
        } else {
            gpu::checkBuffer(limits, "the frame's buffer '" + name + "'",
                             bufferInfo(graph.bufferDesc(a.resource).size, 0).size);
        }
    }
}

}  // namespace

GraphExecutor::GraphExecutor(gpu::Device& device)
    : m_device(device),
      m_timestamps(std::make_unique<gpu::TimestampPool>(device, kMaxTimedPasses)) {}

GraphExecutor::~GraphExecutor() {
    vkDeviceWaitIdle(m_device.handle());
    m_physical.clear();
    m_heap.reset();
}

std::string GraphExecutor::planSignature(const RenderGraph& graph) const {
    const CompiledGraph& c = graph.compiled();
    std::ostringstream s;
    s << c.heapSize << ';';
    for (const Allocation& a : c.allocations) {
        s << a.resource << ':' << a.offset << ':' << a.size << ':';
        if (graph.resourceType(a.resource) == ResourceType::Image) {
            const ImageDesc& d = graph.imageDesc(a.resource);
            s << d.width << 'x' << d.height << 'x' << d.layers << (d.array ? "a" : "") << 'f'
              << d.format << 'u' << c.imageUsage[a.resource];
        } else {
            s << graph.bufferDesc(a.resource).size << 'u' << c.bufferUsage[a.resource];
        }
        s << ';';
    }
    return s.str();
}

void GraphExecutor::allocate(const RenderGraph& graph) {
    const CompiledGraph& c = graph.compiled();
    std::string sig = planSignature(graph);
    size_t n = graph.resourceCount();
    if (sig == m_signature && m_physical.size() == n) return;

    // The previous frame may still use the old transients.
    vkDeviceWaitIdle(m_device.handle());
    m_physical.clear();
    m_heap.reset();
    m_physical.resize(n);
    for (auto& p : m_physical) {
        p = std::make_unique<Physical>();
        p->device = m_device.handle();
    }

    uint32_t typeBits = ~0u;
    for (const Allocation& a : c.allocations) {
        if (graph.resourceType(a.resource) == ResourceType::Image) {
            auto req = gpu::Image::requirements(
                m_device, imageCreate(graph.imageDesc(a.resource), c.imageUsage[a.resource]));
            typeBits &= req.memoryTypeBits;
        } else {
            VkBufferCreateInfo ci =
                bufferInfo(graph.bufferDesc(a.resource).size, c.bufferUsage[a.resource]);
            VkDeviceBufferMemoryRequirements info{
                VK_STRUCTURE_TYPE_DEVICE_BUFFER_MEMORY_REQUIREMENTS};
            info.pCreateInfo = &ci;
            VkMemoryRequirements2 req{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
            vkGetDeviceBufferMemoryRequirements(m_device.handle(), &info, &req);
            typeBits &= req.memoryRequirements.memoryTypeBits;
        }
    }
    if (!c.allocations.empty()) {
        if (typeBits == 0)
            throw gpu::GpuError("the graph's transient resources share no memory type");
        m_heap = std::make_unique<gpu::Heap>(m_device, std::max<VkDeviceSize>(c.heapSize, 256),
                                             typeBits);
    }
    for (const Allocation& a : c.allocations) {
        Physical& p = *m_physical[a.resource];
        if (graph.resourceType(a.resource) == ResourceType::Image) {
            gpu::ImageCreate ci =
                imageCreate(graph.imageDesc(a.resource), c.imageUsage[a.resource]);
            ci.name = "the frame's image '" + graph.resourceName(a.resource) + "'";
            p.image = gpu::Image(m_device, ci, *m_heap, a.offset);
            p.vkImage = p.image.handle();
            p.vkView = p.image.view();
        } else {
            VkBufferCreateInfo ci =
                bufferInfo(graph.bufferDesc(a.resource).size, c.bufferUsage[a.resource]);
            SL_VK_CHECK(vkCreateBuffer(m_device.handle(), &ci, nullptr, &p.ownedBuffer));
            SL_VK_CHECK(
                vkBindBufferMemory(m_device.handle(), p.ownedBuffer, m_heap->memory(), a.offset));
            p.vkBuffer = p.ownedBuffer;
        }
    }
    m_signature = sig;
    m_heapSize = c.heapSize;
    m_savedBytes = c.savedBytes();
}

void GraphExecutor::record(RenderGraph& graph, VkCommandBuffer cmd) {
    // First compile with estimated sizes to learn each resource's usage flags, then again with
    // the device's real sizes and alignments for those flags.
    graph.compile();
    const CompiledGraph& first = graph.compiled();
    std::vector<VkImageUsageFlags> imageUsage = first.imageUsage;
    std::vector<VkBufferUsageFlags> bufferUsage = first.bufferUsage;
    checkTransients(m_device.allocationLimits(), graph, first);
    graph.compile([&](uint32_t r) -> MemoryRequirement {
        VkMemoryRequirements req;
        if (graph.resourceType(r) == ResourceType::Image) {
            req =
                gpu::Image::requirements(m_device, imageCreate(graph.imageDesc(r), imageUsage[r]));
        } else {
            VkBufferCreateInfo ci = bufferInfo(graph.bufferDesc(r).size, bufferUsage[r]);
            VkDeviceBufferMemoryRequirements info{
                VK_STRUCTURE_TYPE_DEVICE_BUFFER_MEMORY_REQUIREMENTS};
            info.pCreateInfo = &ci;
            VkMemoryRequirements2 req2{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
            vkGetDeviceBufferMemoryRequirements(m_device.handle(), &info, &req2);
            req = req2.memoryRequirements;
        }
        return {req.size, req.alignment};
    });
    const CompiledGraph& c = graph.compiled();

    // Physical objects of imported resources change every frame; bind them after allocation.
    allocate(graph);
    for (uint32_t r = 0; r < graph.resourceCount(); ++r) {
        if (!graph.isImported(r)) continue;
        Physical& p = *m_physical[r];
        if (graph.resourceType(r) == ResourceType::Image) {
            p.vkImage = graph.importedImage(r).image;
            p.vkView = graph.importedImage(r).view;
        } else {
            p.vkBuffer = graph.importedBuffer(r).buffer;
        }
    }
    m_graph = &graph;

    // Aliased memory: a transient's first barrier comes from UNDEFINED with no source access,
    // which would not wait for the previous tenant of the same bytes. Make every first use of a
    // transient wait for all earlier work instead.
    std::vector<bool> seen(graph.resourceCount(), false);
    // The graph names the geometry stage for every graphics-pass shader access; a device
    // without geometry shaders must not see that bit.
    VkPipelineStageFlags stageMask = ~VkPipelineStageFlags(0);
    if (!m_device.features().geometryShader)
        stageMask &= ~VkPipelineStageFlags(VK_PIPELINE_STAGE_GEOMETRY_SHADER_BIT);
    auto recordBarriers = [&](const std::vector<Barrier>& barriers) {
        std::vector<VkImageMemoryBarrier> images;
        std::vector<VkBufferMemoryBarrier> buffers;
        VkPipelineStageFlags src = 0, dst = 0;
        for (const Barrier& b : barriers) {
            VkPipelineStageFlags bSrc = b.srcStage;
            if (!bSrc) bSrc = VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT;
            VkAccessFlags bSrcAccess = b.srcAccess;
            if (!graph.isImported(b.resource) && !seen[b.resource]) {
                bSrc = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
                bSrcAccess = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
            }
            seen[b.resource] = true;
            src |= bSrc;
            dst |= b.dstStage ? b.dstStage
                              : VkPipelineStageFlags(VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
            if (b.type == ResourceType::Image) {
                VkImageMemoryBarrier ib{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
                ib.srcAccessMask = bSrcAccess;
                ib.dstAccessMask = b.dstAccess;
                ib.oldLayout = b.oldLayout;
                ib.newLayout = b.newLayout;
                ib.srcQueueFamilyIndex = ib.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
                ib.image = image(b.resource);
                const ImageDesc& d = graph.imageDesc(b.resource);
                ib.subresourceRange = {aspectOf(d.format), 0, 1, 0, d.layers};
                images.push_back(ib);
            } else {
                VkBufferMemoryBarrier bb{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
                bb.srcAccessMask = bSrcAccess;
                bb.dstAccessMask = b.dstAccess;
                bb.srcQueueFamilyIndex = bb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
                bb.buffer = buffer(b.resource);
                bb.size = VK_WHOLE_SIZE;
                buffers.push_back(bb);
            }
        }
        if (images.empty() && buffers.empty()) return;
        src &= stageMask;
        dst &= stageMask;
        if (!src) src = VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT;
        if (!dst) dst = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT;
        vkCmdPipelineBarrier(cmd, src, dst, 0, 0, nullptr, static_cast<uint32_t>(buffers.size()),
                             buffers.data(), static_cast<uint32_t>(images.size()), images.data());
    };

    // Passes that first use a transient whose bytes an earlier transient used: before them, all
    // earlier work must finish writing (the graph's barriers only order uses of one resource).
    std::vector<bool> aliasStart(c.passes.size(), false);
    for (const Allocation& a : c.allocations) {
        for (const Allocation& b : c.allocations) {
            bool overlap = a.offset < b.offset + b.size && b.offset < a.offset + a.size;
            if (&a != &b && overlap && b.lastPass < a.firstPass) aliasStart[a.firstPass] = true;
        }
    }

    m_timestamps->reset(cmd);
    Context ctx(graph, *this, cmd);
    for (size_t i = 0; i < c.passes.size(); ++i) {
        const CompiledPass& cp = c.passes[i];
        if (aliasStart[i]) {
            VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
            mb.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT | VK_ACCESS_MEMORY_READ_BIT;
            mb.dstAccessMask = VK_ACCESS_MEMORY_WRITE_BIT | VK_ACCESS_MEMORY_READ_BIT;
            vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                                 VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 1, &mb, 0, nullptr, 0,
                                 nullptr);
        }
        recordBarriers(cp.barriers);
        uint32_t region = m_timestamps->begin(cmd, graph.passName(cp.pass));
        graph.executePass(cp.pass, ctx);
        m_timestamps->end(cmd, region);
    }
    recordBarriers(c.finalBarriers);
}

std::vector<PassTiming> GraphExecutor::timings() const {
    std::vector<PassTiming> out;
    for (const auto& r : m_timestamps->results()) out.push_back({r.label, r.ms});
    return out;
}

VkImage GraphExecutor::image(uint32_t resource) const {
    return resource < m_physical.size() ? m_physical[resource]->vkImage : VK_NULL_HANDLE;
}
VkImageView GraphExecutor::imageView(uint32_t resource) const {
    return resource < m_physical.size() ? m_physical[resource]->vkView : VK_NULL_HANDLE;
}
VkImageView GraphExecutor::imageLayerView(uint32_t resource, uint32_t layer) const {
    // Transient images only: imported ones come with one view.
    if (resource >= m_physical.size() || !m_physical[resource]->image.handle())
        return layer == 0 ? imageView(resource) : VK_NULL_HANDLE;
    return m_physical[resource]->image.layerView(layer);
}
VkBuffer GraphExecutor::buffer(uint32_t resource) const {
    return resource < m_physical.size() ? m_physical[resource]->vkBuffer : VK_NULL_HANDLE;
}

}  // namespace shadowlab::graph
