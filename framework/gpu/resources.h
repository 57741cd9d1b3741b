#pragma once
// Buffers and images with their memory (one allocation each, or bound into a shared Heap for
// the render graph's aliased transients), uploads and readbacks.

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "framework/gpu/formats.h"

namespace shadowlab::gpu {

class Device;

enum class MemoryUse {
    DeviceLocal,  // GPU-only data
    Upload,       // host-visible, written by the CPU
    Readback,     // host-visible (cached where possible), read by the CPU
};

// A block of device memory that several resources are bound into at offsets.
class Heap {
  public:
    Heap() = default;
    Heap(Device& device, VkDeviceSize size, uint32_t memoryTypeBits);
    ~Heap();
    Heap(Heap&& other) noexcept { *this = std::move(other); }
    Heap& operator=(Heap&& other) noexcept;
    VkDeviceMemory memory() const { return m_memory; }
    VkDeviceSize size() const { return m_size; }

  private:
    Device* m_device = nullptr;
    VkDeviceMemory m_memory = VK_NULL_HANDLE;
    VkDeviceSize m_size = 0;
};

class Buffer {
  public:
    Buffer() = default;
    // `what` names it in the sentence that refuses a size the device cannot hold (checkBuffer,
    // before any Vulkan call): "the G-buffer position readback".
    Buffer(Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
           MemoryUse use = MemoryUse::DeviceLocal, std::string_view what = "a buffer");
    ~Buffer();
    Buffer(Buffer&& other) noexcept { *this = std::move(other); }
    Buffer& operator=(Buffer&& other) noexcept;

    VkBuffer handle() const { return m_buffer; }
    VkDeviceSize size() const { return m_size; }
    VkBufferUsageFlags usage() const { return m_usage; }
    void* mapped() const { return m_mapped; }  // null unless host-visible

    // Host-visible buffers copy directly; others go through a staging buffer and a one-shot.
    void upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
    void download(void* data, VkDeviceSize bytes, VkDeviceSize offset = 0) const;
    template <typename T>
    std::vector<T> read() const {
        std::vector<T> out(m_size / sizeof(T));
        download(out.data(), out.size() * sizeof(T));
        return out;
    }

  private:
    void destroy();
    Device* m_device = nullptr;
    VkBuffer m_buffer = VK_NULL_HANDLE;
    VkDeviceMemory m_memory = VK_NULL_HANDLE;
    VkDeviceSize m_size = 0;
    VkBufferUsageFlags m_usage = 0;
    void* m_mapped = nullptr;
};

struct ImageCreate {
    uint32_t width = 1;
    uint32_t height = 1;
    uint32_t layers = 1;
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkImageUsageFlags usage = 0;
    bool array = false;  // an array view even with one layer (graph::ImageDesc::array)
    // Names it in the sentence that refuses a size the device cannot hold (checkImage, before
    // any Vulkan call); empty: "an image".
    std::string name;
};

class Image {
  public:
    Image() = default;
    // Own memory.
    Image(Device& device, const ImageCreate& desc);
    // Bound into `heap` at `offset` (render-graph transients); the heap outlives the image.
    Image(Device& device, const ImageCreate& desc, const Heap& heap, VkDeviceSize offset);
    ~Image();
    Image(Image&& other) noexcept { *this = std::move(other); }
    Image& operator=(Image&& other) noexcept;

    // Size and alignment an image of this description needs (to plan a heap).
    static VkMemoryRequirements requirements(Device& device, const ImageCreate& desc);

    VkImage handle() const { return m_image; }
    VkImageView view() const { return m_view; }
    // A 2D view of one layer of an array image (render targets: one cascade per layer); for a
    // single-layer image, view(). Null for images without views.
    VkImageView layerView(uint32_t layer) const {
        return !m_layerViews.empty()
                   ? (layer < m_layerViews.size() ? m_layerViews[layer] : VK_NULL_HANDLE)
                   : (layer == 0 ? m_view : VK_NULL_HANDLE);
    }
    const ImageCreate& desc() const { return m_desc; }
    VkImageAspectFlags aspect() const;

  private:
    void create(Device& device, const ImageCreate& desc);
    void createView();
    void destroy();
    Device* m_device = nullptr;
    VkImage m_image = VK_NULL_HANDLE;
    VkImageView m_view = VK_NULL_HANDLE;
    std::vector<VkImageView> m_layerViews;     // layers > 1 or array only
    VkDeviceMemory m_memory = VK_NULL_HANDLE;  // null when bound into a Heap
    ImageCreate m_desc;
};

// Copies one layer of an image (in `layout`, left there afterwards) to host memory, tightly
// packed rows. The image must have been created with TRANSFER_SRC usage.
std::vector<uint8_t> readImage(Device& device, const Image& image, VkImageLayout layout,
                               uint32_t layer = 0);

}  // namespace shadowlab::gpu
