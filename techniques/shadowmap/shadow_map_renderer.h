#pragma once
// The shadow-map rendering component: a light transform (fitted to the scene on the host, or
// to the visible samples on the GPU) and the depth map rendered with it, biased by the
// rasteriser. Public so that techniques/cascades reuses it, never copies it; the filters that
// read the map are in shadow_filter.glsl.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "framework/gpu/resources.h"
#include "framework/render/caster_culling.h"
#include "framework/render/light_depth_pass.h"
#include "framework/render/light_fit_pass.h"
#include "framework/shadow/technique.h"

namespace shadowlab::shadowmap {

struct ShadowMapOptions {
    // Fit the directional light's frustum to the visible samples (GPU reduction, no readback);
    // otherwise to the scene's bounds. Spot lights always use their cone.
    bool fitSamples = true;
    // Whole texels of margin around the fitted samples, so filter taps stay inside the map.
    float marginTexels = 2.0f;
    // Draw only the caster clusters inside the light's volume (GPU culling, indirect draws).
    bool cullCasters = true;
    // Resolution (texels per side), depth format and rasteriser bias in Vulkan's units
    // (constant: the format's minimum resolvable difference; slope: times the triangle's
    // depth slope).
    render::LightDepthOptions depth;
};

// One rendered map: the depth image (options.depth.resolution^2) and the LightXform buffer that
// maps camera-relative positions to it.
struct ShadowMap {
    graph::ImageHandle depth;
    graph::BufferHandle xform;
    uint32_t resolution = 0;
};

class ShadowMapRenderer {
  public:
    ShadowMapRenderer(gpu::Device& device, bool fitSamples);

    // Adds `<name>.bounds`, `<name>.fit` (fit to samples) and `<name>.depth` to the frame.
    // Throws std::runtime_error for a resolution or bias the device cannot honour.
    ShadowMap add(shadow::FrameContext& ctx, const ShadowMapOptions& options,
                  const std::string& name);

    // The host-written transform, the clusters and the culling statistics (kept between frames).
    uint64_t persistentBytes() const {
        return m_host.size() + m_statsHost.size() + (m_culling ? m_culling->persistentBytes() : 0);
    }
    // After the frame: caster clusters in the scene, drawn, and triangles drawn (culling on).
    std::map<std::string, double> counters() const;

  private:
    gpu::Device& m_device;
    render::LightDepthPass m_depth;
    std::optional<render::LightFitPass> m_fit;
    gpu::Buffer m_host;  // LightXform: the scene fit, or the light view for the GPU fit
    // Built for the scene of the first frame that culls (rebuilt if the scene changes).
    std::optional<render::CasterCulling> m_culling;
    const render::GpuScene* m_cullingScene = nullptr;
    gpu::Buffer m_statsHost;  // {clusters drawn, triangles drawn}
    bool m_culled = false;    // the last frame culled
};

}  // namespace shadowlab::shadowmap
