#include "tests/graph/graph_test_util.h"

namespace shadowlab::graph::test {
namespace {

constexpr VkPipelineStageFlags kGraphicsShaders = VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                                                  VK_PIPELINE_STAGE_GEOMETRY_SHADER_BIT |
                                                  VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;

VkImageLayout layoutIn(const CompiledGraph& compiled, PassId pass, uint32_t resource) {
    const CompiledPass* p = findPass(compiled, pass);
    if (p == nullptr) return VK_IMAGE_LAYOUT_MAX_ENUM;
    for (const ImageLayoutInPass& l : p->layouts) {
        if (l.resource == resource) return l.layout;
    }
    return VK_IMAGE_LAYOUT_MAX_ENUM;
}

TEST(Barriers, ColorAttachmentThenSampledTransitionsLayouts) {
    RenderGraph graph;
    ImageHandle lit = graph.createImage("lit", colorDesc());
    ImageHandle backbuffer = graph.importImage(
        "backbuffer", colorDesc(),
        ImportedImage{VK_NULL_HANDLE, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT});
    const PassId shade =
        graph.addPass("shade", PassKind::Graphics,
                      [&](PassBuilder& b) {
                          lit = b.write(lit, Usage::ColorAttachment, graph::Contents::Discard);
                      },
                      {});
    const PassId tonemap = graph.addPass(
        "tonemap", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(lit, Usage::Sampled);
            backbuffer = b.write(backbuffer, Usage::ColorAttachment, graph::Contents::Discard);
        },
        {});
    graph.requestOutput(backbuffer);
    const CompiledGraph& compiled = graph.compile();
    ASSERT_EQ(executionOrder(compiled), (std::vector<PassId>{shade, tonemap}));

