#pragma once
// The side-by-side technique viewer: a GLFW window whose Vulkan swapchain shows one, two (with
// a draggable split line) or four panes, each a technique configuration on the same scene,
// camera and light, with an ImGui panel generated from the parameter declarations and a timing
// table per pane. Panes are rendered by the frame runner on the device, read back and composed
// on the host, then copied into the swapchain image that ImGui draws over.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/viewer/viewer_config.h"
#include "apps/viewer/viewer_script.h"

namespace shadowlab::viewer {

struct ViewerOptions {
    ViewerConfig config;
    std::filesystem::path configPath;  // where "save layout" writes (default viewer_layout.json)
    int frames = 0;                    // > 0: render this many frames, then exit
    std::filesystem::path screenshot;  // with frames: the last frame's window as PNG
    std::vector<ScriptEvent> script;   // scripted input (viewer_script.h)
    std::filesystem::path exportDir = ".";  // the panel's screenshot and EXR export
    std::string deviceName;
    bool validation = false;
};

// Runs until the window closes (or `frames` frames). Throws with one sentence on failure (no
// display, a scene that does not load); returns the number of validation errors seen.
uint32_t runViewer(const ViewerOptions& options);

}  // namespace shadowlab::viewer
