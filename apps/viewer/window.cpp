#include "apps/viewer/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "framework/gpu/vk_check.h"

namespace shadowlab::viewer {

Window::Window(int width, int height) {
    glfwSetErrorCallback([](int, const char* text) { std::fprintf(stderr, "glfw: %s\n", text); });
    if (!glfwInit())
        throw std::runtime_error("cannot open a window: no display (run it under xvfb-run)");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    m_handle = glfwCreateWindow(width, height, "shadowlab viewer", nullptr, nullptr);
    if (!m_handle) {
        glfwTerminate();
        throw std::runtime_error("cannot create the viewer's window");
    }
}

Window::~Window() {
    glfwDestroyWindow(m_handle);
    glfwTerminate();
}

std::vector<std::string> surfaceExtensions() {
    uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    if (!names) throw std::runtime_error("this display cannot show Vulkan images (no surface)");
    return std::vector<std::string>(names, names + n);
}

Surface::Surface(const gpu::Device& device, const Window& window) : m_instance(device.instance()) {
    SL_VK_CHECK(glfwCreateWindowSurface(m_instance, window.handle(), nullptr, &m_surface));
}

Surface::~Surface() {
    vkDestroySurfaceKHR(m_instance, m_surface, nullptr);
}

Gui::Gui(gpu::Device& device, const Window& window, const Swapchain& swapchain) : m_device(device) {
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    pi.maxSets = 16;
    pi.poolSizeCount = 1;
    pi.pPoolSizes = &size;
    SL_VK_CHECK(vkCreateDescriptorPool(device.handle(), &pi, nullptr, &m_pool));
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout lives in --config files, not imgui.ini
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = device.instance();
    info.PhysicalDevice = device.physical();
    info.Device = device.handle();
    info.QueueFamily = device.queueFamily();
    info.Queue = device.queue();
    info.DescriptorPool = m_pool;
    info.MinImageCount = std::max(2u, swapchain.imageCount());
    info.ImageCount = std::max(2u, swapchain.imageCount());
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    ImGui_ImplVulkan_Init(&info, swapchain.renderPass());
    device.oneShot([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Gui::~Gui() {
    vkDeviceWaitIdle(m_device.handle());
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    vkDestroyDescriptorPool(m_device.handle(), m_pool, nullptr);
}

}  // namespace shadowlab::viewer