    // First use of a transient image: from UNDEFINED, nothing to wait for.
    std::vector<Barrier> first = barriersFor(compiled, shade, lit.resource);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].type, ResourceType::Image);
    EXPECT_EQ(first[0].oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(first[0].newLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(first[0].srcStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT});
    EXPECT_EQ(first[0].srcAccess, 0u);
    EXPECT_EQ(first[0].dstStage,
              VkPipelineStageFlags{VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT});
    EXPECT_EQ(first[0].dstAccess, VkAccessFlags{VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                                                VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});

    std::vector<Barrier> sample = barriersFor(compiled, tonemap, lit.resource);
    ASSERT_EQ(sample.size(), 1u);
    EXPECT_EQ(sample[0].oldLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(sample[0].newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(sample[0].srcStage,
              VkPipelineStageFlags{VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT});
    EXPECT_EQ(sample[0].srcAccess, VkAccessFlags{VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});
    EXPECT_EQ(sample[0].dstStage, kGraphicsShaders);
    EXPECT_EQ(sample[0].dstAccess, VkAccessFlags{VK_ACCESS_SHADER_READ_BIT});
    EXPECT_EQ(layoutIn(compiled, shade, lit.resource), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(layoutIn(compiled, tonemap, lit.resource), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);

    // The imported backbuffer: from its initial layout, conservatively after everything.
    std::vector<Barrier> bb = barriersFor(compiled, tonemap, backbuffer.resource);
    ASSERT_EQ(bb.size(), 1u);
    EXPECT_EQ(bb[0].oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(bb[0].newLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(bb[0].srcStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_ALL_COMMANDS_BIT});
    EXPECT_EQ(bb[0].srcAccess, VkAccessFlags{VK_ACCESS_MEMORY_WRITE_BIT});

    ASSERT_EQ(compiled.finalBarriers.size(), 1u);
    const Barrier& present = compiled.finalBarriers[0];
    EXPECT_EQ(present.resource, backbuffer.resource);
    EXPECT_EQ(present.oldLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(present.newLayout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    EXPECT_EQ(present.srcStage,
              VkPipelineStageFlags{VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT});
    EXPECT_EQ(present.srcAccess, VkAccessFlags{VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});
}

TEST(Barriers, StorageBufferReadAfterWriteBetweenComputePasses) {
    RenderGraph graph;
    BufferHandle tiles = graph.createBuffer("tiles", BufferDesc{4096});
    BufferHandle result = graph.importBuffer("result", BufferDesc{64},
                                             ImportedBuffer{VK_NULL_HANDLE, kAllBufferUsage});
    const PassId produce = graph.addPass(
        "produce", PassKind::Compute,
        [&](PassBuilder& b) { tiles = b.write(tiles, Usage::Storage, graph::Contents::Discard); },
        {});
    const PassId consume =
        graph.addPass("consume", PassKind::Compute,
                      [&](PassBuilder& b) {
                          b.read(tiles, Usage::Storage);
                          result = b.write(result, Usage::Storage, graph::Contents::Discard);
                      },
                      {});
    graph.requestOutput(result);
    const CompiledGraph& compiled = graph.compile();

    // A transient buffer's first use has nothing to wait for.
    EXPECT_TRUE(barriersFor(compiled, produce, tiles.resource).empty());
    std::vector<Barrier> raw = barriersFor(compiled, consume, tiles.resource);
    ASSERT_EQ(raw.size(), 1u);
    EXPECT_EQ(raw[0].type, ResourceType::Buffer);
    EXPECT_EQ(raw[0].srcStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT});
    EXPECT_EQ(raw[0].srcAccess, VkAccessFlags{VK_ACCESS_SHADER_WRITE_BIT});
    EXPECT_EQ(raw[0].dstStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT});
    EXPECT_EQ(raw[0].dstAccess, VkAccessFlags{VK_ACCESS_SHADER_READ_BIT});

    // The imported buffer waits for whatever the host did, and is handed back readable.
    std::vector<Barrier> in = barriersFor(compiled, consume, result.resource);
    ASSERT_EQ(in.size(), 1u);
    EXPECT_EQ(in[0].srcStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_ALL_COMMANDS_BIT});
    EXPECT_EQ(in[0].srcAccess, VkAccessFlags{VK_ACCESS_MEMORY_WRITE_BIT});
    ASSERT_EQ(compiled.finalBarriers.size(), 1u);
    EXPECT_EQ(compiled.finalBarriers[0].resource, result.resource);
    EXPECT_EQ(compiled.finalBarriers[0].type, ResourceType::Buffer);
    EXPECT_EQ(compiled.finalBarriers[0].srcStage,
              VkPipelineStageFlags{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT});
    EXPECT_EQ(compiled.finalBarriers[0].srcAccess, VkAccessFlags{VK_ACCESS_SHADER_WRITE_BIT});
    EXPECT_EQ(compiled.finalBarriers[0].dstStage,
              VkPipelineStageFlags{VK_PIPELINE_STAGE_ALL_COMMANDS_BIT});
    EXPECT_EQ(compiled.finalBarriers[0].dstAccess, VkAccessFlags{VK_ACCESS_MEMORY_READ_BIT});
}

TEST(Barriers, NoBarrierForReadAfterReadInTheSameScope) {
    RenderGraph graph;
    ImageHandle shadow = graph.createImage("shadow", colorDesc());
    const PassId render = graph.addPass("render", PassKind::Graphics,
                                        [&](PassBuilder& b) {
                                            shadow = b.write(shadow, Usage::ColorAttachment,
                                                             graph::Contents::Discard);
                                        },
                                        {});
    std::vector<PassId> readers;
    for (const char* name : {"light0", "light1", "light2"}) {
        readers.push_back(graph.addPass(name, PassKind::Graphics,
                                        [&](PassBuilder& b) {
                                            b.read(shadow, Usage::Sampled);
                                            b.sideEffect();
                                        },
                                        {}));
    }
    const PassId compute = graph.addPass("cs", PassKind::Compute,
                                         [&](PassBuilder& b) {
                                             b.read(shadow, Usage::Sampled);
                                             b.sideEffect();
                                         },
                                         {});
    const CompiledGraph& compiled = graph.compile();
    EXPECT_EQ(barriersFor(compiled, render, shadow.resource).size(), 1u);
    EXPECT_EQ(barriersFor(compiled, readers[0], shadow.resource).size(), 1u);
    EXPECT_TRUE(barriersFor(compiled, readers[1], shadow.resource).empty());
    EXPECT_TRUE(barriersFor(compiled, readers[2], shadow.resource).empty());
    // A read at a stage no earlier barrier made the write visible to still needs one, without a
    // layout change. It chains after light0's transition, whose second scope was the graphics
    // shader stages; the write is already available, so no source access.
    std::vector<Barrier> cs = barriersFor(compiled, compute, shadow.resource);
    ASSERT_EQ(cs.size(), 1u);
    EXPECT_EQ(cs[0].oldLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(cs[0].newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(cs[0].srcStage, kGraphicsShaders);
    EXPECT_EQ(cs[0].srcAccess, 0u);
    EXPECT_EQ(cs[0].dstStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT});
    EXPECT_EQ(cs[0].dstAccess, VkAccessFlags{VK_ACCESS_SHADER_READ_BIT});
}

TEST(Barriers, ImportedImageInitialAndFinalLayouts) {
    RenderGraph graph;
    const ImportedImage imported{VK_NULL_HANDLE, VK_NULL_HANDLE,
                                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kAllImageUsage};
    ImageHandle history = graph.importImage("history", colorDesc(), imported);
    ImportedImage untouched = imported;
    untouched.finalLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    ImageHandle keepLast = graph.importImage("keepLast", colorDesc(), untouched);
    const PassId sample = graph.addPass("sample", PassKind::Compute,
                                        [&](PassBuilder& b) {
                                            b.read(history, Usage::Sampled);
                                            keepLast = b.write(keepLast, Usage::Storage);
                                        },
                                        {});
    const PassId update =
        graph.addPass("update", PassKind::Compute,
                      [&](PassBuilder& b) { history = b.write(history, Usage::Storage); }, {});
    graph.requestOutput(history);
    graph.requestOutput(keepLast);
    const CompiledGraph& compiled = graph.compile();

    // Already in the right layout, but still waits for writes before the graph.
    std::vector<Barrier> in = barriersFor(compiled, sample, history.resource);
    ASSERT_EQ(in.size(), 1u);
    EXPECT_EQ(in[0].oldLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(in[0].newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(in[0].srcStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_ALL_COMMANDS_BIT});
    EXPECT_EQ(in[0].srcAccess, VkAccessFlags{VK_ACCESS_MEMORY_WRITE_BIT});
    EXPECT_EQ(in[0].dstStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT});

    std::vector<Barrier> war = barriersFor(compiled, update, history.resource);
    ASSERT_EQ(war.size(), 1u);
    EXPECT_EQ(war[0].oldLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(war[0].newLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(war[0].srcStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT});
    EXPECT_EQ(war[0].srcAccess, 0u);
    EXPECT_EQ(war[0].dstAccess,
              VkAccessFlags{VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT});

    // history goes back to its final layout; keepLast (final UNDEFINED) stays as it was left.
    ASSERT_EQ(compiled.finalBarriers.size(), 1u);
    EXPECT_EQ(compiled.finalBarriers[0].resource, history.resource);
    EXPECT_EQ(compiled.finalBarriers[0].oldLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(compiled.finalBarriers[0].newLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_EQ(compiled.finalBarriers[0].srcStage,
              VkPipelineStageFlags{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT});
    EXPECT_EQ(compiled.finalBarriers[0].srcAccess, VkAccessFlags{VK_ACCESS_SHADER_WRITE_BIT});
}

TEST(Barriers, ImportedImageAlreadyInFinalLayoutNeedsNoFinalBarrier) {
    RenderGraph graph;
    ImageHandle target =
        graph.importImage("target", colorDesc(),
                          ImportedImage{VK_NULL_HANDLE, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_UNDEFINED,
                                        VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kAllImageUsage});
    graph.addPass("draw", PassKind::Graphics,
                  [&](PassBuilder& b) {
                      target = b.write(target, Usage::ColorAttachment, graph::Contents::Discard);
                  },
                  {});
    graph.requestOutput(target);
    EXPECT_TRUE(graph.compile().finalBarriers.empty());
}

TEST(Barriers, WriteAfterReadWaitsForEveryReader) {
    RenderGraph graph;
    BufferHandle vertices = graph.createBuffer("vertices", BufferDesc{1024});
    const PassId fill =
        graph.addPass("fill", PassKind::Compute,
                      [&](PassBuilder& b) {
                          vertices = b.write(vertices, Usage::Storage, graph::Contents::Discard);
                      },
                      {});
    const PassId draw = graph.addPass("draw", PassKind::Graphics,
                                      [&](PassBuilder& b) {
                                          b.read(vertices, Usage::Vertex);
                                          b.sideEffect();
                                      },
                                      {});
    const PassId indirect = graph.addPass("indirect", PassKind::Compute,
                                          [&](PassBuilder& b) {
                                              b.read(vertices, Usage::Indirect);
                                              b.sideEffect();
                                          },
                                          {});
    const PassId refill = graph.addPass(
        "refill", PassKind::Transfer,
        [&](PassBuilder& b) { vertices = b.write(vertices, Usage::TransferDst); }, {});
    graph.requestOutput(vertices);
    const CompiledGraph& compiled = graph.compile();
    ASSERT_EQ(executionOrder(compiled), (std::vector<PassId>{fill, draw, indirect, refill}));
    std::vector<Barrier> toDraw = barriersFor(compiled, draw, vertices.resource);
    ASSERT_EQ(toDraw.size(), 1u);
    EXPECT_EQ(toDraw[0].dstStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_VERTEX_INPUT_BIT});
    EXPECT_EQ(toDraw[0].dstAccess, VkAccessFlags{VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT});
    std::vector<Barrier> toIndirect = barriersFor(compiled, indirect, vertices.resource);
    ASSERT_EQ(toIndirect.size(), 1u);
    EXPECT_EQ(toIndirect[0].dstStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT});
    EXPECT_EQ(toIndirect[0].dstAccess, VkAccessFlags{VK_ACCESS_INDIRECT_COMMAND_READ_BIT});

    std::vector<Barrier> war = barriersFor(compiled, refill, vertices.resource);
    ASSERT_EQ(war.size(), 1u);
    // Both reads already waited for fill, so waiting for them chains after it; fill's write is
    // already available, so no source access is needed.
    EXPECT_EQ(war[0].srcStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_VERTEX_INPUT_BIT |
                                                    VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT});
    EXPECT_EQ(war[0].srcAccess, 0u);
    EXPECT_EQ(war[0].dstStage, VkPipelineStageFlags{VK_PIPELINE_STAGE_TRANSFER_BIT});
    EXPECT_EQ(war[0].dstAccess, VkAccessFlags{VK_ACCESS_TRANSFER_WRITE_BIT});
}

TEST(Barriers, UsesOfOneResourceInOnePassMergeIntoOneBarrier) {
    RenderGraph graph;
    ImageHandle feedback = graph.createImage("feedback", colorDesc());
    ImageHandle depth = graph.createImage("depth", depthDesc());
    ImageHandle out = graph.createImage("out", colorDesc());
    const PassId prepass = graph.addPass(
        "prepass", PassKind::Graphics,
        [&](PassBuilder& b) {
            feedback = b.write(feedback, Usage::ColorAttachment, graph::Contents::Discard);
            depth = b.write(depth, Usage::DepthAttachment, graph::Contents::Discard);
        },
        {});
    const PassId blend =
        graph.addPass("blend", PassKind::Graphics,
                      [&](PassBuilder& b) {
                          b.read(feedback, Usage::Sampled);
                          feedback = b.write(feedback, Usage::ColorAttachment);
                          b.read(depth, Usage::DepthAttachment);
                          b.read(depth, Usage::Sampled);
                          out = b.write(out, Usage::ColorAttachment, graph::Contents::Discard);
                      },
                      {});
    graph.requestOutput(feedback);
    graph.requestOutput(out);
    const CompiledGraph& compiled = graph.compile();
    EXPECT_EQ(layoutIn(compiled, prepass, depth.resource),
              VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);

    // Sampled and colour attachment at once only works in GENERAL.
    std::vector<Barrier> fb = barriersFor(compiled, blend, feedback.resource);
    ASSERT_EQ(fb.size(), 1u);
    EXPECT_EQ(fb[0].oldLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(fb[0].newLayout, VK_IMAGE_LAYOUT_GENERAL);
    EXPECT_EQ(
        fb[0].dstStage,
        kGraphicsShaders | VkPipelineStageFlags{VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT});
    EXPECT_EQ(fb[0].dstAccess,
              VkAccessFlags{VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                            VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});

    // Depth testing while sampling depth fits the read-only depth layout.
    std::vector<Barrier> d = barriersFor(compiled, blend, depth.resource);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].oldLayout, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
    EXPECT_EQ(d[0].newLayout, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    EXPECT_EQ(d[0].srcAccess, VkAccessFlags{VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
    EXPECT_EQ(d[0].dstAccess, VkAccessFlags{VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                            VK_ACCESS_SHADER_READ_BIT});
}

TEST(Barriers, UsageFlagsAreTheUnionOfSurvivingUses) {
    RenderGraph graph;
    ImageHandle color = graph.createImage("color", colorDesc());
    BufferHandle args = graph.createBuffer("args", BufferDesc{64});
    BufferHandle ubo =
        graph.importBuffer("ubo", BufferDesc{256}, ImportedBuffer{VK_NULL_HANDLE, kAllBufferUsage});
    graph.addPass("build", PassKind::Compute,
                  [&](PassBuilder& b) {
                      b.read(ubo, Usage::Uniform);
                      args = b.write(args, Usage::Storage, graph::Contents::Discard);
                  },
                  {});
    graph.addPass("draw", PassKind::Graphics,
                  [&](PassBuilder& b) {
                      b.read(args, Usage::Indirect);
                      color = b.write(color, Usage::ColorAttachment, graph::Contents::Discard);
                  },
                  {});
    graph.addPass("copy", PassKind::Transfer,
                  [&](PassBuilder& b) {
                      b.read(color, Usage::TransferSrc);
                      b.sideEffect();
                  },
                  {});
    graph.addPass("unused", PassKind::Graphics,
                  [&](PassBuilder& b) { b.read(color, Usage::Sampled); }, {});
    const CompiledGraph& compiled = graph.compile();
    ASSERT_EQ(compiled.imageUsage.size(), graph.resourceCount());
    ASSERT_EQ(compiled.bufferUsage.size(), graph.resourceCount());
    EXPECT_EQ(
        compiled.imageUsage[color.resource],
        VkImageUsageFlags{VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    EXPECT_EQ(compiled.bufferUsage[color.resource], 0u);
    EXPECT_EQ(compiled.bufferUsage[args.resource],
              VkBufferUsageFlags{VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                 VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT});
    EXPECT_EQ(compiled.bufferUsage[ubo.resource],
              VkBufferUsageFlags{VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT});
    EXPECT_EQ(compiled.imageUsage[args.resource], 0u);
}

}  // namespace
}  // namespace shadowlab::graph::test
