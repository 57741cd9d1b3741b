#pragma once
// `shadowlab render`: one scene, one technique, per-pass GPU times, images and stats to a folder.

#include <filesystem>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "framework/scene/model_stage.h"
#include "framework/shadow/registry.h"

namespace shadowlab::app {

struct RenderOptions {
    std::filesystem::path scenePath;  // empty: the built-in default scene
    // --ground (scene_setup.h): a bare model's ground plane, or one under any scene.
    scene::GroundChoice ground = scene::GroundChoice::SceneDefault;
    std::filesystem::path outDir = "out";
    uint32_t width = 1280;
    uint32_t height = 720;
    std::string deviceName;
    bool validation = false;
    int warmup = 1;  // frames rendered before timing starts
    int frames = 3;  // timed frames; per-pass medians over these
    // A registered technique, or shadow::kUnshadowed; by default the judge, the reference.
    std::string technique = shadow::kJudgeTechnique;
    std::vector<std::string> sets;  // "technique.param=value"
};

struct PassTime {
    std::string name;
    double gpuMs = 0.0;
    bool technique = false;
};

struct RenderResult {
    std::string device;
    std::string driver;
    std::vector<PassTime> passes;
    double totalGpuMs = 0.0;      // the whole frame
    double techniqueGpuMs = 0.0;  // the technique's passes
    VkDeviceSize transientBytes = 0;
    VkDeviceSize aliasingSavedBytes = 0;
    VkDeviceSize sceneBytes = 0;
    // Of sceneBytes: the alpha-tested materials' data (render::GpuAlpha; 0 for opaque scenes),
    // the alpha textures uploaded, and those the loaders could not read (their materials fall
    // back to the base-colour alpha).
    VkDeviceSize alphaBytes = 0;
    size_t alphaTextures = 0, alphaTexturesMissing = 0;
    VkDeviceSize techniqueBytes = 0;
};

// What the options alone decide (sizes, counts, the technique, its parameters and their
// combination), before anything expensive (scene load, device): throws std::invalid_argument.
// Returns the technique's parameters (empty for kUnshadowed).
shadow::ParamSet checkRenderOptions(const RenderOptions& options);

// Checks as checkRenderOptions first. Throws on any failure (bad input, device errors); writes
// nothing unless everything succeeded.
RenderResult runRender(const RenderOptions& options);

}  // namespace shadowlab::app
