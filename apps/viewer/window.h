#pragma once
// The viewer's window and what hangs off it: GLFW and the window, its Vulkan surface, and
// ImGui's context with its GLFW and Vulkan backends. Each releases what it made, in reverse
// order of creation, whatever happens; create them in the order declared here.

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "apps/viewer/swapchain.h"
#include "framework/gpu/device.h"

struct GLFWwindow;

namespace shadowlab::viewer {

// GLFW and the window. Throws with one sentence when there is no display.
class Window {
  public:
    Window(int width, int height);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;
    GLFWwindow* handle() const { return m_handle; }

  private:
    GLFWwindow* m_handle = nullptr;
};

// The instance extensions a surface on this display needs (throws when there is none).
std::vector<std::string> surfaceExtensions();

// The window's Vulkan surface; goes before the device's instance.
class Surface {
  public:
    Surface(const gpu::Device& device, const Window& window);
    ~Surface();
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    VkSurfaceKHR handle() const { return m_surface; }

  private:
    VkInstance m_instance;
    VkSurfaceKHR m_surface = VK_NULL_HANDLE;
};

// ImGui's context and backends, drawing into `swapchain`'s render pass: its descriptor pool and
// the font texture, released with it (after the device is idle).
class Gui {
  public:
    Gui(gpu::Device& device, const Window& window, const Swapchain& swapchain);
    ~Gui();
    Gui(const Gui&) = delete;
    Gui& operator=(const Gui&) = delete;

  private:
    gpu::Device& m_device;
    VkDescriptorPool m_pool = VK_NULL_HANDLE;
};

}  // namespace shadowlab::viewer
