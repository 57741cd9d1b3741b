#pragma once
// Host mirrors of the IZB shader interface (izb_common.glsl, std430) and the technique's
// configuration, shared by the files that add the technique's passes.

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>
#include <glm/glm.hpp>

#include "framework/render/light_xform.h"

#include "framework/graph/render_graph.h"
#include "framework/render/gbuffer_pass.h"

namespace shadowlab::izb {

// Flags in IzbPush::size.w, mirroring izb_common.glsl.
constexpr uint32_t kFlagNlCull = 1u;
constexpr uint32_t kFlagEarlyOut = 2u;
constexpr uint32_t kFlagExpand = 4u;
constexpr uint32_t kFlagExactTexel = 8u;
constexpr uint32_t kFlagCount = 16u;
constexpr uint32_t kFlagCompact = 32u;
constexpr uint32_t kFlagSpp32 = 64u;
constexpr uint32_t kFlagLut = 128u;
constexpr uint32_t kFlagApprox = 256u;
constexpr uint32_t kFlagWork = 512u;
constexpr uint32_t kPoolPerPixel = 4u;  // 32 spp: node pool size per pixel (IZB_POOL_PER_PIXEL)

constexpr VkFormat kLightDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kDebugFormat = VK_FORMAT_R32_SFLOAT;

using render::LightXform;  // framework/render/light_xform.glsl on the GPU side

// The descriptor types and layout every IZB pass builder binds with.
inline constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
inline constexpr auto kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
inline constexpr auto kImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
inline constexpr auto kRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

struct IzbPush {
    glm::vec4 sceneOffset;
    glm::uvec4 size;        // grid, width, height, flags
    glm::vec4 misc;         // scene radius, relative epsilon
    glm::mat4 invViewProj;  // camera clip -> camera-relative world (32 spp footprints)
    glm::vec4 layer{0.0f, 0.0f, 0.0f, 1.0f};  // view-depth range, layer, layer count
};
static_assert(sizeof(IzbPush) <= 128, "push constants are limited to 128 bytes");

// The routing of pixels to layers (izb_layers.glsl's Route block, std430): a header, then
// (hot-spot reprojection) the samples per tile of layer 0's grid.
constexpr uint32_t kRouteSingle = 0, kRouteDepth = 1, kRouteHotspot = 2;  // IZB_ROUTE_*
struct IzbRouteHeader {
    glm::uvec4 info{kRouteSingle, 1, 0, 0};  // mode, layers, tile side (texels), tiles per row
    glm::vec4 splits[3]{};                   // depth: view depths d0 .. dN
    glm::uvec4 hot{0};                       // hot spot: samples that make a tile hot, hot tiles
};
static_assert(sizeof(IzbRouteHeader) == 80, "std430 layout of izb_layers.glsl's Route");

struct IzbCounters {
    uint32_t samplesInserted, fragments, texelRejects, nodeTests, unlinked, overflows,
        approxFallbacks, buildAtomics;
};

struct ListStats {  // mirrors izb_stats.comp
    uint32_t samples, nonEmpty, maxLength, pad;
    uint32_t histogram[16];
};

enum class Layout { Linked, Compact };
enum class Path { Hardware, Geometry, Bbox };

// One frame's shared inputs to the pass builders.
struct IzbFrame {
    graph::RenderGraph& graph;
    IzbPush pc;
    graph::Handle xform;  // LightXform buffer (host-written or fitted on the GPU)
    render::GBuffer gbuffer;
    graph::Handle lut;  // 32 spp: the coverage table (izb_coverage_lut.h); invalid at 1 spp
    // Layers (fit = cascades, hot-spot reprojection): one grid each, xform holding `layers`
    // consecutive LightXform and each per-texel buffer `layers` grids; route says which layer
    // each pixel belongs to (IzbRouteHeader; with one grid: mode single).
    uint32_t layers = 1;
    graph::Handle route;
    // The push constants of a pass over layer l's texels (the statistics).
    IzbPush layerPush(uint32_t l) const {
        IzbPush p = pc;
        p.layer = glm::vec4(0.0f, 0.0f, float(l), float(layers));
        return p;
    }
    VkDeviceSize texelBytes() const { return VkDeviceSize(grid()) * grid() * 4; }
    uint32_t grid() const { return pc.size.x; }
    uint32_t width() const { return pc.size.y; }
    uint32_t height() const { return pc.size.z; }
};

// The lists after the build. linked: head = list heads, nodes = next pointers;
// compact: head = offsets (grid^2 + 1, exclusive prefix sum), nodes = IzbNode array.
struct Lists {
    graph::Handle head, nodes, maxDepth, shadowed, counters;
};

}  // namespace shadowlab::izb
