#include "framework/render/gbuffer_pass.h"
#include "framework/render/render_interface.h"

#include <array>

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"
#include "shaders/gbuffer_frag.h"
#include "shaders/gbuffer_frag_alpha.h"
#include "shaders/gbuffer_frag_alpha_color.h"
#include "shaders/gbuffer_frag_color.h"
#include "shaders/gbuffer_vert.h"

namespace shadowlab::render {

namespace {

constexpr VkDescriptorType kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

VkRenderingAttachmentInfo colorAttachment(VkImageView view) {
    VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    a.imageView = view;
    a.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
    return a;
}

gpu::Pipeline buildPipeline(gpu::Device& device, std::span<const uint32_t> fragment) {
    return gpu::GraphicsPipelineBuilder(device)
        .vertex(kGbufferVertSpv)
        .fragment(fragment)
        .vertexInput(sizeof(Vertex), {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12}})
        .colorFormats({kPositionFormat, kNormalFormat, kNormalFormat, kAlbedoFormat})
        .depthFormat(kDepthFormat)
        .depthTest(true, true, VK_COMPARE_OP_LESS)
        .pushConstantBytes(sizeof(GBufferPush))
        .build();
}

}  // namespace

SceneBuffers importScene(graph::RenderGraph& graph, const GpuScene& scene) {
    SceneBuffers b;
    b.vertices = graph.importBuffer("scene.vertices", {scene.vertices().size()},
                                    {scene.vertices().handle(), scene.vertices().usage()});
    b.indices = graph.importBuffer("scene.indices", {scene.indices().size()},
                                   {scene.indices().handle(), scene.indices().usage()});
    if (const GpuAlpha* a = scene.alpha()) {
        auto import = [&](const char* name, const gpu::Buffer& buffer) {
            return graph.importBuffer(name, {buffer.size()}, {buffer.handle(), buffer.usage()});
        };
        b.alphaMaterials = import("scene.alphaMaterials", a->materials());
        b.alphaTexels = import("scene.alphaTexels", a->texels());
        b.alphaVertices = import("scene.alphaVertices", a->vertices());
    }
    if (const GpuColor* c = scene.color()) {
        auto import = [&](const char* name, const gpu::Buffer& buffer) {
            return graph.importBuffer(name, {buffer.size()}, {buffer.handle(), buffer.usage()});
        };
        b.colorMaterials = import("scene.colorMaterials", c->materials());
        b.colorTexels = import("scene.colorTexels", c->texels());
        b.colorUvs = import("scene.colorUvs", c->uvs());
    }
    return b;
}

GBufferPass::GBufferPass(gpu::Device& device) : m_device(device) {
    pipeline(false, false);  // the plain one always: most scenes draw nothing else
}

const gpu::Pipeline& GBufferPass::pipeline(bool alphaTest, bool colorTexture) const {
    std::optional<gpu::Pipeline>& p = m_pipelines[(alphaTest ? 1 : 0) | (colorTexture ? 2 : 0)];
    if (!p) {
        const std::span<const uint32_t> spv =
            alphaTest ? (colorTexture ? std::span<const uint32_t>(kGbufferFragAlphaColorSpv)
                                      : std::span<const uint32_t>(kGbufferFragAlphaSpv))
                      : (colorTexture ? std::span<const uint32_t>(kGbufferFragColorSpv)
                                      : std::span<const uint32_t>(kGbufferFragSpv));
        p = buildPipeline(m_device, spv);
    }
    return *p;
}

