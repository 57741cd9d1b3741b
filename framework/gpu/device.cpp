#include "framework/gpu/device.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "framework/gpu/vk_check.h"

namespace shadowlab::gpu {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
        return std::strcmp(l.layerName, name) == 0;
    });
}

std::vector<VkExtensionProperties> deviceExtensions(VkPhysicalDevice physical) {
    uint32_t count = 0;
    vkEnumerateDeviceExtensionProperties(physical, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> exts(count);
    vkEnumerateDeviceExtensionProperties(physical, nullptr, &count, exts.data());
    return exts;
}

bool hasExtension(const std::vector<VkExtensionProperties>& exts, const char* name) {
    return std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, name) == 0;
    });
}

const char* typeName(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return "discrete";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return "integrated";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return "virtual";
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return "cpu";
        default:
            return "other";
    }
}

// Higher is better: the framework exists to measure GPUs, lavapipe is the fallback.
int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return 4;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return 3;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return 1;
        default:
            return 0;
    }
}

VkInstance createBareInstance() {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ci.pApplicationInfo = &app;
    VkInstance instance = VK_NULL_HANDLE;
    SL_VK_CHECK(vkCreateInstance(&ci, nullptr, &instance));
    return instance;
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
    uint32_t count = 0;
    SL_VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    SL_VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    return devices;
}

}  // namespace

std::vector<std::string> Device::listDevices() {
    VkInstance instance = createBareInstance();
    std::vector<std::string> names;
    for (VkPhysicalDevice p : physicalDevices(instance)) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(p, &props);
        names.emplace_back(props.deviceName);
    }
    vkDestroyInstance(instance, nullptr);
    return names;
}

Device::Device(const DeviceOptions& options) {
    createInstance(options);
    pickPhysical(options);
    createDevice(!options.instanceExtensions.empty());
}

Device::~Device() {
    if (m_device) {
        vkDeviceWaitIdle(m_device);
        vkDestroyCommandPool(m_device, m_pool, nullptr);
        vkDestroyDevice(m_device, nullptr);
    }
    if (m_messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(m_instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(m_instance, m_messenger, nullptr);
    }
    if (m_instance) vkDestroyInstance(m_instance, nullptr);
}

VKAPI_ATTR VkBool32 VKAPI_CALL Device::debugCallback(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<Device*>(user);
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        bool error = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        if (error) self->m_validationErrors++;
        std::string msg = std::string(error ? "validation error: " : "validation warning: ") +
                          (data->pMessage ? data->pMessage : "");
        std::fprintf(stderr, "%s\n", msg.c_str());
        std::lock_guard<std::mutex> lock(self->m_messageMutex);
        self->m_messages.push_back(std::move(msg));
    }
    return VK_FALSE;
}

std::vector<std::string> Device::validationMessages() const {
    std::lock_guard<std::mutex> lock(m_messageMutex);
    return m_messages;
}

void Device::clearValidationMessages() {
    std::lock_guard<std::mutex> lock(m_messageMutex);
    m_messages.clear();
    m_validationErrors = 0;
}

void Device::createInstance(const DeviceOptions& options) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "shadowlab";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    bool validation = options.validation;
    if (validation && !hasLayer(kValidationLayer)) {
        throw GpuError(std::string("validation was requested but ") + kValidationLayer +
                       " is not installed (Debian package vulkan-validationlayers)");
    }
    for (const std::string& e : options.instanceExtensions) extensions.push_back(e.c_str());
    if (validation) {
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }

    VkDebugUtilsMessengerCreateInfoEXT dbg{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    dbg.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    dbg.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                      VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                      VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    dbg.pfnUserCallback = &Device::debugCallback;
    dbg.pUserData = this;

    VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ci.pApplicationInfo = &app;
    ci.enabledLayerCount = static_cast<uint32_t>(layers.size());
    ci.ppEnabledLayerNames = layers.data();
    ci.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    ci.ppEnabledExtensionNames = extensions.data();
    if (validation) ci.pNext = &dbg;  // also catches instance creation/destruction messages
    SL_VK_CHECK(vkCreateInstance(&ci, nullptr, &m_instance));

    if (validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(m_instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) throw GpuError("the validation layer does not provide VK_EXT_debug_utils");
        SL_VK_CHECK(create(m_instance, &dbg, nullptr, &m_messenger));
    }
}

