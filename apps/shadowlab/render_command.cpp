#include "apps/shadowlab/render_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "apps/shadowlab/scene_setup.h"
#include "framework/gpu/device.h"
#include "framework/metrics/atomic_file.h"
#include "framework/metrics/data_picture.h"
#include "framework/metrics/image_io.h"
#include "framework/render/frame_view.h"
#include "framework/render/gpu_scene.h"
#include "framework/scene/framing.h"
#include "framework/scene/load.h"
#include "framework/shadow/frame_runner.h"
#include "framework/shadow/measure.h"
#include "framework/shadow/registry.h"
#include "framework/view/light_space.h"

namespace shadowlab::app {

namespace {

shadow::ParamSet resolveParams(const RenderOptions& opt) {
    if (opt.technique == shadow::kUnshadowed) {
        if (!opt.sets.empty())
            throw std::invalid_argument("--set needs a --technique other than 'none'");
        return {};
    }
    shadow::ParamSet params = shadow::Registry::instance().defaults(opt.technique);
    for (const std::string& s : opt.sets) params.assign(s);
    shadow::Registry::instance().check(params);  // a combination the technique never runs
    return params;
}

}  // namespace

shadow::ParamSet checkRenderOptions(const RenderOptions& opt) {
    if (opt.width == 0 || opt.height == 0 || opt.width > 16384 || opt.height > 16384) {
        throw std::invalid_argument("image size " + std::to_string(opt.width) + "x" +
                                    std::to_string(opt.height) + " is outside 1..16384");
    }
    if (opt.frames < 1) throw std::invalid_argument("--frames must be at least 1");
    if (opt.outDir.empty()) throw std::invalid_argument("the output folder is empty");
    return resolveParams(opt);
}

RenderResult runRender(const RenderOptions& opt) {
    shadow::ParamSet params = checkRenderOptions(opt);
    // Before any GPU work: a folder that cannot be written would lose the whole render.
    metrics::requireWritableFolder(opt.outDir, "output folder");

    SceneSetup setup = loadSceneSetup(opt.scenePath, float(opt.width) / float(opt.height),
                                      {opt.ground, std::max(opt.width, opt.height)});
    const scene::Scene& scene = setup.scene;

    gpu::Device device({opt.validation, opt.deviceName});
    // Before the scene is uploaded: a frame the device cannot hold is one sentence with the sizes.
    shadow::FrameRunner::checkFrameSize(device.allocationLimits(), opt.width, opt.height);
    std::printf("device: %s (%s, driver %s)\n", device.info().name.c_str(),
                device.info().type.c_str(), device.info().driver.c_str());
    std::printf("scene: %s, %zu triangles (%zu degenerate and %zu non-finite dropped)\n",
                scene.name.c_str(), scene.triangleCount(), scene.stats.degenerateDropped,
                scene.stats.nonFiniteDropped);
    std::printf("technique: %s\n", opt.technique.c_str());

    render::GpuScene gpuScene(device, scene);
    render::FrameView view =
        render::FrameView::make(setup.camera, setup.light, scene.origin, opt.width, opt.height);
    std::unique_ptr<shadow::ShadowTechnique> technique;
    if (opt.technique != shadow::kUnshadowed)
        technique = shadow::Registry::instance().get(opt.technique).create(device, params);
    shadow::FrameRunner runner(device, gpuScene, opt.width, opt.height);

    shadow::FrameOutputs outputs;
    outputs.lit = outputs.visibility = outputs.gbuffer = outputs.debug = true;
    shadow::Measurement m =
        shadow::measureFrames(runner, view, technique.get(), opt.warmup, opt.frames, outputs);
    const shadow::FrameResult& last = m.last;

    RenderResult result;
    result.device = device.info().name;
    result.driver = device.info().driver;
    for (const shadow::MeasuredPass& p : m.passes)
        result.passes.push_back({p.name, p.medianMs, p.technique});
    result.totalGpuMs = m.totalMs;
    result.techniqueGpuMs = m.techniqueMs;
    result.transientBytes = last.transientBytes;
    result.aliasingSavedBytes = last.aliasingSavedBytes;
    result.sceneBytes = gpuScene.bytes();
    if (const render::GpuAlpha* alpha = gpuScene.alpha()) {
        result.alphaBytes = alpha->bytes();
        result.alphaTextures = alpha->texturesUploaded();
    }
    result.alphaTexturesMissing = gpuScene.scene().stats.texturesMissing;
    result.techniqueBytes = last.techniqueBytes;

    // Everything is computed before anything is written, and each file is written atomically,
    // so a failure never leaves a half-written output folder.
    nlohmann::json stats;
    stats["device"] = result.device;
    stats["driver"] = result.driver;
    stats["scene"] = scene.name;
    stats["triangles"] = scene.triangleCount();
    stats["width"] = opt.width;
    stats["height"] = opt.height;
    stats["frames"] = opt.frames;
    stats["warmup"] = opt.warmup;
    stats["technique"] = opt.technique;
    stats["params"] =
        opt.technique == shadow::kUnshadowed ? nlohmann::json::object() : params.toJson();
    stats["passes"] = nlohmann::json::array();
    for (const auto& p : result.passes)
        stats["passes"].push_back(
            {{"name", p.name}, {"gpu_ms", p.gpuMs}, {"technique", p.technique}});
    stats["total_gpu_ms"] = result.totalGpuMs;
    stats["technique_gpu_ms"] = result.techniqueGpuMs;
    stats["counters"] = nlohmann::json::object();
    for (const auto& [name, value] : last.counters) stats["counters"][name] = value;
    stats["memory_bytes"] = result.techniqueBytes;
    stats["memory"] = {{"technique", result.techniqueBytes},
                       {"transient", result.transientBytes},
                       {"aliasing_saved", result.aliasingSavedBytes},
                       {"scene", result.sceneBytes},
                       {"scene_alpha", result.alphaBytes}};
    stats["alpha_textures"] = {{"uploaded", result.alphaTextures},
                               {"unreadable", result.alphaTexturesMissing}};
    const render::GpuColor* color = gpuScene.color();
    stats["color_textures"] = {{"uploaded", color ? color->texturesUploaded() : 0},
                               {"unreadable", scene.stats.colorTexturesMissing},
                               {"bytes", color ? color->bytes() : 0}};

    std::filesystem::create_directories(opt.outDir);
    metrics::writePng8(opt.outDir / "lit.png", last.lit);
    // The background (nothing drawn) is transparent in the PNGs, apart from every value.
    const metrics::PixelMask covered = metrics::coveredPixels(last.gbuffer);
    metrics::writePng16Grey(opt.outDir / "visibility.png",
                            metrics::visibilityWithAlpha(last.visibility, covered));
    metrics::writeExr(opt.outDir / "visibility.exr", last.visibility, {"visibility"});
    metrics::writeExr(opt.outDir / "gbuffer.exr", last.gbuffer,
                      {"P.X", "P.Y", "P.Z", "viewDepth", "N.X", "N.Y", "N.Z", "depth"});
    for (const auto& [name, image] : last.debugImages) {
        // Raw values in the EXR; the PNG colour-mapped by the image's maximum, for a quick look.
        metrics::writeExr(opt.outDir / ("debug_" + name + ".exr"), image, {name});
        const bool framed =
            image.pixelCount() == covered.size() && shadow::debugImagePerPixel(opt.technique, name);
        const metrics::PixelMask all(image.pixelCount(), 1);
        metrics::writePng8(opt.outDir / ("debug_" + name + ".png"),
                           metrics::colourMapped(image, framed ? covered : all));
    }
    metrics::writeTextFileAtomic(opt.outDir / "graph.dot", last.dot);
    metrics::writeTextFileAtomic(opt.outDir / "stats.json", stats.dump(2) + "\n");

    std::printf("%-28s %10s\n", "pass", "gpu ms");
    for (const auto& p : result.passes)
        std::printf("%-28s %10.3f%s\n", p.name.c_str(), p.gpuMs,
                    p.technique ? "  (technique)" : "");
    std::printf("%-28s %10.3f  (median of %d frames after %d warm-up)\n", "total",
                result.totalGpuMs, opt.frames, opt.warmup);
    for (const auto& [name, value] : last.counters)
        std::printf("counter %-20s %.6g\n", name.c_str(), value);
    std::printf("technique memory: %.1f MiB; transient heap %.1f MiB (aliasing saved %.1f MiB)\n",
                result.techniqueBytes / 1048576.0, result.transientBytes / 1048576.0,
                result.aliasingSavedBytes / 1048576.0);
    std::printf("wrote %s\n", opt.outDir.c_str());
    return result;
}

}  // namespace shadowlab::app
