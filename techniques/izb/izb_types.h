#pragma once
// The IZB shader interface on the host (izb_interface.h, one source with the shaders) and the
// technique's configuration, shared by the files that add the technique's passes.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>
#include <glm/glm.hpp>

#include "framework/render/light_xform.h"
#include "framework/render/render_interface.h"
#include "techniques/izb/izb_interface.h"

#include "framework/graph/render_graph.h"
#include "framework/render/gbuffer_pass.h"

namespace shadowlab::izb {

// Flags in IzbPush::size.w (izb_interface.h's IZB_FLAG_*).
constexpr uint32_t kFlagNlCull = IZB_FLAG_NL_CULL;
constexpr uint32_t kFlagEarlyOut = IZB_FLAG_EARLY_OUT;
constexpr uint32_t kFlagExpand = IZB_FLAG_EXPAND;
constexpr uint32_t kFlagExactTexel = IZB_FLAG_EXACT_TEXEL;
constexpr uint32_t kFlagCount = IZB_FLAG_COUNT;
constexpr uint32_t kFlagCompact = IZB_FLAG_COMPACT;
constexpr uint32_t kFlagSpp32 = IZB_FLAG_SPP32;
constexpr uint32_t kFlagLut = IZB_FLAG_LUT;
constexpr uint32_t kFlagApprox = IZB_FLAG_APPROX;
constexpr uint32_t kFlagWork = IZB_FLAG_WORK;
constexpr uint32_t kFlagCull = IZB_FLAG_CULL;

constexpr VkFormat kLightDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kDebugFormat = VK_FORMAT_R32_SFLOAT;

using render::LightXform;  // framework/render/light_xform.glsl on the GPU side

// The descriptor types and layout every IZB pass builder binds with.
inline constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
inline constexpr auto kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
inline constexpr auto kImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
inline constexpr auto kRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

// The GLSL spellings izb_interface.h's members use (render_interface.h's).
namespace glsl = render::glsl;

struct IzbPush {
    using vec4 = glsl::vec4;
    using uvec4 = glsl::uvec4;
    using mat4 = glsl::mat4;
    IZB_PUSH_MEMBERS
};
static_assert(sizeof(IzbPush) <= 128, "push constants are limited to 128 bytes");

// The routing of pixels to layers (izb_layers.glsl's Route block, std430): a header, then
// (hot-spot reprojection) the samples per tile of layer 0's grid.
constexpr uint32_t kRouteSingle = IZB_ROUTE_SINGLE, kRouteDepth = IZB_ROUTE_DEPTH,
                   kRouteHotspot = IZB_ROUTE_HOTSPOT;
struct IzbRouteHeader {
    using vec4 = glsl::vec4;
    using uvec4 = glsl::uvec4;
    IZB_ROUTE_HEADER_MEMBERS
};
// One grid: mode single, one layer.
inline IzbRouteHeader singleRoute() {
    IzbRouteHeader r{};
    r.info = glm::uvec4(kRouteSingle, 1, 0, 0);
    return r;
}
static_assert(sizeof(IzbRouteHeader) == 80, "std430 layout of izb_layers.glsl's Route");

struct IzbCounters {
    using uint = glsl::uint;
    IZB_COUNTERS_MEMBERS
};

struct ListStats {
    using uint = glsl::uint;
    IZB_LIST_STATS_MEMBERS
};

// The parameters' enums, with their names (typed enums, framework/shadow/params.h).
enum class Layout { Linked, Compact };
constexpr std::array<std::pair<Layout, const char*>, 2> enumNames(Layout) {
    return {{{Layout::Linked, "linked"}, {Layout::Compact, "compact"}}};
}
enum class Fit { Scene, Samples, Cascades };
constexpr std::array<std::pair<Fit, const char*>, 3> enumNames(Fit) {
    return {{{Fit::Scene, "scene"}, {Fit::Samples, "samples"}, {Fit::Cascades, "cascades"}}};
}
enum class Coverage { Exact, Lut };
constexpr std::array<std::pair<Coverage, const char*>, 2> enumNames(Coverage) {
    return {{{Coverage::Exact, "exact"}, {Coverage::Lut, "lut"}}};
}
enum class Insertion { Exact, Approx };
constexpr std::array<std::pair<Insertion, const char*>, 2> enumNames(Insertion) {
    return {{{Insertion::Exact, "exact"}, {Insertion::Approx, "approx"}}};
}
// izb.alpha: how an alpha-tested triangle's holes are found (izb_alpha.glsl).
enum class AlphaTest { Exact, Fragment };
constexpr std::array<std::pair<AlphaTest, const char*>, 2> enumNames(AlphaTest) {
    return {{{AlphaTest::Exact, "exact"}, {AlphaTest::Fragment, "fragment"}}};
}
// izb.conservative: what was asked for; Path: what runs (auto resolved by the device).
enum class Conservative { Auto, Hardware, Geometry, Bbox };
constexpr std::array<std::pair<Conservative, const char*>, 4> enumNames(Conservative) {
    return {{{Conservative::Auto, "auto"},
             {Conservative::Hardware, "hardware"},
             {Conservative::Geometry, "geometry"},
             {Conservative::Bbox, "bbox"}}};
}
enum class Path { Hardware, Geometry, Bbox };
// izb.traverse: the conservative raster (izb.conservative's paths) or compute
// (izb_compute_traversal.h); auto resolved by the device.
enum class Traverse { Auto, Raster, Compute };
constexpr std::array<std::pair<Traverse, const char*>, 3> enumNames(Traverse) {
    return {
        {{Traverse::Auto, "auto"}, {Traverse::Raster, "raster"}, {Traverse::Compute, "compute"}}};
}

// One frame's shared inputs to the pass builders.
struct IzbFrame {
    graph::RenderGraph& graph;
    IzbPush pc;
    graph::BufferHandle xform;  // LightXform buffer (host-written or fitted on the GPU)
    render::GBuffer gbuffer;
    graph::BufferHandle lut;  // 32 spp: the coverage table (izb_coverage_lut.h); invalid at 1 spp
    // Layers (fit = cascades, hot-spot reprojection): one grid each, xform holding `layers`
    // consecutive LightXform and each per-texel buffer `layers` grids; route says which layer
    // each pixel belongs to (IzbRouteHeader; with one grid: mode single).
    uint32_t layers = 1;
    graph::BufferHandle route;
    VkDeviceSize poolNodes = 0;  // 32 spp: the node pool's size, nodes (izb_lists.h)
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
    graph::BufferHandle head, nodes, maxDepth, shadowed, counters;
};

}  // namespace shadowlab::izb
