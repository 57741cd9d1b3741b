#include "techniques/shadowmap/shadow_map_renderer.h"

#include <stdexcept>

#include "framework/gpu/device.h"
#include "framework/render/readback.h"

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
    map.xform =
        g.importBuffer(name + ".host_xform", {m_host.size()}, {m_host.handle(), m_host.usage()});
    if (fitSamples) {
        map.xform = m_fit->add(g, ctx.gbuffer.position, map.xform, host.viewProj,
                               options.depth.resolution, options.marginTexels, name);
    }
    m_culled = options.cullCasters;
    if (!options.cullCasters) {
        map.depth = m_depth.add(g, ctx.scene, ctx.sceneBuffers, map.xform, ctx.view.sceneOffset,
                                options.depth, name + ".depth");
        return map;
    }
    if (!m_culling || m_cullingScene != &ctx.scene) {
        m_culling.emplace(m_device, ctx.scene);
        m_cullingScene = &ctx.scene;
    }
    if (!m_statsHost.handle()) {
        m_statsHost =
            gpu::Buffer(m_device, 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
    }
    render::CullResult cull =
        m_culling->add(g, map.xform, 1, {}, ctx.view.sceneOffset, name + ".cull");
    render::addBufferReadback(g, cull.stats, m_statsHost);
    render::LightDepthPass::Layers layers{map.xform, 1, cull.indirect, m_culling->clusterCount()};
    map.depth = m_depth.add(g, ctx.scene, ctx.sceneBuffers, layers, ctx.view.sceneOffset,
                            options.depth, name + ".depth");
    return map;
}

std::map<std::string, double> ShadowMapRenderer::counters() const {
    if (!m_culled || !m_culling) return {};
    uint32_t stats[2] = {0, 0};
    m_statsHost.download(stats, sizeof stats);
    return {{"caster_clusters", double(m_culling->clusterCount())},
            {"caster_clusters_drawn", double(stats[0])},
            {"caster_triangles_drawn", double(stats[1])}};
}

}  // namespace shadowlab::shadowmap
