// Frustum-traced irregular z-buffer at 1 sample per pixel (Wyman, Hoetzlein, Lefohn 2015/2016):
// fit -> build (linked lists, implicit node index) -> culling prepass -> conservative
// light-space traversal -> resolve. See ../shared/research/paper.md sections 2-5.

#include <algorithm>
#include <cmath>

#include "framework/gpu/device.h"
#include "framework/gpu/resources.h"
#include "framework/graph/typed_pass.h"
#include "framework/render/bounds_pass.h"
#include "framework/render/readback.h"
#include "framework/render/shade_pass.h"
#include "framework/shadow/registry.h"
#include "framework/view/light_space.h"
#include "shaders/izb_build_comp.h"
#include "shaders/izb_cull_frag.h"
#include "shaders/izb_cull_vert.h"
#include "shaders/izb_fit_comp.h"
#include "shaders/izb_resolve_comp.h"
#include "shaders/izb_stats_comp.h"
#include "shaders/izb_traverse_frag.h"
#include "shaders/izb_traverse_geom.h"
#include "shaders/izb_traverse_tri_geom.h"
#include "shaders/izb_traverse_vert.h"

namespace shadowlab::izb {

namespace {

using graph::Usage;
using shadow::ParamDecl;

constexpr uint32_t kFlagNlCull = 1u;  // mirrors izb_common.glsl
constexpr uint32_t kFlagEarlyOut = 2u;
constexpr uint32_t kFlagExpand = 4u;
constexpr uint32_t kFlagExactTexel = 8u;
constexpr VkFormat kLightDepthFormat = VK_FORMAT_D32_SFLOAT;

struct LightXform {  // mirrors izb_common.glsl (std430)
    glm::mat4 viewProj;
    glm::vec4 light;
    glm::vec4 spot;
};

struct ListStats {  // mirrors izb_stats.comp
    uint32_t samples, nonEmpty, maxLength, pad;
    uint32_t histogram[16];
};

struct IzbPush {  // mirrors izb_common.glsl
    glm::vec4 sceneOffset;
    glm::uvec4 size;
    glm::vec4 misc;
};

// About one light texel per eye pixel (the paper's 1400^2-2500^2 at 1080p), in steps of 64.
uint32_t autoGrid(uint32_t width, uint32_t height) {
    double side = std::sqrt(double(width) * height);
    return uint32_t(std::clamp(std::ceil(side / 64.0) * 64.0, 64.0, 8192.0));
}

class IzbTechnique final : public shadow::ShadowTechnique {
  public:
    IzbTechnique(gpu::Device& device, const shadow::ParamSet& p)
        : m_device(device),
          m_gridParam(uint32_t(p.getInt("grid"))),
          m_fitSamples(p.getEnum("fit") == "samples"),
          m_cull(p.getBool("cull")),
          m_nlCull(p.getBool("nlcull")),
          m_earlyOut(p.getBool("earlyout")),
          m_stats(p.getBool("stats")),
          m_path(p.getEnum("conservative")),
          m_bounds(device) {
        if (!device.features().geometryShader || !device.features().fragmentStoresAndAtomics ||
            !device.features().storageImageExtendedFormats || !device.features().depthClamp) {
            throw std::runtime_error(
                "izb needs geometry shaders, fragment stores and atomics, r16f storage "
                "images and depth clamp; device '" +
                device.info().name + "' lacks one");
        }
        // Checked before anything is created: a throwing constructor runs no destructor.
        if (m_path == "auto")
            m_path = device.features().conservativeRasterization ? "hardware" : "geometry";
        if (m_path == "hardware" && !device.features().conservativeRasterization) {
            throw std::runtime_error(
                "izb.conservative=hardware needs VK_EXT_conservative_rasterization, which device "
                "'" +
                device.info().name + "' lacks (use auto, geometry or bbox)");
        }
        m_sampler = gpu::createNearestSampler(device);
        using B = gpu::Binding;
        constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        constexpr auto kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        constexpr auto kAll = VK_SHADER_STAGE_ALL;
        B build[] = {{0, kSsbo, kAll}, {1, kTex, kAll},  {2, kTex, kAll}, {3, kSsbo, kAll},
                     {4, kSsbo, kAll}, {5, kSsbo, kAll}, {6, kSsbo, kAll}};
        m_build = gpu::createComputePipeline(device, kIzbBuildCompSpv, build, sizeof(IzbPush));
        B fit[] = {{0, kSsbo, kAll}, {1, kSsbo, kAll}, {2, kSsbo, kAll}};
        m_fit = gpu::createComputePipeline(device, kIzbFitCompSpv, fit, sizeof(IzbPush));
        B statsB[] = {{0, kSsbo, kAll}, {1, kSsbo, kAll}, {2, kSsbo, kAll}};
        m_statsPipe = gpu::createComputePipeline(device, kIzbStatsCompSpv, statsB, sizeof(IzbPush));
        m_statsHost = gpu::Buffer(device, sizeof(ListStats), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  gpu::MemoryUse::Readback);
        B resolve[] = {{0, kSsbo, kAll}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kAll}};
        m_resolve =
            gpu::createComputePipeline(device, kIzbResolveCompSpv, resolve, sizeof(IzbPush));
        m_cullPipe = gpu::GraphicsPipelineBuilder(device)
                         .vertex(kIzbCullVertSpv)
                         .fragment(kIzbCullFragSpv)
                         .depthFormat(kLightDepthFormat)
                         .depthTest(true, true, VK_COMPARE_OP_ALWAYS)
                         .bindings({{0, kSsbo, kAll}})
                         .pushConstantBytes(sizeof(IzbPush))
                         .build();
        // Test only (no writes): a fragment survives when the triangle's nearest depth is
        // less than the texel's farthest sample depth (empty texels hold 0: never).
        m_traverse =
            gpu::GraphicsPipelineBuilder(device)
                .vertex(kIzbTraverseVertSpv)
                .geometry(m_path == "bbox" ? std::span<const uint32_t>(kIzbTraverseGeomSpv)
                                           : std::span<const uint32_t>(kIzbTraverseTriGeomSpv))
                .fragment(kIzbTraverseFragSpv)
                .vertexInput(sizeof(render::Vertex), {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}})
                .depthFormat(kLightDepthFormat)
                .depthTest(true, false, VK_COMPARE_OP_LESS)
                .depthClamp(true)
                .conservative(m_path == "hardware")
                .bindings({{0, kSsbo, kAll},
                           {1, kTex, kAll},
                           {2, kSsbo, kAll},
                           {3, kSsbo, kAll},
                           {4, kSsbo, kAll},
                           {5, kTex, kAll}})
                .pushConstantBytes(sizeof(IzbPush))
                .build();
        m_base = gpu::Buffer(device, sizeof(LightXform), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                             gpu::MemoryUse::Upload);
    }

