#include "apps/shadowlab/render_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include <glm/gtc/packing.hpp>
#include <nlohmann/json.hpp>

#include "apps/shadowlab/default_scene.h"
#include "framework/gpu/device.h"
#include "framework/gpu/frame_submitter.h"
#include "framework/gpu/vk_check.h"
#include "framework/graph/executor.h"
#include "framework/metrics/atomic_file.h"
#include "framework/metrics/image_io.h"
#include "framework/render/frame_view.h"
#include "framework/render/gbuffer_pass.h"
#include "framework/render/gpu_scene.h"
#include "framework/render/readback.h"
#include "framework/render/shade_pass.h"
#include "framework/scene/framing.h"
#include "framework/scene/load.h"

namespace shadowlab::app {

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Host copies of one frame's images, in the formats of gbuffer_pass.h.
struct FrameImages {
    gpu::Buffer lit, position, normal, depth;
};

metrics::ImageF litToImage(const gpu::Buffer& b, uint32_t w, uint32_t h) {
    metrics::ImageF img(w, h, 3);
    const auto* px = static_cast<const uint8_t*>(b.mapped());
    for (size_t i = 0; i < size_t(w) * h; ++i)
        for (int c = 0; c < 3; ++c) img.data[i * 3 + c] = px[i * 4 + c] / 255.0f;
    return img;
}

// One EXR with every G-buffer channel a technique sees (normals decoded from fp16).
metrics::ImageF gbufferToImage(const FrameImages& f, uint32_t w, uint32_t h) {
    metrics::ImageF img(w, h, 8);
    const auto* pos = static_cast<const float*>(f.position.mapped());
    const auto* nrm = static_cast<const uint16_t*>(f.normal.mapped());
    const auto* dep = static_cast<const float*>(f.depth.mapped());
    for (size_t i = 0; i < size_t(w) * h; ++i) {
        float* o = &img.data[i * 8];
        o[0] = pos[i * 4 + 0];
        o[1] = pos[i * 4 + 1];
        o[2] = pos[i * 4 + 2];
        o[3] = pos[i * 4 + 3];
        for (int c = 0; c < 3; ++c) o[4 + c] = glm::unpackHalf1x16(nrm[i * 4 + c]);
        o[7] = dep[i];
    }
    return img;
}

}  // namespace

