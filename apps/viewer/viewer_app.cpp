#include "apps/viewer/viewer_app.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "apps/shadowlab/scene_setup.h"
#include "apps/viewer/layout.h"
#include "apps/viewer/pane.h"
#include "apps/viewer/presenter.h"
#include "apps/viewer/script_player.h"
#include "apps/viewer/swapchain.h"
#include "apps/viewer/viewer_state.h"
#include "apps/viewer/viewer_ui.h"
#include "framework/gpu/device.h"
#include "framework/gpu/resources.h"
#include "framework/gpu/vk_check.h"
#include "framework/metrics/image_io.h"
#include "framework/scene/framing.h"
#include "framework/view/camera_controls.h"

namespace shadowlab::viewer {

namespace {

// GLFW and the window, released in reverse order of creation whatever happens.
struct Window {
    Window(int width, int height) {
        glfwSetErrorCallback(
            [](int, const char* text) { std::fprintf(stderr, "glfw: %s\n", text); });
        if (!glfwInit())
            throw std::runtime_error("cannot open a window: no display (run it under xvfb-run)");
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        handle = glfwCreateWindow(width, height, "shadowlab viewer", nullptr, nullptr);
        if (!handle) {
            glfwTerminate();
            throw std::runtime_error("cannot create the viewer's window");
        }
    }
    ~Window() {
        glfwDestroyWindow(handle);
        glfwTerminate();
    }
    GLFWwindow* handle = nullptr;
};

std::vector<std::string> instanceExtensions() {
    uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    if (!names) throw std::runtime_error("this display cannot show Vulkan images (no surface)");
    return std::vector<std::string>(names, names + n);
}

// ImGui's Vulkan side: its descriptor pool and the font texture, released with it.
struct Gui {
    Gui(gpu::Device& device, GLFWwindow* window, const Swapchain& swapchain) : device(device) {
        const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
        VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
        pi.maxSets = 16;
        pi.poolSizeCount = 1;
        pi.pPoolSizes = &size;
        SL_VK_CHECK(vkCreateDescriptorPool(device.handle(), &pi, nullptr, &pool));
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // the layout lives in --config files, not imgui.ini
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForVulkan(window, true);
        ImGui_ImplVulkan_InitInfo info{};
        info.Instance = device.instance();
        info.PhysicalDevice = device.physical();
        info.Device = device.handle();
        info.QueueFamily = device.queueFamily();
        info.Queue = device.queue();
        info.DescriptorPool = pool;
        info.MinImageCount = std::max(2u, swapchain.imageCount());
        info.ImageCount = std::max(2u, swapchain.imageCount());
        info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
        ImGui_ImplVulkan_Init(&info, swapchain.renderPass());
        device.oneShot([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
        ImGui_ImplVulkan_DestroyFontUploadObjects();
    }
    ~Gui() {
        vkDeviceWaitIdle(device.handle());
        ImGui_ImplVulkan_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        vkDestroyDescriptorPool(device.handle(), pool, nullptr);
    }
    gpu::Device& device;
    VkDescriptorPool pool = VK_NULL_HANDLE;
};

// ImGui's new frame with this frame's scripted input. A run of N frames (tests, screenshots)
// ignores the real pointer: where Xvfb put it must not show up as hover highlights or tooltips.
void beginGuiFrame(const ViewerOptions& options, int frame, ViewerState& state, GLFWwindow* window,
                   ScriptPlayer& script) {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    script.play(frame, state, window);
    if (options.frames > 0 && !script.holdsMouse()) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
        for (bool& down : io.MouseDown) down = false;
    }
}

// This frame's panes, rendered, and what the composed window depends on.
struct Composition {
    std::vector<Rect> rects;
    std::vector<const metrics::ImageF*> images;
    std::string key;  // equal keys: the composed window is unchanged (re-use the upload)
};

// Each pane at its rectangle's size, halved while the camera is dragged so a slow technique
// on a CPU device keeps up; the full size follows when the drag ends.
Composition renderPanes(ViewerState& s, int w, int h) {
    Composition c;
    const PaneSet& panes = s.panes;
    c.rects = paneRects(panes.layout, panes.split, w, h);
    const scene::Scene& scene = s.scene.setup->scene;
    const view::Camera camera = currentCamera(s.nav, scene);
    const view::Light light = currentLight(s.nav, scene);
    c.key = std::to_string(w) + "x" + std::to_string(h) +
            std::to_string(panes.layout == Layout::Two) + std::to_string(splitX(panes.split, w));
    const int div = s.ui.dragging ? 2 : 1;
    for (size_t i = 0; i < panes.all.size() && i < c.rects.size(); ++i) {
        Pane& pane = *panes.all[i];
        const uint32_t pw = uint32_t(std::max(1, c.rects[i].width / div));
        const uint32_t ph = uint32_t(std::max(1, c.rects[i].height / div));
        pane.render(render::FrameView::make(camera, light, scene.origin, pw, ph), s.ui.dragging);
        c.images.push_back(&pane.image());
        c.key += " " + std::to_string(uintptr_t(&pane)) + ":" + std::to_string(pane.imageVersion());
    }
    c.key += " " + std::to_string(int(panes.layout));
    return c;
}

// The presented image to `path`; `quietly`: a failure goes to the status line (the panel's
// button), else it throws (a test's screenshot must not fail quietly).
void writeScreenshot(const Presenter& presenter, const std::filesystem::path& path,
                     ViewerState& state, bool quietly) {
    try {
        presenter.writeScreenshot(path);
        state.ui.status = "wrote " + path.string();
    } catch (const std::exception& e) {
        if (!quietly) throw;
        state.ui.status = e.what();
    }
}

}  // namespace

uint32_t runViewer(const ViewerOptions& options) {
    const ViewerConfig& config = options.config;
    Window window(int(config.width), int(config.height));
    gpu::DeviceOptions deviceOptions;
    deviceOptions.validation = options.validation;
    deviceOptions.deviceName = options.deviceName;
    deviceOptions.instanceExtensions = instanceExtensions();
    gpu::Device device(deviceOptions);

    VkSurfaceKHR surface = VK_NULL_HANDLE;
    SL_VK_CHECK(glfwCreateWindowSurface(device.instance(), window.handle, nullptr, &surface));
    struct SurfaceGuard {
        VkInstance instance;
        VkSurfaceKHR surface;
        ~SurfaceGuard() { vkDestroySurfaceKHR(instance, surface, nullptr); }
    } surfaceGuard{device.instance(), surface};

    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(window.handle, &fbw, &fbh);
    // The swapchain (and ImGui, which holds the device) go before the surface and the device.
    auto swapchain = std::make_unique<Swapchain>(device, surface);
    swapchain->recreate(uint32_t(std::max(fbw, 1)), uint32_t(std::max(fbh, 1)));
    Gui gui(device, window.handle, *swapchain);

    ViewerState state;
    initState(state, device, config);
    state.ui.configPath = options.configPath;
    state.ui.exportDir = options.exportDir;

    Presenter presenter(device);
    std::string lastComposeKey;
    int frame = 0;
    ScriptPlayer script(options.script);
    while (!glfwWindowShouldClose(window.handle)) {
        glfwPollEvents();
        glfwGetFramebufferSize(window.handle, &fbw, &fbh);
        if (fbw <= 0 || fbh <= 0) {  // minimised: nothing to draw into, frames still count
            glfwWaitEventsTimeout(0.05);
            script.play(frame, state, window.handle);
            if (options.frames > 0 && ++frame >= options.frames) break;
            continue;
        }
        if (uint32_t(fbw) != swapchain->extent().width ||
            uint32_t(fbh) != swapchain->extent().height) {
            swapchain->recreate(uint32_t(fbw), uint32_t(fbh));
            ImGui_ImplVulkan_SetMinImageCount(std::max(2u, swapchain->imageCount()));
        }
        const int w = int(swapchain->extent().width), h = int(swapchain->extent().height);

        beginGuiFrame(options, frame, state, window.handle, script);
        ImGui::NewFrame();
        handleInput(state, w);
        drawPanel(state, w, h);

        advance(state, ImGui::GetIO().DeltaTime);
        const Composition composed = renderPanes(state, w, h);
        const std::vector<Rect>& rects = composed.rects;
        const std::string& composeKey = composed.key;
        const std::vector<const metrics::ImageF*>& images = composed.images;
        drawPaneLabels(state.panes, rects);
        ImGui::Render();

        if (composeKey != lastComposeKey || !presenter.uploaded(uint32_t(w), uint32_t(h))) {
            presenter.upload(compose(images, rects, w, h, swapchain->bgra()), uint32_t(w),
                             uint32_t(h));
            lastComposeKey = composeKey;
        }
        // The last frame of --frames, or the panel's button.
        std::filesystem::path shotPath;
        if (options.frames > 0 && frame + 1 == options.frames) shotPath = options.screenshot;
        if (!state.ui.screenshotRequest.empty()) shotPath = state.ui.screenshotRequest;
        state.ui.screenshotRequest.clear();
        const Presenter::Outcome outcome =
            presenter.present(*swapchain, ImGui::GetDrawData(), !shotPath.empty());
        if (outcome != Presenter::Outcome::Presented)
            swapchain->recreate(uint32_t(fbw), uint32_t(fbh));
        if (outcome == Presenter::Outcome::Skipped) continue;
        if (!shotPath.empty())
            writeScreenshot(presenter, shotPath, state, /*quietly=*/options.frames == 0);
        if (options.frames > 0 && ++frame >= options.frames) break;
    }
    return device.validationErrors();
}

}  // namespace shadowlab::viewer