    ~IzbTechnique() override { vkDestroySampler(m_device.handle(), m_sampler, nullptr); }

    shadow::TechniqueOutput addPasses(shadow::FrameContext& ctx) override;

    uint64_t persistentBytes() const override { return m_base.size() + m_statsHost.size(); }
    std::map<std::string, double> counters() const override;

  private:
    LightXform hostXform(const shadow::FrameContext& ctx, bool viewOnly) const;

    gpu::Device& m_device;
    uint32_t m_gridParam;
    bool m_fitSamples, m_cull, m_nlCull, m_earlyOut, m_stats;
    std::string m_path;  // conservative path actually used: hardware, geometry or bbox
    uint32_t m_grid = 0;
    render::BoundsPass m_bounds;
    VkSampler m_sampler = VK_NULL_HANDLE;
    gpu::Pipeline m_build, m_fit, m_resolve, m_cullPipe, m_traverse, m_statsPipe;
    gpu::Buffer m_statsHost;  // read back each frame when izb.stats is on
    gpu::Buffer m_base;  // host-written light transform (fit = scene) or light view (fit = samples)
};

std::map<std::string, double> IzbTechnique::counters() const {
    std::map<std::string, double> c{{"grid", double(m_grid)},
                                    {"conservative_hardware", m_path == "hardware" ? 1.0 : 0.0},
                                    {"conservative_geometry", m_path == "geometry" ? 1.0 : 0.0}};
    if (!m_stats) return c;
    ListStats s;
    m_statsHost.download(&s, sizeof s);
    c["samples_inserted"] = s.samples;
    c["nonempty_texels"] = s.nonEmpty;
    c["max_list_length"] = s.maxLength;
    c["mean_list_length"] =
        s.nonEmpty ? double(s.samples) / s.nonEmpty : 0.0;  // over non-empty texels
    for (int b = 0; b < 16; ++b)
        if (s.histogram[b]) c["lists_len_" + std::to_string(1u << b) + "+"] = s.histogram[b];
    return c;
}

