#include "techniques/shadowmap/shadow_map_renderer.h"

#include <stdexcept>

#include "framework/gpu/device.h"

namespace shadowlab::shadowmap {

ShadowMapRenderer::ShadowMapRenderer(gpu::Device& device, bool fitSamples)
    : m_device(device),
      m_depth(device),
      m_host(device, sizeof(render::LightXform), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
             gpu::MemoryUse::Upload) {
    if (fitSamples) m_fit.emplace(device);
}

ShadowMap ShadowMapRenderer::add(shadow::FrameContext& ctx, const ShadowMapOptions& options,
                                 const std::string& name) {
    render::LightDepthPass::checkOptions(m_device.features(), options.depth);
    // A spot light's cone already is its frustum.
    const bool fitSamples =
        options.fitSamples && ctx.view.light.type == view::LightType::Directional;
    if (fitSamples && !m_fit) {
        throw std::logic_error("shadow map: fitting to samples needs a renderer built for it");
    }
    const render::LightXform host =
        render::hostLightXform(ctx.view, ctx.scene.scene().bounds(), fitSamples);
    m_host.upload(&host, sizeof host);
    graph::RenderGraph& g = ctx.graph;
    ShadowMap map;
    map.resolution = options.depth.resolution;
    map.xform = g.importBuffer(name + ".host_xform", {m_host.size()},
                               {m_host.handle(), m_host.usage()});
    if (fitSamples) {
        map.xform = m_fit->add(g, ctx.gbuffer.position, map.xform, host.viewProj,
                               options.depth.resolution, options.marginTexels, name);
    }
    map.depth = m_depth.add(g, ctx.scene, ctx.sceneBuffers, map.xform, ctx.view.sceneOffset,
                            options.depth, name + ".depth");
    return map;
}

}  // namespace shadowlab::shadowmap
