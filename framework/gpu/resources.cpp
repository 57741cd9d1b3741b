#include "framework/gpu/resources.h"

#include <string>
#include <utility>

#include "framework/gpu/device.h"
#include "framework/gpu/vk_check.h"

namespace shadowlab::gpu {

namespace {

VkMemoryPropertyFlags propertiesFor(MemoryUse use) {
    switch (use) {
        case MemoryUse::DeviceLocal:
            return VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        case MemoryUse::Upload:
            return VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        case MemoryUse::Readback:
            return VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    }
    return 0;
}

VkDeviceMemory allocate(Device& device, const VkMemoryRequirements& req,
                        VkMemoryPropertyFlags props, const char* what = "a buffer or image needs") {
    return device.allocateMemory(req.size, req.memoryTypeBits, props, what);
}

}  // namespace

// ---- Heap -------------------------------------------------------------------------------------

Heap::Heap(Device& device, VkDeviceSize size, uint32_t memoryTypeBits)
    : m_device(&device), m_size(size) {
    VkMemoryRequirements req{size, 1, memoryTypeBits};
    m_memory = allocate(device, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                        "the frame's transient resources need");
}

Heap::~Heap() {
    if (m_memory) m_device->freeMemory(m_memory);
}

Heap& Heap::operator=(Heap&& other) noexcept {
    if (this != &other) {
        if (m_memory) m_device->freeMemory(m_memory);
        m_device = std::exchange(other.m_device, nullptr);
        m_memory = std::exchange(other.m_memory, VK_NULL_HANDLE);
        m_size = std::exchange(other.m_size, 0);
    }
    return *this;
}

// ---- Buffer -----------------------------------------------------------------------------------

Buffer::Buffer(Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
               std::string_view what)
    : m_device(&device), m_size(size), m_usage(usage) {
    checkBuffer(device.allocationLimits(), what, size, use != MemoryUse::DeviceLocal);
    VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    ci.size = size;
    // Transfer both ways so any buffer can be filled, cleared and read back.
    ci.usage = usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    SL_VK_CHECK(vkCreateBuffer(device.handle(), &ci, nullptr, &m_buffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device.handle(), m_buffer, &req);
    VkMemoryPropertyFlags props = propertiesFor(use);
    try {
        m_memory = allocate(device, req, props);
    } catch (...) {
        vkDestroyBuffer(device.handle(), m_buffer, nullptr);
        throw;
    }
    SL_VK_CHECK(vkBindBufferMemory(device.handle(), m_buffer, m_memory, 0));
    uint32_t type = device.memoryType(req.memoryTypeBits, props);
    if (device.memoryProperties().memoryTypes[type].propertyFlags &
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        SL_VK_CHECK(vkMapMemory(device.handle(), m_memory, 0, VK_WHOLE_SIZE, 0, &m_mapped));
    }
}

Buffer::~Buffer() {
    destroy();
}

void Buffer::destroy() {
    if (!m_device) return;
    if (m_mapped) vkUnmapMemory(m_device->handle(), m_memory);
    if (m_buffer) vkDestroyBuffer(m_device->handle(), m_buffer, nullptr);
    if (m_memory) m_device->freeMemory(m_memory);
    m_buffer = VK_NULL_HANDLE;
    m_memory = VK_NULL_HANDLE;
    m_mapped = nullptr;
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        destroy();
        m_device = std::exchange(other.m_device, nullptr);
        m_buffer = std::exchange(other.m_buffer, VK_NULL_HANDLE);
        m_memory = std::exchange(other.m_memory, VK_NULL_HANDLE);
        m_size = std::exchange(other.m_size, 0);
        m_usage = std::exchange(other.m_usage, 0);
        m_mapped = std::exchange(other.m_mapped, nullptr);
    }
    return *this;
}

void Buffer::upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
    if (offset + bytes > m_size) throw GpuError("buffer upload past the end of the buffer");
    if (bytes == 0) return;
    if (m_mapped) {
        std::memcpy(static_cast<uint8_t*>(m_mapped) + offset, data, bytes);
        return;
    }
    Buffer staging(*m_device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload,
                   "the staging buffer of an upload");
    std::memcpy(staging.mapped(), data, bytes);
    m_device->oneShot([&](VkCommandBuffer cmd) {
        VkBufferCopy copy{0, offset, bytes};
        vkCmdCopyBuffer(cmd, staging.handle(), m_buffer, 1, &copy);
    });
}

void Buffer::download(void* data, VkDeviceSize bytes, VkDeviceSize offset) const {
    if (offset + bytes > m_size) throw GpuError("buffer download past the end of the buffer");
    if (bytes == 0) return;
    if (m_mapped) {
        std::memcpy(data, static_cast<const uint8_t*>(m_mapped) + offset, bytes);
        return;
    }
    Buffer staging(*m_device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback,
                   "the staging buffer of a download");
    m_device->oneShot([&](VkCommandBuffer cmd) {
        VkBufferCopy copy{offset, 0, bytes};
        vkCmdCopyBuffer(cmd, m_buffer, staging.handle(), 1, &copy);
    });
    std::memcpy(data, staging.mapped(), bytes);
}

// ---- Image ------------------------------------------------------------------------------------