RenderResult runRender(const RenderOptions& opt) {
    if (opt.width == 0 || opt.height == 0 || opt.width > 16384 || opt.height > 16384) {
        throw std::invalid_argument("image size " + std::to_string(opt.width) + "x" +
                                    std::to_string(opt.height) + " is outside 1..16384");
    }
    if (opt.frames < 1) throw std::invalid_argument("--frames must be at least 1");

    scene::Scene scene =
        opt.scenePath.empty() ? makeDefaultScene() : scene::loadScene(opt.scenePath);
    float aspect = float(opt.width) / float(opt.height);
    view::Camera camera = scene.camera ? *scene.camera : scene::frameCamera(scene, aspect);
    view::Light light = scene.lights.empty() ? scene::defaultSun(scene) : scene.lights.front();

    gpu::Device device({opt.validation, opt.deviceName});
    std::printf("device: %s (%s, driver %s)\n", device.info().name.c_str(),
                device.info().type.c_str(), device.info().driver.c_str());
    std::printf("scene: %s, %zu triangles (%zu degenerate and %zu non-finite dropped)\n",
                scene.name.c_str(), scene.triangleCount(), scene.stats.degenerateDropped,
                scene.stats.nonFiniteDropped);

    render::GpuScene gpuScene(device, scene);
    render::GBufferPass gbufferPass(device);
    render::ShadePass shadePass(device);
    render::FrameView view =
        render::FrameView::make(camera, light, scene.origin, opt.width, opt.height);

    graph::GraphExecutor executor(device);
    gpu::FrameSubmitter submitter(device, 1);
    graph::ImageDesc litDesc{opt.width, opt.height, 1, render::kLitFormat};
    FrameImages host{
        render::makeReadbackBuffer(device, litDesc),
        render::makeReadbackBuffer(device, {opt.width, opt.height, 1, render::kPositionFormat}),
        render::makeReadbackBuffer(device, {opt.width, opt.height, 1, render::kNormalFormat}),
        render::makeReadbackBuffer(device, {opt.width, opt.height, 1, render::kDepthFormat})};

    // Warm-up frames are recorded like the others; only the timed frames enter the medians.
    std::map<std::string, std::vector<double>> times;
    std::vector<std::string> order;
    std::string dot;
    int total = opt.warmup + opt.frames;
    for (int frame = 0; frame < total; ++frame) {
        bool last = frame == total - 1;
        graph::RenderGraph graph;
        render::SceneBuffers buffers = render::importScene(graph, gpuScene);
        render::GBuffer gb = gbufferPass.add(graph, gpuScene, buffers, view);
        graph::Handle vis = render::addConstantVisibility(graph, opt.width, opt.height, 1.0f);
        graph::Handle lit = shadePass.add(graph, gb, vis, view);
        if (last) {
            render::addImageReadback(graph, lit, host.lit);
            render::addImageReadback(graph, gb.position, host.position);
            render::addImageReadback(graph, gb.normal, host.normal);
            render::addImageReadback(graph, gb.depth, host.depth);
        } else {
            graph.requestOutput(lit);
        }
        VkCommandBuffer cmd = submitter.begin();
        executor.record(graph, cmd);
        submitter.submit();
        submitter.waitIdle();
        if (device.validationErrors() > 0) {
            throw gpu::GpuError("the Vulkan validation layer reported " +
                                std::to_string(device.validationErrors()) + " error(s)");
        }
        if (frame < opt.warmup) continue;
        for (const graph::PassTiming& t : executor.timings()) {
            if (t.name.rfind("readback.", 0) == 0) continue;  // not part of a frame's cost
            if (!times.count(t.name)) order.push_back(t.name);
            times[t.name].push_back(t.gpuMs);
        }
        if (last) dot = graph.dumpDot();
    }

    RenderResult result;
    result.device = device.info().name;
    result.driver = device.info().driver;
    for (const std::string& name : order) result.passes.push_back({name, median(times[name])});
    for (const auto& p : result.passes) result.totalGpuMs += p.gpuMs;
    result.transientBytes = executor.transientBytes();
    result.aliasingSavedBytes = executor.savedBytes();
    result.sceneBytes = gpuScene.bytes();

    // Everything is computed before anything is written, and each file is written atomically,
    // so a failure never leaves a half-written output folder.
    metrics::ImageF litImage = litToImage(host.lit, opt.width, opt.height);
    metrics::ImageF gbufferImage = gbufferToImage(host, opt.width, opt.height);
    nlohmann::json stats;
    stats["device"] = result.device;
    stats["driver"] = result.driver;
    stats["scene"] = scene.name;
    stats["triangles"] = scene.triangleCount();
    stats["width"] = opt.width;
    stats["height"] = opt.height;
    stats["frames"] = opt.frames;
    stats["warmup"] = opt.warmup;
    stats["technique"] = "none";
    stats["passes"] = nlohmann::json::array();
    for (const auto& p : result.passes)
        stats["passes"].push_back({{"name", p.name}, {"gpu_ms", p.gpuMs}});
    stats["total_gpu_ms"] = result.totalGpuMs;
    stats["memory_bytes"] = {{"transient", result.transientBytes},
                             {"aliasing_saved", result.aliasingSavedBytes},
                             {"scene", result.sceneBytes}};

    std::filesystem::create_directories(opt.outDir);
    metrics::writePng8(opt.outDir / "lit.png", litImage);
    metrics::writeExr(opt.outDir / "gbuffer.exr", gbufferImage,
                      {"P.X", "P.Y", "P.Z", "viewDepth", "N.X", "N.Y", "N.Z", "depth"});
    metrics::writeTextFileAtomic(opt.outDir / "graph.dot", dot);
    metrics::writeTextFileAtomic(opt.outDir / "stats.json", stats.dump(2) + "\n");

    std::printf("%-24s %10s\n", "pass", "gpu ms");
    for (const auto& p : result.passes) std::printf("%-24s %10.3f\n", p.name.c_str(), p.gpuMs);
    std::printf("%-24s %10.3f  (median of %d frames after %d warm-up)\n", "total",
                result.totalGpuMs, opt.frames, opt.warmup);
    std::printf("transient memory: %.1f MiB (aliasing saved %.1f MiB)\n",
                result.transientBytes / 1048576.0, result.aliasingSavedBytes / 1048576.0);
    std::printf("wrote %s\n", (opt.outDir / "lit.png").c_str());
    return result;
}

}  // namespace shadowlab::app