LightXform IzbTechnique::hostXform(const shadow::FrameContext& ctx, bool viewOnly) const {
    const view::Light& light = ctx.view.light;
    const view::Camera& cam = ctx.view.camera;
    LightXform x{};
    scene::Bounds local = ctx.scene.scene().bounds();
    view::Box box;
    box.extend(local.min + ctx.view.sceneOffset);
    box.extend(local.max + ctx.view.sceneOffset);
    view::LightSpace ls = view::fitLight(light, cam.position, box);
    x.viewProj = viewOnly ? ls.view : ls.viewProj;
    if (light.type == view::LightType::Directional) {
        x.light = glm::vec4(glm::normalize(light.direction), 0.0f);
    } else {
        x.light = glm::vec4(glm::vec3(light.position - cam.position), 1.0f);
        x.spot = glm::vec4(glm::normalize(light.direction), light.coneAngle);
    }
    return x;
}

shadow::TechniqueOutput IzbTechnique::addPasses(shadow::FrameContext& ctx) {
    const uint32_t w = ctx.view.width, h = ctx.view.height;
    m_grid = m_gridParam ? m_gridParam : autoGrid(w, h);
    const uint32_t grid = m_grid;
    const VkDeviceSize gridBytes = VkDeviceSize(grid) * grid * 4;
    const VkDeviceSize limit = m_device.features().maxStorageBufferRange;
    if (gridBytes > limit) {
        throw std::runtime_error("izb.grid=" + std::to_string(grid) + " needs a " +
                                 std::to_string(gridBytes >> 20) +
                                 " MiB list-head buffer, over the device's " +
                                 std::to_string(limit >> 20) + " MiB storage-buffer limit");
    }
    // Samples fitting is directional only: a spot light's cone already is its frustum.
    bool fitSamples = m_fitSamples && ctx.view.light.type == view::LightType::Directional;
    LightXform base = hostXform(ctx, fitSamples);
    m_base.upload(&base, sizeof base);

    IzbPush pc{};
    pc.sceneOffset = glm::vec4(ctx.view.sceneOffset, 0.0f);
    pc.size = glm::uvec4(grid, w, h,
                         (m_nlCull ? kFlagNlCull : 0u) | (m_earlyOut ? kFlagEarlyOut : 0u) |
                             (m_path == "geometry" ? kFlagExpand : 0u) | kFlagExactTexel);
    scene::Bounds local = ctx.scene.scene().bounds();
    pc.misc = glm::vec4(glm::length(glm::max(glm::abs(local.min), glm::abs(local.max))), 0, 0, 0);

    graph::RenderGraph& g = ctx.graph;
    graph::Handle baseH =
        g.importBuffer("izb.base", {m_base.size()}, {m_base.handle(), m_base.usage()});
    graph::Handle xform = baseH;
    if (fitSamples) {
        graph::Handle bounds = m_bounds.add(g, ctx.gbuffer.position, base.viewProj, "izb.bounds");
        struct FitData {
            graph::Handle xform;
        };
        graph::Handle fitted = g.createBuffer("izb.xform", {sizeof(LightXform)});
        xform =
            graph::addTypedPass<FitData>(
                g, "izb.fit", graph::PassKind::Compute,
                [&](graph::PassBuilder& b, FitData& d) {
                    b.read(bounds, Usage::Storage);
                    b.read(baseH, Usage::Storage);
                    d.xform = b.write(fitted, Usage::Storage, true);
                },
                [this, bounds, baseH, pc](const FitData& d, graph::PassContext& c) {
                    VkCommandBuffer cmd = c.commandBuffer();
                    m_fit.bind(cmd);
                    m_fit.pushBuffer(cmd, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, c.buffer(bounds));
                    m_fit.pushBuffer(cmd, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, c.buffer(d.xform));
                    m_fit.pushBuffer(cmd, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, c.buffer(baseH));
                    m_fit.pushConstants(cmd, &pc, sizeof pc);
                    vkCmdDispatch(cmd, 1, 1, 1);
                })
                .xform;
    }

    struct Lists {
        graph::Handle head, maxDepth, next, shadowed;
    };
    const Lists& cleared = graph::addTypedPass<Lists>(
        g, "izb.clear", graph::PassKind::Transfer,
        [&](graph::PassBuilder& b, Lists& d) {
            d.head = b.write(g.createBuffer("izb.head", {gridBytes}), Usage::TransferDst, true);
            d.maxDepth =
                b.write(g.createBuffer("izb.maxDepth", {gridBytes}), Usage::TransferDst, true);
        },
        [](const Lists& d, graph::PassContext& c) {
            vkCmdFillBuffer(c.commandBuffer(), c.buffer(d.head), 0, VK_WHOLE_SIZE,
                            0u);  // 0 = empty list
            vkCmdFillBuffer(c.commandBuffer(), c.buffer(d.maxDepth), 0, VK_WHOLE_SIZE, 0u);
        });
    Lists lists = cleared;

    const VkDeviceSize pixelBytes = VkDeviceSize(w) * h * 4;
    const Lists& built = graph::addTypedPass<Lists>(
        g, "izb.build", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, Lists& d) {
            b.read(xform, Usage::Storage);
            b.read(ctx.gbuffer.position, Usage::Sampled);
            b.read(ctx.gbuffer.geoNormal, Usage::Sampled);
            d.head = b.write(lists.head, Usage::Storage);
            d.maxDepth = b.write(lists.maxDepth, Usage::Storage);
            d.next = b.write(g.createBuffer("izb.next", {pixelBytes}), Usage::Storage, true);
            d.shadowed =
                b.write(g.createBuffer("izb.shadowed", {pixelBytes}), Usage::Storage, true);
        },
        [this, xform, gb = ctx.gbuffer, pc](const Lists& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            constexpr auto kRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
            constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            m_build.bind(cmd);
            m_build.pushBuffer(cmd, 0, kSsbo, c.buffer(xform));
            m_build.pushImage(cmd, 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                              c.imageView(gb.position), kRead, m_sampler);
            m_build.pushImage(cmd, 2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                              c.imageView(gb.geoNormal), kRead, m_sampler);
            m_build.pushBuffer(cmd, 3, kSsbo, c.buffer(d.head));
            m_build.pushBuffer(cmd, 4, kSsbo, c.buffer(d.next));
            m_build.pushBuffer(cmd, 5, kSsbo, c.buffer(d.maxDepth));
            m_build.pushBuffer(cmd, 6, kSsbo, c.buffer(d.shadowed));
            m_build.pushConstants(cmd, &pc, sizeof pc);
            vkCmdDispatch(cmd, gpu::groupCount(pc.size.y, 8), gpu::groupCount(pc.size.z, 8), 1);
        });
    lists = built;

    if (m_stats) {
        // Before the traversal, which unlinks shadowed samples from the lists.
        struct StatsData {
            graph::Handle stats;
        };
        graph::Handle statsBuf = g.createBuffer("izb.stats", {sizeof(ListStats)});
        const StatsData& zero = graph::addTypedPass<StatsData>(
            g, "izb.stats.clear", graph::PassKind::Transfer,
            [&](graph::PassBuilder& b, StatsData& d) {
                d.stats = b.write(statsBuf, Usage::TransferDst, true);
            },
            [](const StatsData& d, graph::PassContext& c) {
                vkCmdFillBuffer(c.commandBuffer(), c.buffer(d.stats), 0, VK_WHOLE_SIZE, 0u);
            });
        graph::Handle zeroed = zero.stats;
        graph::Handle counted =
            graph::addTypedPass<StatsData>(
                g, "izb.stats", graph::PassKind::Compute,
                [&](graph::PassBuilder& b, StatsData& d) {
                    b.read(lists.head, Usage::Storage);
                    b.read(lists.next, Usage::Storage);
                    d.stats = b.write(zeroed, Usage::Storage);
                },
                [this, head = lists.head, next = lists.next, pc](const StatsData& d,
                                                                 graph::PassContext& c) {
                    VkCommandBuffer cmd = c.commandBuffer();
                    constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
                    m_statsPipe.bind(cmd);
                    m_statsPipe.pushBuffer(cmd, 0, kSsbo, c.buffer(head));
                    m_statsPipe.pushBuffer(cmd, 1, kSsbo, c.buffer(next));
                    m_statsPipe.pushBuffer(cmd, 2, kSsbo, c.buffer(d.stats));
                    m_statsPipe.pushConstants(cmd, &pc, sizeof pc);
                    vkCmdDispatch(cmd, gpu::groupCount(pc.size.x * pc.size.x, 64), 1, 1);
                })
                .stats;
        render::addBufferReadback(g, counted, m_statsHost);
    }

    // Culling prepass: farthest sample depth per texel; switched off, the depth buffer is
    // cleared to 1 so every traversal fragment passes (same visibility, more work).
    struct DepthData {
        graph::Handle depth;
    };
    bool cull = m_cull;
    graph::Handle lightDepth =
        graph::addTypedPass<DepthData>(
            g, "izb.cull", graph::PassKind::Graphics,
            [&](graph::PassBuilder& b, DepthData& d) {
                if (cull) b.read(lists.maxDepth, Usage::Storage);
                d.depth =
                    b.write(g.createImage("izb.lightDepth", {grid, grid, 1, kLightDepthFormat}),
                            Usage::DepthAttachment, true);
            },
            [this, cull, maxDepth = lists.maxDepth, pc](const DepthData& d, graph::PassContext& c) {
                VkCommandBuffer cmd = c.commandBuffer();
                VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
                depth.imageView = c.imageView(d.depth);
                depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
                depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
                depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
                depth.clearValue.depthStencil = {1.0f, 0};
                VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
                ri.renderArea = {{0, 0}, {pc.size.x, pc.size.x}};
                ri.layerCount = 1;
                ri.pDepthAttachment = &depth;
                vkCmdBeginRendering(cmd, &ri);
                if (cull) {
                    VkViewport vp{0, 0, float(pc.size.x), float(pc.size.x), 0, 1};
                    VkRect2D sc{{0, 0}, {pc.size.x, pc.size.x}};
                    vkCmdSetViewport(cmd, 0, 1, &vp);
                    vkCmdSetScissor(cmd, 0, 1, &sc);
                    m_cullPipe.bind(cmd);
                    m_cullPipe.pushBuffer(cmd, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                          c.buffer(maxDepth));
                    m_cullPipe.pushConstants(cmd, &pc, sizeof pc);
                    vkCmdDraw(cmd, 3, 1, 0, 0);
                }
                vkCmdEndRendering(cmd);
            })
            .depth;

    const Lists& traversed = graph::addTypedPass<Lists>(
        g, "izb.traverse", graph::PassKind::Graphics,
        [&](graph::PassBuilder& b, Lists& d) {
            b.read(xform, Usage::Storage);
            b.read(ctx.gbuffer.position, Usage::Sampled);
            b.read(ctx.gbuffer.geoNormal, Usage::Sampled);
            b.read(ctx.sceneBuffers.vertices, Usage::Vertex);
            b.read(ctx.sceneBuffers.indices, Usage::Index);
            b.read(lightDepth, Usage::DepthAttachment);
            d.head = b.write(lists.head, Usage::Storage);
            d.next = b.write(lists.next, Usage::Storage);
            d.shadowed = b.write(lists.shadowed, Usage::Storage);
        },
        [this, xform, lightDepth, gb = ctx.gbuffer, sb = ctx.sceneBuffers, &scene = ctx.scene, pc](
            const Lists& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            depth.imageView = c.imageView(lightDepth);
            depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
            depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
            depth.storeOp = VK_ATTACHMENT_STORE_OP_NONE;
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {pc.size.x, pc.size.x}};
            ri.layerCount = 1;
            ri.pDepthAttachment = &depth;
            vkCmdBeginRendering(cmd, &ri);
            VkViewport vp{0, 0, float(pc.size.x), float(pc.size.x), 0, 1};
            VkRect2D sc{{0, 0}, {pc.size.x, pc.size.x}};
            vkCmdSetViewport(cmd, 0, 1, &vp);
            vkCmdSetScissor(cmd, 0, 1, &sc);
            constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            m_traverse.bind(cmd);
            m_traverse.pushBuffer(cmd, 0, kSsbo, c.buffer(xform));
            m_traverse.pushImage(cmd, 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                 c.imageView(gb.position), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                 m_sampler);
            m_traverse.pushBuffer(cmd, 2, kSsbo, c.buffer(d.head));
            m_traverse.pushBuffer(cmd, 3, kSsbo, c.buffer(d.next));
            m_traverse.pushBuffer(cmd, 4, kSsbo, c.buffer(d.shadowed));
            m_traverse.pushImage(cmd, 5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                 c.imageView(gb.geoNormal),
                                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, m_sampler);
            m_traverse.pushConstants(cmd, &pc, sizeof pc);
            VkDeviceSize zero = 0;
            VkBuffer vb = c.buffer(sb.vertices);
            vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
            vkCmdBindIndexBuffer(cmd, c.buffer(sb.indices), 0, VK_INDEX_TYPE_UINT32);
            for (const render::DrawRange& r : scene.draws())
                vkCmdDrawIndexed(cmd, r.indexCount, 1, r.firstIndex, r.vertexOffset, 0);
            vkCmdEndRendering(cmd);
        });

    struct VisData {
        graph::Handle vis;
    };
    graph::Handle shadowed = traversed.shadowed;
    graph::Handle vis =
        graph::addTypedPass<VisData>(
            g, "izb.resolve", graph::PassKind::Compute,
            [&](graph::PassBuilder& b, VisData& d) {
                b.read(shadowed, Usage::Storage);
                d.vis =
                    b.write(g.createImage("visibility/izb", {w, h, 1, render::kVisibilityFormat}),
                            Usage::Storage, true);
            },
            [this, shadowed, pc](const VisData& d, graph::PassContext& c) {
                VkCommandBuffer cmd = c.commandBuffer();
                m_resolve.bind(cmd);
                m_resolve.pushBuffer(cmd, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, c.buffer(shadowed));
                m_resolve.pushImage(cmd, 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, c.imageView(d.vis),
                                    VK_IMAGE_LAYOUT_GENERAL);
                m_resolve.pushConstants(cmd, &pc, sizeof pc);
                vkCmdDispatch(cmd, gpu::groupCount(pc.size.y, 8), gpu::groupCount(pc.size.z, 8), 1);
            })
            .vis;
    return {vis, {}};
}