GBuffer GBufferPass::add(graph::RenderGraph& graph, const GpuScene& scene,
                         const SceneBuffers& buffers, const FrameView& view) const {
    using graph::Usage;
    GBuffer g;
    uint32_t w = view.width, h = view.height;
    g.depth = graph.createImage("gbuffer.depth", {w, h, 1, kDepthFormat});
    g.position = graph.createImage("gbuffer.position", {w, h, 1, kPositionFormat});
    g.normal = graph.createImage("gbuffer.normal", {w, h, 1, kNormalFormat});
    g.geoNormal = graph.createImage("gbuffer.geoNormal", {w, h, 1, kNormalFormat});
    g.albedo = graph.createImage("gbuffer.albedo", {w, h, 1, kAlbedoFormat});
    return graph::addTypedPass<GBuffer>(
        graph, "gbuffer", graph::PassKind::Graphics,
        [&](graph::PassBuilder& b, GBuffer& out) {
            b.read(buffers.vertices, Usage::Vertex);
            b.read(buffers.indices, Usage::Index);
            b.read(buffers.vertices, Usage::Storage);
            b.read(buffers.indices, Usage::Storage);
            if (buffers.hasAlpha())
                for (graph::BufferHandle h :
                     {buffers.alphaMaterials, buffers.alphaTexels, buffers.alphaVertices})
                    b.read(h, Usage::Storage);
            if (buffers.hasColor())
                for (graph::BufferHandle h :
                     {buffers.colorMaterials, buffers.colorTexels, buffers.colorUvs})
                    b.read(h, Usage::Storage);
            out.depth = b.write(g.depth, Usage::DepthAttachment, graph::Contents::Discard);
            out.position = b.write(g.position, Usage::ColorAttachment, graph::Contents::Discard);
            out.normal = b.write(g.normal, Usage::ColorAttachment, graph::Contents::Discard);
            out.geoNormal = b.write(g.geoNormal, Usage::ColorAttachment, graph::Contents::Discard);
            out.albedo = b.write(g.albedo, Usage::ColorAttachment, graph::Contents::Discard);
        },
        [this, &scene, view, buffers](const GBuffer& out, graph::PassContext& ctx) {
            VkCommandBuffer cmd = ctx.commandBuffer();
            std::array<VkRenderingAttachmentInfo, 4> colors = {
                colorAttachment(ctx.imageView(out.position)),
                colorAttachment(ctx.imageView(out.normal)),
                colorAttachment(ctx.imageView(out.geoNormal)),
                colorAttachment(ctx.imageView(out.albedo))};
            VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            depth.imageView = ctx.imageView(out.depth);
            depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
            depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
            depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            depth.clearValue.depthStencil = {1.0f, 0};
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {view.width, view.height}};
            ri.layerCount = 1;
            ri.colorAttachmentCount = static_cast<uint32_t>(colors.size());
            ri.pColorAttachments = colors.data();
            ri.pDepthAttachment = &depth;
            vkCmdBeginRendering(cmd, &ri);
            VkViewport vp{0.0f, 0.0f, float(view.width), float(view.height), 0.0f, 1.0f};
            VkRect2D scissor{{0, 0}, {view.width, view.height}};
            vkCmdSetViewport(cmd, 0, 1, &vp);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            // The draws' pipeline: the bound one changes only between opaque and alpha-tested.
            const gpu::Pipeline* bound = nullptr;
            auto use = [&](const gpu::Pipeline& p) {
                if (bound == &p) return;
                bound = &p;
                p.bind(cmd);
                p.pushBuffer(cmd, 0, kSsbo, ctx.buffer(buffers.vertices));
                p.pushBuffer(cmd, 1, kSsbo, ctx.buffer(buffers.indices));
                if (p.declares(2)) {
                    p.pushBuffer(cmd, 2, kSsbo, ctx.buffer(buffers.alphaMaterials));
                    p.pushBuffer(cmd, 3, kSsbo, ctx.buffer(buffers.alphaTexels));
                    p.pushBuffer(cmd, 4, kSsbo, ctx.buffer(buffers.alphaVertices));
                }
                if (p.declares(5)) {
                    p.pushBuffer(cmd, 5, kSsbo, ctx.buffer(buffers.colorMaterials));
                    p.pushBuffer(cmd, 6, kSsbo, ctx.buffer(buffers.colorTexels));
                    p.pushBuffer(cmd, 7, kSsbo, ctx.buffer(buffers.colorUvs));
                }
            };
            VkDeviceSize zero = 0;
            VkBuffer vb = ctx.buffer(buffers.vertices);
            vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
            vkCmdBindIndexBuffer(cmd, ctx.buffer(buffers.indices), 0, VK_INDEX_TYPE_UINT32);
            const auto& materials = scene.scene().materials;
            for (const DrawRange& d : scene.draws()) {
                GBufferPush pc{};
                pc.viewProj = view.viewProj;
                pc.sceneOffset = glm::vec4(view.sceneOffset, 0.0f);
                pc.forward = glm::vec4(glm::normalize(view.camera.forward), 0.0f);
                glm::vec3 color = d.material < materials.size() ? materials[d.material].baseColor
                                                                : glm::vec3(0.8f);
                pc.baseColor = glm::vec4(color, 1.0f);
                pc.firstIndex = d.firstIndex;
                pc.vertexOffset = d.vertexOffset;
                pc.material = d.material;
                const gpu::Pipeline& p =
                    pipeline(d.alphaTested && buffers.hasAlpha(), buffers.hasColor());
                use(p);
                p.pushConstants(cmd, &pc, sizeof pc);
                vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, d.vertexOffset, 0);
            }
            vkCmdEndRendering(cmd);
        });
}

}  // namespace shadowlab::render