void Device::pickPhysical(const DeviceOptions& options) {
    std::vector<VkPhysicalDevice> devices = physicalDevices(m_instance);
    if (devices.empty()) {
        throw GpuError(
            "no Vulkan device found: install mesa-vulkan-drivers (lavapipe) or a GPU driver");
    }
    std::string wanted = lower(options.deviceName);
    int bestRank = -1;
    std::string names;
    for (VkPhysicalDevice p : devices) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(p, &props);
        names += std::string(names.empty() ? "" : ", ") + "'" + props.deviceName + "'";
        if (props.apiVersion < VK_API_VERSION_1_3) continue;
        if (!wanted.empty() && lower(props.deviceName).find(wanted) == std::string::npos) continue;
        int rank = typeRank(props.deviceType);
        if (rank > bestRank) {
            bestRank = rank;
            m_physical = p;
        }
    }
    if (!m_physical) {
        if (!wanted.empty()) {
            throw GpuError("no Vulkan 1.3 device matches --device '" + options.deviceName +
                           "'; available: " + names);
        }
        throw GpuError("no Vulkan 1.3 device found; available: " + names);
    }
}

void Device::createDevice(bool presentation) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(m_physical, &props);
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceConservativeRasterizationPropertiesEXT conservative{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CONSERVATIVE_RASTERIZATION_PROPERTIES_EXT};
    std::vector<VkExtensionProperties> exts = deviceExtensions(m_physical);
    bool hasConservative = hasExtension(exts, VK_EXT_CONSERVATIVE_RASTERIZATION_EXTENSION_NAME);
    if (!hasExtension(exts, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME)) {
        throw GpuError(std::string("device '") + props.deviceName + "' lacks " +
                       VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
    }
    VkPhysicalDeviceMaintenance3Properties maintenance3{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceMaintenance4Properties maintenance4{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_PROPERTIES};
    VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props2.pNext = &maintenance3;
    maintenance3.pNext = &maintenance4;
    maintenance4.pNext = &driver;
    if (hasConservative) driver.pNext = &conservative;
    vkGetPhysicalDeviceProperties2(m_physical, &props2);
    m_maxAllocation = maintenance3.maxMemoryAllocationSize;
    if (const char* n = std::getenv("SHADOWLAB_FAULT_DEVICE_LOST_AFTER"))
        m_loseAfter = std::strtoull(n, nullptr, 10);

    m_info.name = props.deviceName;
    m_info.driver = std::string(driver.driverName) + " " + driver.driverInfo;
    m_info.type = typeName(props.deviceType);
    m_info.apiVersion = props.apiVersion;

    // Features: request what the framework uses when the device has it.
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    f2.pNext = &f12;
    f12.pNext = &f13;
    vkGetPhysicalDeviceFeatures2(m_physical, &f2);
    if (!f13.dynamicRendering || !f13.synchronization2 || !f13.maintenance4) {
        throw GpuError(std::string("device '") + props.deviceName +
                       "' lacks dynamic rendering, synchronization2 or maintenance4");
    }
    VkPhysicalDeviceFeatures2 want2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    VkPhysicalDeviceVulkan12Features want12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan13Features want13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    want2.pNext = &want12;
    want12.pNext = &want13;
    want2.features.geometryShader = f2.features.geometryShader;
    want2.features.fragmentStoresAndAtomics = f2.features.fragmentStoresAndAtomics;
    want2.features.vertexPipelineStoresAndAtomics = f2.features.vertexPipelineStoresAndAtomics;
    want2.features.shaderInt64 = f2.features.shaderInt64;
    want2.features.multiViewport = f2.features.multiViewport;
    want2.features.pipelineStatisticsQuery = f2.features.pipelineStatisticsQuery;
    want2.features.depthClamp = f2.features.depthClamp;
    want2.features.shaderClipDistance = f2.features.shaderClipDistance;
    want2.features.multiDrawIndirect = f2.features.multiDrawIndirect;
    want2.features.drawIndirectFirstInstance = f2.features.drawIndirectFirstInstance;
    want2.features.depthBiasClamp = f2.features.depthBiasClamp;
    want2.features.samplerAnisotropy = f2.features.samplerAnisotropy;
    want2.features.shaderStorageImageExtendedFormats =
        f2.features.shaderStorageImageExtendedFormats;
    want2.features.shaderStorageImageWriteWithoutFormat =
        f2.features.shaderStorageImageWriteWithoutFormat;
    want12.shaderBufferInt64Atomics = f12.shaderBufferInt64Atomics;
    want12.hostQueryReset = f12.hostQueryReset;
    want12.timelineSemaphore = f12.timelineSemaphore;
    want12.scalarBlockLayout = f12.scalarBlockLayout;
    want12.shaderOutputLayer = f12.shaderOutputLayer;
    want12.shaderOutputViewportIndex = f12.shaderOutputViewportIndex;
    want13.dynamicRendering = VK_TRUE;
    want13.synchronization2 = VK_TRUE;
    want13.maintenance4 = VK_TRUE;  // glslang emits LocalSizeId for compute shaders

    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(m_physical, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(m_physical, &familyCount, families.data());
    bool found = false;
    for (uint32_t i = 0; i < familyCount; ++i) {
        VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & need) == need) {
            m_queueFamily = i;
            found = true;
            break;
        }
    }
    if (!found)
        throw GpuError(std::string("device '") + props.deviceName + "' has no graphics queue");

    std::vector<const char*> enable = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    if (hasConservative) enable.push_back(VK_EXT_CONSERVATIVE_RASTERIZATION_EXTENSION_NAME);
    if (presentation) enable.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

    float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = m_queueFamily;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    dci.pNext = &want2;
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = static_cast<uint32_t>(enable.size());
    dci.ppEnabledExtensionNames = enable.data();
    SL_VK_CHECK(vkCreateDevice(m_physical, &dci, nullptr, &m_device));
    vkGetDeviceQueue(m_device, m_queueFamily, 0, &m_queue);

    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pci.queueFamilyIndex = m_queueFamily;
    SL_VK_CHECK(vkCreateCommandPool(m_device, &pci, nullptr, &m_pool));

    cmdPushDescriptorSet = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(m_device, "vkCmdPushDescriptorSetKHR"));
    vkGetPhysicalDeviceMemoryProperties(m_physical, &m_memory);

    m_features.conservativeRasterization = hasConservative;
    m_features.maxExtraPrimitiveOverestimation =
        hasConservative ? conservative.maxExtraPrimitiveOverestimationSize : 0.0f;
    m_features.geometryShader = f2.features.geometryShader;
    m_features.depthClamp = f2.features.depthClamp;
    m_features.clipDistance = f2.features.shaderClipDistance;
    m_features.multiDrawIndirect = f2.features.multiDrawIndirect;
    m_features.drawIndirectFirstInstance = f2.features.drawIndirectFirstInstance;
    m_features.storageImageExtendedFormats = f2.features.shaderStorageImageExtendedFormats;
    m_features.fragmentStoresAndAtomics = f2.features.fragmentStoresAndAtomics;
    m_features.vertexPipelineStoresAndAtomics = f2.features.vertexPipelineStoresAndAtomics;
    {
        VkPhysicalDeviceSubgroupProperties sub{
            VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
        VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
        p2.pNext = &sub;
        vkGetPhysicalDeviceProperties2(m_physical, &p2);
        constexpr VkSubgroupFeatureFlags kOps = VK_SUBGROUP_FEATURE_BASIC_BIT |
                                                VK_SUBGROUP_FEATURE_BALLOT_BIT |
                                                VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;
        m_features.subgroupSize = sub.subgroupSize;
        m_features.fragmentSubgroupOps = (sub.supportedStages & VK_SHADER_STAGE_FRAGMENT_BIT) &&
                                         (sub.supportedOperations & kOps) == kOps;
    }
    m_features.shaderInt64 = f2.features.shaderInt64;
    m_features.bufferInt64Atomics = f12.shaderBufferInt64Atomics;
    m_features.multiViewport = f2.features.multiViewport;
    m_features.pipelineStatistics = f2.features.pipelineStatisticsQuery;
    m_features.timestamps =
        props.limits.timestampComputeAndGraphics && families[m_queueFamily].timestampValidBits > 0;
    m_features.timestampPeriodNs = props.limits.timestampPeriod;
    m_features.timestampValidBits = families[m_queueFamily].timestampValidBits;
    m_features.maxImageDimension2D = props.limits.maxImageDimension2D;
    m_features.maxImageArrayLayers = props.limits.maxImageArrayLayers;
    m_features.maxStorageBufferRange = props.limits.maxStorageBufferRange;
    for (int i = 0; i < 3; ++i)
        m_features.maxComputeWorkGroupCount[i] = props.limits.maxComputeWorkGroupCount[i];

    m_limits.deviceName = m_info.name;
    m_limits.maxBufferSize = maintenance4.maxBufferSize;
    m_limits.maxMemoryAllocationSize = m_maxAllocation;
    m_limits.maxImageDimension2D = props.limits.maxImageDimension2D;
    m_limits.maxImageArrayLayers = props.limits.maxImageArrayLayers;
    for (uint32_t t = 0; t < m_memory.memoryTypeCount; ++t) {
        const VkMemoryType& type = m_memory.memoryTypes[t];
        const VkDeviceSize heap = m_memory.memoryHeaps[type.heapIndex].size;
        if (type.propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)
            m_limits.deviceLocalHeap = std::max(m_limits.deviceLocalHeap, heap);
        if (type.propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
            m_limits.hostVisibleHeap = std::max(m_limits.hostVisibleHeap, heap);
    }
}

VkResult Device::submit(const VkSubmitInfo& info, VkFence fence) {
    if (m_lost) return VK_ERROR_DEVICE_LOST;
    if (m_loseAfter > 0 && ++m_submissions >= m_loseAfter) {
        m_lost = true;  // injected (SHADOWLAB_FAULT_DEVICE_LOST_AFTER): nothing is submitted
        return VK_ERROR_DEVICE_LOST;
    }
    return vkQueueSubmit(m_queue, 1, &info, fence);
}

VkResult Device::waitForFences(uint32_t count, const VkFence* fences) {
    // A lost device signals nothing: waiting on work it never ran would never end.
    if (m_lost) return VK_ERROR_DEVICE_LOST;
    return vkWaitForFences(m_device, count, fences, VK_TRUE, UINT64_MAX);
}

VkCommandBuffer Device::beginOneShot() {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = m_pool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    SL_VK_CHECK(vkAllocateCommandBuffers(m_device, &ai, &cmd));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    SL_VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
    return cmd;
}

void Device::endOneShot(VkCommandBuffer cmd) {
    SL_VK_CHECK(vkEndCommandBuffer(cmd));
    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    SL_VK_CHECK(vkCreateFence(m_device, &fci, nullptr, &fence));
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    VkResult submit = this->submit(si, fence);
    VkResult wait = submit == VK_SUCCESS ? waitForFences(1, &fence) : submit;
    vkDestroyFence(m_device, fence, nullptr);
    vkFreeCommandBuffers(m_device, m_pool, 1, &cmd);
    SL_VK_CHECK(submit);
    SL_VK_CHECK(wait);
}

}  // namespace shadowlab::gpu
