#include "framework/render/light_fit_pass.h"
#include "framework/render/render_interface.h"

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"
#include "framework/view/light_space.h"
#include "shaders/light_fit_comp.h"

namespace shadowlab::render {

namespace {
constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}  // namespace

LightXform hostLightXform(const FrameView& view, const scene::Bounds& localBounds, bool viewOnly) {
    const view::Light& light = view.light;
    const view::Camera& cam = view.camera;
    view::Box box;
    box.extend(localBounds.min + view.sceneOffset);
    box.extend(localBounds.max + view.sceneOffset);
    view::LightSpace ls = view::fitLight(light, cam.position, box);
    LightXform x{};
    x.viewProj = viewOnly ? ls.view : ls.viewProj;
    if (light.type == view::LightType::Directional) {
        x.light = glm::vec4(glm::normalize(light.direction), 0.0f);
    } else {
        x.light = glm::vec4(glm::vec3(light.position - cam.position), 1.0f);
        x.spot = glm::vec4(glm::normalize(light.direction), light.coneAngle);
    }
    return x;
}

LightFitPass::LightFitPass(gpu::Device& device) : m_bounds(device) {
    m_fit = gpu::createComputePipeline(device, kLightFitCompSpv, sizeof(FitPush));
}

graph::BufferHandle LightFitPass::add(graph::RenderGraph& graph, graph::ImageHandle position,
                                      graph::BufferHandle base, const glm::mat4& lightView,
                                      uint32_t resolution, float marginTexels,
                                      const std::string& name) const {
    using graph::Usage;
    graph::BufferHandle bounds = m_bounds.add(graph, position, lightView, name + ".bounds");
    struct FitData {
        graph::BufferHandle xform;
    };
    graph::BufferHandle fitted = graph.createBuffer(name + ".xform", {sizeof(LightXform)});
    const FitPush pc{resolution, marginTexels};
    return graph::addTypedPass<FitData>(
               graph, name + ".fit", graph::PassKind::Compute,
               [&](graph::PassBuilder& b, FitData& d) {
                   b.read(bounds, Usage::Storage);
                   b.read(base, Usage::Storage);
                   d.xform = b.write(fitted, Usage::Storage, graph::Contents::Discard);
               },
               [this, bounds, base, pc](const FitData& d, graph::PassContext& c) {
                   VkCommandBuffer cmd = c.commandBuffer();
                   m_fit.bind(cmd);
                   m_fit.pushBuffer(cmd, 0, kSsbo, c.buffer(bounds));
                   m_fit.pushBuffer(cmd, 1, kSsbo, c.buffer(d.xform));
                   m_fit.pushBuffer(cmd, 2, kSsbo, c.buffer(base));
                   m_fit.pushConstants(cmd, &pc, sizeof pc);
                   vkCmdDispatch(cmd, 1, 1, 1);
               })
        .xform;
}

}  // namespace shadowlab::render
