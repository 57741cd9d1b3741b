#include "framework/shadow/frame_runner.h"

#include <chrono>
#include <optional>

#include <glm/gtc/packing.hpp>

#include "framework/gpu/device.h"
#include "framework/gpu/vk_check.h"
#include "framework/render/readback.h"

namespace shadowlab::shadow {

namespace {

metrics::ImageF halfImage(const gpu::Buffer& b, uint32_t w, uint32_t h, uint32_t srcChannels,
                          uint32_t channels) {
    metrics::ImageF img(w, h, channels);
    const auto* src = static_cast<const uint16_t*>(b.mapped());
    for (size_t i = 0; i < size_t(w) * h; ++i)
        for (uint32_t c = 0; c < channels; ++c)
            img.data[i * channels + c] = glm::unpackHalf1x16(src[i * srcChannels + c]);
    return img;
}

metrics::ImageF floatImage(const gpu::Buffer& b, uint32_t w, uint32_t h, uint32_t channels) {
    metrics::ImageF img(w, h, channels);
    std::memcpy(img.data.data(), b.mapped(), img.data.size() * sizeof(float));
    return img;
}

// The frame size is checked before any member creates a GPU object.
gpu::Device& checkedFor(gpu::Device& device, uint32_t width, uint32_t height) {
    FrameRunner::checkFrameSize(device.allocationLimits(), width, height);
    return device;
}

}  // namespace

FrameRunner::FrameRunner(gpu::Device& device, const render::GpuScene& scene, uint32_t width,
                         uint32_t height)
    : m_device(checkedFor(device, width, height)),
      m_scene(&scene),
      m_width(width),
      m_height(height),
      m_gbuffer(device),
      m_shade(device),
      m_executor(device),
      m_submitter(device, 1) {
    auto host = [&](VkFormat f, const char* what) {
        return render::makeReadbackBuffer(device, {width, height, 1, f}, what);
    };
    m_litHost = host(render::kLitFormat, "the lit image's readback");
    m_visHost = host(render::kVisibilityFormat, "the visibility image's readback");
    m_posHost = host(render::kPositionFormat, "the G-buffer position readback");
    m_normalHost = host(render::kNormalFormat, "the G-buffer normal readback");
    m_geoHost = host(render::kNormalFormat, "the G-buffer geometric normal readback");
    m_depthHost = host(render::kDepthFormat, "the G-buffer depth readback");
}

void FrameRunner::checkFrameSize(const gpu::AllocationLimits& limits, uint32_t width,
                                 uint32_t height) {
    struct FrameImage {
        const char* name;
        VkFormat format;
        bool gbuffer;   // an attachment of the G-buffer pass: alive with the other four
        bool readBack;  // has a host buffer of its own (the constructor's)
    };
    // The names are render::GBufferPass's and ShadePass's images, as a refusal names them.
    constexpr FrameImage kImages[] = {
        {"the G-buffer position image", render::kPositionFormat, true, true},
        {"the G-buffer normal image", render::kNormalFormat, true, true},
        {"the G-buffer geometric normal image", render::kNormalFormat, true, true},
        {"the G-buffer depth image", render::kDepthFormat, true, true},
        {"the G-buffer albedo image", render::kAlbedoFormat, true, false},
        {"the visibility image", render::kVisibilityFormat, false, true},
        {"the lit image", render::kLitFormat, false, true},
    };
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    VkDeviceSize gbufferBytes = 0, readbackBytes = 0;
    for (const FrameImage& i : kImages) {
        gpu::checkImage(limits, i.name, width, height, 1, i.format);
        const VkDeviceSize bytes = VkDeviceSize(width) * height * gpu::bytesPerTexel(i.format);
        if (i.gbuffer) gbufferBytes += bytes;
        if (!i.readBack) continue;
        gpu::checkBuffer(limits, std::string(i.name) + "'s readback at " + size, bytes, true);
        readbackBytes += bytes;
    }
    gpu::checkTogether(limits, "the G-buffer's five images at " + size, gbufferBytes);
    gpu::checkTogether(limits, "the frame's six readback buffers at " + size, readbackBytes, true);
}

FrameRunner::~FrameRunner() = default;

void FrameRunner::submit(graph::RenderGraph& graph) {
    VkCommandBuffer cmd = m_submitter.begin();
    m_executor.record(graph, cmd);
    m_submitter.submit();
    m_submitter.waitIdle();
    if (m_device.validationErrors() > 0) {
        throw gpu::GpuError("the Vulkan validation layer reported " +
                            std::to_string(m_device.validationErrors()) + " error(s)");
    }
}

HostGBuffer FrameRunner::readHostGBuffer(const render::FrameView& view) {
    graph::RenderGraph graph;
    render::SceneBuffers buffers = render::importScene(graph, *m_scene);
    render::GBuffer gb = m_gbuffer.add(graph, *m_scene, buffers, view);
    render::addImageReadback(graph, gb.position, m_posHost);
    render::addImageReadback(graph, gb.geoNormal, m_geoHost);
    submit(graph);
    return {floatImage(m_posHost, m_width, m_height, 4),
            halfImage(m_geoHost, m_width, m_height, 4, 3)};
}

FrameResult FrameRunner::run(const render::FrameView& view, ShadowTechnique* technique,
                             const FrameOutputs& outputs) {
    if (view.width != m_width || view.height != m_height) {
        throw std::invalid_argument("frame size differs from the runner's");
    }
    // Host techniques trace the same G-buffer the GPU frame below renders (rendering is
    // deterministic), before their passes upload the result.
    std::optional<PassStat> hostStage;
    if (technique && technique->hostNeeds() != HostNeeds::None) {
        HostGBuffer host;
        bool withGBuffer = technique->hostNeeds() == HostNeeds::SceneAndGBuffer;
        if (withGBuffer) host = readHostGBuffer(view);
        const auto start = std::chrono::steady_clock::now();
        technique->runOnHost(HostFrame{m_scene->scene(), view, withGBuffer ? &host : nullptr});
        const std::chrono::duration<double, std::milli> ms =
            std::chrono::steady_clock::now() - start;
        if (!technique->hostPass().empty())
            hostStage = PassStat{technique->hostPass(), ms.count(), true};
    }

    graph::RenderGraph graph;
    render::SceneBuffers buffers = render::importScene(graph, *m_scene);
    render::GBuffer gb = m_gbuffer.add(graph, *m_scene, buffers, view);
    size_t firstPass = graph.passCount(), firstResource = graph.resourceCount();
    graph::ImageHandle vis;
    // Host buffers for the debug images live until the submission below completed.
    std::vector<std::pair<std::string, gpu::Buffer>> debugHost;
    std::vector<graph::ImageDesc> debugDescs;
    if (technique) {
        FrameContext ctx{m_device, graph, *m_scene, buffers, gb, view};
        TechniqueOutput out = technique->addPasses(ctx);
        vis = out.visibility;
        if (!vis.valid()) throw std::logic_error("a technique returned no visibility image");
        for (const auto& [name, handle] :
             outputs.debug ? out.debugImages : decltype(out.debugImages){}) {
            const graph::ImageDesc& desc = graph.imageDesc(handle.resource);
            if (desc.format != VK_FORMAT_R32_SFLOAT)
                throw std::logic_error("debug image '" + name + "' is not R32_SFLOAT");
            debugHost.emplace_back(
                name, render::makeReadbackBuffer(m_device, desc,
                                                 "the readback of debug image '" + name + "'"));
            debugDescs.push_back(desc);
            render::addImageReadback(graph, handle, debugHost.back().second);
        }
    } else {
        vis = render::addConstantVisibility(graph, m_width, m_height, 1.0f);
    }
    size_t lastPass = graph.passCount(), lastResource = graph.resourceCount();
    graph::ImageHandle lit = m_shade.add(graph, gb, vis, view);
    graph.requestOutput(lit);
    if (outputs.lit) render::addImageReadback(graph, lit, m_litHost);
    if (outputs.visibility) render::addImageReadback(graph, vis, m_visHost);
    if (outputs.gbuffer) {
        render::addImageReadback(graph, gb.position, m_posHost);
        render::addImageReadback(graph, gb.normal, m_normalHost);
        render::addImageReadback(graph, gb.depth, m_depthHost);
    }
    submit(graph);

    FrameResult r;
    if (hostStage) r.passes.push_back(*hostStage);  // before the GPU passes, as it runs
    std::vector<std::string> techniquePasses;
    for (size_t p = firstPass; p < lastPass; ++p)
        techniquePasses.push_back(graph.passName(uint32_t(p)));
    for (const graph::PassTiming& t : m_executor.timings()) {
        if (t.name.rfind("readback.", 0) == 0) continue;  // measurement overhead, not frame cost
        bool mine = std::find(techniquePasses.begin(), techniquePasses.end(), t.name) !=
                    techniquePasses.end();
        r.passes.push_back({t.name, t.gpuMs, mine});
    }
    for (const graph::Allocation& a : graph.compiled().allocations)
        if (a.resource >= firstResource && a.resource < lastResource) r.techniqueBytes += a.size;
    if (technique) {
        r.techniqueBytes += technique->persistentBytes();
        r.counters = technique->counters();
    }
    r.transientBytes = m_executor.transientBytes();
    r.aliasingSavedBytes = m_executor.savedBytes();
    r.dot = graph.dumpDot();

    if (outputs.lit) {
        r.lit = metrics::ImageF(m_width, m_height, 3);
        const auto* px = static_cast<const uint8_t*>(m_litHost.mapped());
        for (size_t i = 0; i < size_t(m_width) * m_height; ++i)
            for (int c = 0; c < 3; ++c) r.lit.data[i * 3 + c] = px[i * 4 + c] / 255.0f;
    }
    if (outputs.visibility) r.visibility = halfImage(m_visHost, m_width, m_height, 1, 1);
    for (size_t i = 0; i < debugHost.size(); ++i) {
        r.debugImages.emplace_back(
            debugHost[i].first,
            floatImage(debugHost[i].second, debugDescs[i].width, debugDescs[i].height, 1));
    }
    if (outputs.gbuffer) {
        metrics::ImageF pos = floatImage(m_posHost, m_width, m_height, 4);
        metrics::ImageF nrm = halfImage(m_normalHost, m_width, m_height, 4, 3);
        metrics::ImageF dep = floatImage(m_depthHost, m_width, m_height, 1);
        r.gbuffer = metrics::ImageF(m_width, m_height, 8);
        for (size_t i = 0; i < size_t(m_width) * m_height; ++i) {
            float* o = &r.gbuffer.data[i * 8];
            for (int c = 0; c < 4; ++c) o[c] = pos.data[i * 4 + c];
            for (int c = 0; c < 3; ++c) o[4 + c] = nrm.data[i * 3 + c];
            o[7] = dep.data[i];
        }
    }
    return r;
}

}  // namespace shadowlab::shadow
