#pragma once
// The Vulkan instance, physical-device choice, logical device and its one queue.
// A discrete GPU is preferred; lavapipe (CPU) is the fallback; DeviceOptions::deviceName picks
// a device by case-insensitive substring of its name.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include <vulkan/vulkan.h>

#include "framework/gpu/allocation_check.h"

namespace shadowlab::gpu {

struct DeviceOptions {
    bool validation = false;  // Khronos validation layer + debug messenger
    std::string deviceName;   // empty: best available
    // For presentation (the viewer): instance extensions the window system needs (from
    // glfwGetRequiredInstanceExtensions); non-empty also enables VK_KHR_swapchain.
    std::vector<std::string> instanceExtensions;
};

// What callers may rely on; techniques choose code paths from these.
struct Features {
    bool conservativeRasterization = false;  // VK_EXT_conservative_rasterization enabled
    float maxExtraPrimitiveOverestimation = 0.0f;
    bool geometryShader = false;
    bool depthClamp = false;
    bool clipDistance = false;               // gl_ClipDistance (the VSM cuts casters to their page)
    bool multiDrawIndirect = false;          // one vkCmdDrawIndexedIndirect for many draws
    bool drawIndirectFirstInstance = false;  // indirect draws may start at an instance != 0
    bool storageImageExtendedFormats = false;  // r16f storage images (visibility writes)
    bool fragmentStoresAndAtomics = false;
    bool vertexPipelineStoresAndAtomics = false;  // geometry-stage atomics (izb.work)
    bool shaderInt64 = false;
    bool bufferInt64Atomics = false;
    bool multiViewport = false;
    bool pipelineStatistics = false;
    bool timestamps = false;
    float timestampPeriodNs = 1.0f;
    uint32_t timestampValidBits = 0;
    uint32_t maxImageDimension2D = 0;
    uint32_t maxImageArrayLayers = 0;
    VkDeviceSize maxStorageBufferRange = 0;
    uint32_t maxComputeWorkGroupCount[3] = {0, 0, 0};
    // The device's subgroup (a SIMT warp or SIMD batch) and whether fragment shaders have
    // ballot and arithmetic subgroup operations (izb.work's warp model at the device's width).
    uint32_t subgroupSize = 0;
    bool fragmentSubgroupOps = false;
};

struct DeviceInfo {
    std::string name;    // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string driver;  // driver name + info, e.g. "llvmpipe Mesa 22.3.6 (LLVM 15.0.6)"
    std::string type;    // "discrete", "integrated", "cpu", ...
    uint32_t apiVersion = 0;
};

class Device {
  public:
    explicit Device(const DeviceOptions& options = {});
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    // Names of every physical device, for `--device` error messages and listings.
    static std::vector<std::string> listDevices();

    VkInstance instance() const { return m_instance; }
    VkPhysicalDevice physical() const { return m_physical; }
    VkDevice handle() const { return m_device; }
    VkQueue queue() const { return m_queue; }
    uint32_t queueFamily() const { return m_queueFamily; }
    VkCommandPool commandPool() const { return m_pool; }
    const Features& features() const { return m_features; }
    const DeviceInfo& info() const { return m_info; }
    const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return m_memory; }
    // What every buffer and image is checked against before it is created (checkBuffer,
    // checkImage); resources.cpp and the graph executor check each one.
    const AllocationLimits& allocationLimits() const { return m_limits; }

    // Index of a memory type allowed by typeBits with all of `required`; throws if none.
    uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const;
    // Every submission and fence wait goes through these. With the environment variable
    // SHADOWLAB_FAULT_DEVICE_LOST_AFTER=N the N-th submission and everything after it report
    // VK_ERROR_DEVICE_LOST, as a lost device does (for the tests of what survives one).
    VkResult submit(const VkSubmitInfo& info, VkFence fence);
    VkResult waitForFences(uint32_t count, const VkFence* fences);
    // Every device allocation goes through these, which keep the bytes allocated per heap.
    // Before vkAllocateMemory, a request larger than the heap has left (its size minus what
    // this device already holds there) or than the device's largest allocation throws
    // GpuError with the numbers, so a refusal never reaches the driver. `what` starts the
    // sentence (subject and verb: "the frame's transient resources need").
    VkDeviceMemory allocateMemory(VkDeviceSize bytes, uint32_t typeBits,
                                  VkMemoryPropertyFlags required, const std::string& what);
    void freeMemory(VkDeviceMemory memory);
    VkDeviceSize allocatedBytes(uint32_t heap) const;

    // Validation messages of severity error seen so far (0 when validation is off).
    uint32_t validationErrors() const { return m_validationErrors.load(); }
    std::vector<std::string> validationMessages() const;
    void clearValidationMessages();

    // Records with `record`, submits, waits. For uploads, readbacks and tests.
    template <typename F>
    void oneShot(F&& record) {
        VkCommandBuffer cmd = beginOneShot();
        record(cmd);
        endOneShot(cmd);
    }
    VkCommandBuffer beginOneShot();
    void endOneShot(VkCommandBuffer cmd);  // submits, waits on a fence, frees

    // Push-descriptor entry point (VK_KHR_push_descriptor), loaded once.
    PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;

  private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(
        VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
    void createInstance(const DeviceOptions& options);
    void pickPhysical(const DeviceOptions& options);
    void createDevice(bool presentation);

    VkInstance m_instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT m_messenger = VK_NULL_HANDLE;
    VkPhysicalDevice m_physical = VK_NULL_HANDLE;
    VkDevice m_device = VK_NULL_HANDLE;
    VkQueue m_queue = VK_NULL_HANDLE;
    uint32_t m_queueFamily = 0;
    VkCommandPool m_pool = VK_NULL_HANDLE;
    Features m_features;
    DeviceInfo m_info;
    VkPhysicalDeviceMemoryProperties m_memory{};
    VkDeviceSize m_maxAllocation = 0;  // maxMemoryAllocationSize (0: not reported)
    AllocationLimits m_limits;
    uint64_t m_loseAfter = 0, m_submissions = 0;  // fault injection (submit())
    mutable std::mutex m_allocMutex;
    std::vector<VkDeviceSize> m_heapUsed;  // per heap
    std::unordered_map<VkDeviceMemory, std::pair<uint32_t, VkDeviceSize>> m_allocations;
    bool m_lost = false;
    std::atomic<uint32_t> m_validationErrors{0};
    mutable std::mutex m_messageMutex;
    std::vector<std::string> m_messages;
};

}  // namespace shadowlab::gpu