const shadow::TechniqueInfo kIzb{
    "izb",
    "frustum-traced irregular z-buffer, 1 sample per pixel (Wyman et al. 2015/2016)",
    {
        ParamDecl::resolution("grid", 0, 64, 8192,
                              "light-space grid resolution; auto = about one texel per eye pixel"),
        ParamDecl::choice(
            "fit", "samples", {"scene", "samples"},
            "light frustum fitted to the scene bounds, or on the GPU to the visible samples "
            "(directional lights; spot lights use their cone)"),
        ParamDecl::boolean("cull", true,
                           "light-space culling prepass (farthest sample depth per texel)"),
        ParamDecl::boolean("nlcull", true, "skip inserting samples that face away from the light"),
        ParamDecl::boolean("earlyout", true, "unlink a sample from its list once it is shadowed"),
        ParamDecl::choice(
            "conservative", "auto", {"auto", "hardware", "geometry", "bbox"},
            "conservative light-space raster: hardware (VK_EXT_conservative_rasterization), "
            "geometry (triangles expanded in a geometry shader), bbox (texel bounding box); all "
            "with an exact texel-overlap test; auto = hardware when the device has it",
            true),
        ParamDecl::boolean(
            "stats", false,
            "list-length statistics (samples inserted, mean/max length, histogram): an extra "
            "pass that walks every list, costly on lavapipe"),
    },
    [](gpu::Device& device, const shadow::ParamSet& p) {
        return std::make_unique<IzbTechnique>(device, p);
    }};
SHADOWLAB_REGISTER_TECHNIQUE(kIzb);

}  // namespace

}  // namespace shadowlab::izb