static VkImageCreateInfo imageInfo(const ImageCreate& desc) {
    VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ci.imageType = VK_IMAGE_TYPE_2D;
    ci.format = desc.format;
    ci.extent = {desc.width, desc.height, 1};
    ci.mipLevels = 1;
    ci.arrayLayers = desc.layers;
    ci.samples = VK_SAMPLE_COUNT_1_BIT;
    ci.tiling = VK_IMAGE_TILING_OPTIMAL;
    ci.usage = desc.usage;
    ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    return ci;
}

VkMemoryRequirements Image::requirements(Device& device, const ImageCreate& desc) {
    VkImageCreateInfo ci = imageInfo(desc);
    VkDeviceImageMemoryRequirements info{VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS};
    info.pCreateInfo = &ci;
    VkMemoryRequirements2 req{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
    vkGetDeviceImageMemoryRequirements(device.handle(), &info, &req);  // maintenance4
    return req.memoryRequirements;
}

void Image::create(Device& device, const ImageCreate& desc) {
    checkImage(device.allocationLimits(), desc.name.empty() ? "an image" : desc.name, desc.width,
               desc.height, desc.layers, desc.format);
    m_device = &device;
    m_desc = desc;
    VkImageCreateInfo ci = imageInfo(desc);
    SL_VK_CHECK(vkCreateImage(device.handle(), &ci, nullptr, &m_image));
}

Image::Image(Device& device, const ImageCreate& desc) {
    create(device, desc);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device.handle(), m_image, &req);
    m_memory = allocate(device, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    SL_VK_CHECK(vkBindImageMemory(device.handle(), m_image, m_memory, 0));
    createView();
}

Image::Image(Device& device, const ImageCreate& desc, const Heap& heap, VkDeviceSize offset) {
    create(device, desc);
    SL_VK_CHECK(vkBindImageMemory(device.handle(), m_image, heap.memory(), offset));
    createView();
}

VkImageAspectFlags Image::aspect() const {
    return isDepthFormat(m_desc.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

void Image::createView() {
    // Transfer-only images (staging, readback targets) cannot have views.
    constexpr VkImageUsageFlags kViewUsage =
        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
        VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
    if (!(m_desc.usage & kViewUsage)) return;
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = m_image;
    vi.viewType =
        m_desc.layers > 1 || m_desc.array ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    vi.format = m_desc.format;
    vi.subresourceRange = {aspect(), 0, 1, 0, m_desc.layers};
    SL_VK_CHECK(vkCreateImageView(m_device->handle(), &vi, nullptr, &m_view));
    if (m_desc.layers <= 1 && !m_desc.array) return;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    m_layerViews.resize(m_desc.layers, VK_NULL_HANDLE);
    for (uint32_t l = 0; l < m_desc.layers; ++l) {
        vi.subresourceRange = {aspect(), 0, 1, l, 1};
        SL_VK_CHECK(vkCreateImageView(m_device->handle(), &vi, nullptr, &m_layerViews[l]));
    }
}

Image::~Image() {
    destroy();
}

void Image::destroy() {
    if (!m_device) return;
    if (m_view) vkDestroyImageView(m_device->handle(), m_view, nullptr);
    for (VkImageView v : m_layerViews) vkDestroyImageView(m_device->handle(), v, nullptr);
    m_layerViews.clear();
    if (m_image) vkDestroyImage(m_device->handle(), m_image, nullptr);
    if (m_memory) m_device->freeMemory(m_memory);
    m_view = VK_NULL_HANDLE;
    m_image = VK_NULL_HANDLE;
    m_memory = VK_NULL_HANDLE;
}

Image& Image::operator=(Image&& other) noexcept {
    if (this != &other) {
        destroy();
        m_device = std::exchange(other.m_device, nullptr);
        m_image = std::exchange(other.m_image, VK_NULL_HANDLE);
        m_view = std::exchange(other.m_view, VK_NULL_HANDLE);
        m_layerViews = std::move(other.m_layerViews);
        other.m_layerViews.clear();
        m_memory = std::exchange(other.m_memory, VK_NULL_HANDLE);
        m_desc = other.m_desc;
    }
    return *this;
}

std::vector<uint8_t> readImage(Device& device, const Image& image, VkImageLayout layout,
                               uint32_t layer) {
    const ImageCreate& d = image.desc();
    uint32_t texel = bytesPerTexel(d.format);
    if (texel == 0)
        throw GpuError("cannot read back an image of format " + std::to_string(d.format));
    VkDeviceSize bytes = VkDeviceSize(d.width) * d.height * texel;
    Buffer staging(device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback,
                   d.name.empty() ? "an image readback" : "the readback of " + d.name);
    device.oneShot([&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier toSrc{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
        toSrc.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
        toSrc.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
        toSrc.oldLayout = layout;
        toSrc.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        toSrc.srcQueueFamilyIndex = toSrc.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toSrc.image = image.handle();
        toSrc.subresourceRange = {image.aspect(), 0, 1, layer, 1};
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                             VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &toSrc);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {image.aspect(), 0, layer, 1};
        copy.imageExtent = {d.width, d.height, 1};
        vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               staging.handle(), 1, &copy);
        VkImageMemoryBarrier back = toSrc;
        back.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
        back.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
        back.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        back.newLayout = layout == VK_IMAGE_LAYOUT_UNDEFINED ? VK_IMAGE_LAYOUT_GENERAL : layout;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0, nullptr, 1,
                             &back);
        VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                             &host, 0, nullptr, 0, nullptr);
    });
    std::vector<uint8_t> out(bytes);
    std::memcpy(out.data(), staging.mapped(), bytes);
    return out;
}

}  // namespace shadowlab::gpu
