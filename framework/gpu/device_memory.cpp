// gpu::Device's memory: the allocation of every buffer, image and heap, counted per memory heap
// so that a request is checked against what is left before the driver sees it.
#include <algorithm>
#include <mutex>

#include "framework/gpu/device.h"
#include "framework/gpu/vk_check.h"

namespace shadowlab::gpu {

VkDeviceMemory Device::allocateMemory(VkDeviceSize bytes, uint32_t typeBits,
                                      VkMemoryPropertyFlags required, const std::string& what) {
    const uint32_t type = memoryType(typeBits, required);
    const uint32_t heapIndex = m_memory.memoryTypes[type].heapIndex;
    const VkDeviceSize heap = m_memory.memoryHeaps[heapIndex].size;
    std::lock_guard<std::mutex> lock(m_allocMutex);
    if (m_heapUsed.size() < m_memory.memoryHeapCount)
        m_heapUsed.resize(m_memory.memoryHeapCount, 0);
    const VkDeviceSize left = heap > m_heapUsed[heapIndex] ? heap - m_heapUsed[heapIndex] : 0;
    const VkDeviceSize available = std::min(left, m_maxAllocation ? m_maxAllocation : left);
    auto mib = [](VkDeviceSize b) { return std::to_string((b + (1u << 20) - 1) >> 20); };
    if (bytes > available) {
        throw GpuError(what + " " + mib(bytes) +
                       " MiB of device memory in one allocation; device '" + m_info.name +
                       "' has " + mib(available) + " MiB for it (heap " + mib(heap) + " MiB, " +
                       mib(m_heapUsed[heapIndex]) + " MiB in use, largest allocation " +
                       mib(m_maxAllocation) + " MiB)");
    }
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = bytes;
    ai.memoryTypeIndex = type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    const VkResult r = vkAllocateMemory(m_device, &ai, nullptr, &memory);
    if (r != VK_SUCCESS) {
        throw GpuError(what + " " + mib(bytes) + " MiB of device memory, and device '" +
                           m_info.name + "' could not allocate it (" + resultString(r) + ")",
                       r);
    }
    m_heapUsed[heapIndex] += bytes;
    m_allocations[memory] = {heapIndex, bytes};
    return memory;
}

void Device::freeMemory(VkDeviceMemory memory) {
    if (!memory) return;
    {
        std::lock_guard<std::mutex> lock(m_allocMutex);
        auto it = m_allocations.find(memory);
        if (it != m_allocations.end()) {
            m_heapUsed[it->second.first] -= it->second.second;
            m_allocations.erase(it);
        }
    }
    vkFreeMemory(m_device, memory, nullptr);
}

VkDeviceSize Device::allocatedBytes(uint32_t heap) const {
    std::lock_guard<std::mutex> lock(m_allocMutex);
    return heap < m_heapUsed.size() ? m_heapUsed[heap] : 0;
}

uint32_t Device::memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const {
    for (uint32_t i = 0; i < m_memory.memoryTypeCount; ++i) {
        if ((typeBits & (1u << i)) &&
            (m_memory.memoryTypes[i].propertyFlags & required) == required)
            return i;
    }
    throw GpuError("no Vulkan memory type has the required properties");
}

}  // namespace shadowlab::gpu
