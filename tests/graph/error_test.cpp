#include "tests/graph/graph_test_util.h"

namespace shadowlab::graph::test {
namespace {

using ::testing::HasSubstr;

TEST(Errors, ReadOfATransientNoPassWrites) {
    RenderGraph graph;
    ImageHandle visibility = graph.createImage("visibility", colorDesc());
    ImageHandle out = graph.createImage("out", colorDesc());
    graph.addPass("shade", PassKind::Graphics,
                  [&](PassBuilder& b) {
                      b.read(visibility, Usage::Sampled);
                      out = b.write(out, Usage::ColorAttachment, graph::Contents::Discard);
                  },
                  {});
    graph.requestOutput(out);
    const std::string message = errorOf([&] { graph.compile(); });
    EXPECT_THAT(message, HasSubstr("pass 'shade' reads 'visibility' which no pass writes"));
    EXPECT_FALSE(graph.isCompiled());
    EXPECT_THROW(graph.compiled(), GraphError);
}

TEST(Errors, KeepingContentsOfAFreshTransient) {
    RenderGraph graph;
    ImageHandle accum = graph.createImage("accum", colorDesc());
    graph.addPass("accumulate", PassKind::Graphics,
                  [&](PassBuilder& b) { accum = b.write(accum, Usage::ColorAttachment); }, {});
    graph.requestOutput(accum);
    const std::string message = errorOf([&] { graph.compile(); });
    EXPECT_THAT(message, HasSubstr("'accumulate'"));
    EXPECT_THAT(message, HasSubstr("'accum'"));
    EXPECT_THAT(message, HasSubstr("which no pass writes"));

    // Imported version 0 has contents, so the same write is fine there.
    RenderGraph imported;
    ImageHandle history =
        imported.importImage("history", colorDesc(),
                             ImportedImage{VK_NULL_HANDLE, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL,
                                           VK_IMAGE_LAYOUT_UNDEFINED, kAllImageUsage});
    imported.addPass("accumulate", PassKind::Graphics,
                     [&](PassBuilder& b) { history = b.write(history, Usage::ColorAttachment); },
                     {});
    imported.requestOutput(history);
    EXPECT_NO_THROW(imported.compile());
}

TEST(Errors, TwoWritersOfTheSameVersion) {
    RenderGraph graph;
    const ImageHandle shadow = graph.createImage("shadow", depthDesc());
    ImageHandle afterFirst;
    graph.addPass("cascade0", PassKind::Graphics,
                  [&](PassBuilder& b) {
                      afterFirst =
                          b.write(shadow, Usage::DepthAttachment, graph::Contents::Discard);
                  },
                  {});
    const std::string message = errorOf([&] {
        graph.addPass("cascade1", PassKind::Graphics,
                      [&](PassBuilder& b) {
                          (void)b.write(shadow, Usage::DepthAttachment, graph::Contents::Discard);
                      },
                      {});
    });
    EXPECT_THAT(message, HasSubstr("'cascade0'"));
    EXPECT_THAT(message, HasSubstr("'cascade1'"));
    EXPECT_THAT(message, HasSubstr("'shadow'"));
    EXPECT_THAT(message, HasSubstr("two writers without ordering"));

    // The failed pass left nothing behind: writing the latest version still works.
    EXPECT_EQ(graph.passCount(), 1u);
    EXPECT_EQ(graph.latest(shadow.resource), afterFirst);
    ImageHandle afterSecond;
    graph.addPass(
        "cascade1", PassKind::Graphics,
        [&](PassBuilder& b) { afterSecond = b.write(afterFirst, Usage::DepthAttachment); }, {});
    EXPECT_EQ(afterSecond.version, 2u);
    graph.requestOutput(afterSecond);
    EXPECT_EQ(graph.compile().passes.size(), 2u);
}

TEST(Errors, FailedSetupRollsBackEveryWrite) {
    RenderGraph graph;
    ImageHandle a = graph.createImage("a", colorDesc());
    BufferHandle b = graph.createBuffer("b", BufferDesc{64});
    EXPECT_THROW(graph.addPass("broken", PassKind::Graphics,
                               [&](PassBuilder& builder) {
                                   (void)builder.write(a, Usage::ColorAttachment,
                                                       graph::Contents::Discard);
                                   (void)builder.write(b, Usage::Storage, graph::Contents::Discard);
                                   // An image as Uniform: only a run-time usage gets this far.
                                   builder.read(a, ImageUsage::dynamic(Usage::Uniform));
                               },
                               {}),
                 GraphError);
    EXPECT_EQ(graph.passCount(), 0u);
    EXPECT_EQ(graph.latest(a.resource).version, 0u);
    EXPECT_EQ(graph.latest(b.resource).version, 0u);
}

TEST(Errors, StaleRead) {
    RenderGraph graph;
    ImageHandle depth = graph.createImage("depth", depthDesc());
    const ImageHandle v1 = [&] {
        ImageHandle h;
        graph.addPass("prepass", PassKind::Graphics,
                      [&](PassBuilder& b) {
                          h = b.write(depth, Usage::DepthAttachment, graph::Contents::Discard);
                      },
                      {});
        return h;
    }();
    graph.addPass("opaque", PassKind::Graphics,
                  [&](PassBuilder& b) { (void)b.write(v1, Usage::DepthAttachment); }, {});
    const std::string message = errorOf([&] {
        graph.addPass("ssao", PassKind::Compute,
                      [&](PassBuilder& b) { b.read(v1, Usage::Sampled); }, {});
    });
    EXPECT_THAT(message, HasSubstr("'ssao'"));
    EXPECT_THAT(message, HasSubstr("'depth'"));
    EXPECT_THAT(message, HasSubstr("'opaque'"));
    EXPECT_THAT(message, HasSubstr("stale"));
}

TEST(Errors, CycleThroughAddDependency) {
    RenderGraph graph;
    ImageHandle a = graph.createImage("a", colorDesc());
    const PassId producer = graph.addPass(
        "producer", PassKind::Graphics,
        [&](PassBuilder& b) { a = b.write(a, Usage::ColorAttachment, graph::Contents::Discard); },
        {});
    const PassId consumer = graph.addPass("consumer", PassKind::Graphics,
                                          [&](PassBuilder& b) {
                                              b.read(a, Usage::Sampled);
                                              b.sideEffect();
                                          },
                                          {});
    graph.addPass("bystander", PassKind::Transfer, [](PassBuilder& b) { b.sideEffect(); }, {});
    graph.addDependency(consumer, producer);
    const std::string message = errorOf([&] { graph.compile(); });
    EXPECT_THAT(message, HasSubstr("cycle"));
    EXPECT_THAT(message, HasSubstr("'producer' -> 'consumer' -> 'producer'"));
    EXPECT_THAT(message, ::testing::Not(HasSubstr("bystander")));
}

TEST(Errors, SelfDependencyIsACycle) {
    RenderGraph graph;
    const PassId p =
        graph.addPass("loop", PassKind::Compute, [](PassBuilder& b) { b.sideEffect(); }, {});
    graph.addDependency(p, p);
    EXPECT_THAT(errorOf([&] { graph.compile(); }), HasSubstr("'loop' -> 'loop'"));
}

struct MismatchCase {
    const char* label;
    bool image;       // else a buffer
    VkFormat format;  // images only
    bool imported;
    uint32_t allowed;  // imported only
    PassKind kind;
    Usage usage;
    bool write;
};

class UsageMismatch : public ::testing::TestWithParam<MismatchCase> {};

TEST_P(UsageMismatch, IsRejectedNamingPassResourceAndUsage) {
    const MismatchCase& c = GetParam();
    RenderGraph graph;
    ImageHandle image;
    BufferHandle buffer;
    const ImageDesc desc{16, 16, 1, c.format};
    if (c.image && c.imported) {
        image =
            graph.importImage("thing", desc,
                              ImportedImage{VK_NULL_HANDLE, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL,
                                            VK_IMAGE_LAYOUT_UNDEFINED, c.allowed});
    } else if (c.image) {
        image = graph.createImage("thing", desc);
    } else if (c.imported) {
        buffer =
            graph.importBuffer("thing", BufferDesc{64}, ImportedBuffer{VK_NULL_HANDLE, c.allowed});
    } else {
        buffer = graph.createBuffer("thing", BufferDesc{64});
    }
    // The usage is a run-time value here (a constant image-only usage on a buffer would not
    // compile: usage_compile_check.cpp), so the graph's own checks are what reject it.
    auto use = [&](PassBuilder& b, auto h) {
        const auto usage = UsageFor<decltype(h)::kType>::dynamic(c.usage);
        if (c.write) {
            (void)b.write(h, usage, graph::Contents::Discard);
        } else {
            b.read(h, usage);
        }
    };
    const std::string message = errorOf([&] {
        graph.addPass("user", c.kind,
                      [&](PassBuilder& b) {
                          if (c.image) {
                              use(b, image);
                          } else {
                              use(b, buffer);
                          }
                      },
                      {});
    });
    EXPECT_THAT(message, HasSubstr("'user'"));
    EXPECT_THAT(message, HasSubstr("'thing'"));
    EXPECT_THAT(message, HasSubstr(toString(c.usage)));
    EXPECT_EQ(graph.passCount(), 0u);
}

constexpr VkFormat kColor = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepth = VK_FORMAT_D32_SFLOAT;
constexpr PassKind kGfx = PassKind::Graphics;
constexpr PassKind kCs = PassKind::Compute;
constexpr PassKind kXfer = PassKind::Transfer;

INSTANTIATE_TEST_SUITE_P(
    Errors, UsageMismatch,
    ::testing::Values(
        // Image-only usages on buffers.
        MismatchCase{"SampledBuffer", false, kColor, false, 0, kGfx, Usage::Sampled, false},
        MismatchCase{"ColorBuffer", false, kColor, false, 0, kGfx, Usage::ColorAttachment, true},
        MismatchCase{"DepthBuffer", false, kColor, false, 0, kGfx, Usage::DepthAttachment, true},
        // Buffer-only usages on images.
        MismatchCase{"UniformImage", true, kColor, false, 0, kGfx, Usage::Uniform, false},
        MismatchCase{"VertexImage", true, kColor, false, 0, kGfx, Usage::Vertex, false},
        MismatchCase{"IndexImage", true, kColor, false, 0, kGfx, Usage::Index, false},
        MismatchCase{"IndirectImage", true, kColor, false, 0, kCs, Usage::Indirect, false},
        // Attachments against the format.
        MismatchCase{"DepthOnColor", true, kColor, false, 0, kGfx, Usage::DepthAttachment, true},
        MismatchCase{"ColorOnDepth", true, kDepth, false, 0, kGfx, Usage::ColorAttachment, true},
        // Writes with read-only usages.
        MismatchCase{"WriteSampled", true, kColor, false, 0, kGfx, Usage::Sampled, true},
        MismatchCase{"WriteTransferSrc", true, kColor, false, 0, kXfer, Usage::TransferSrc, true},
        MismatchCase{"WriteUniform", false, kColor, false, 0, kCs, Usage::Uniform, true},
        MismatchCase{"WriteVertex", false, kColor, false, 0, kGfx, Usage::Vertex, true},
        MismatchCase{"WriteIndex", false, kColor, false, 0, kGfx, Usage::Index, true},
        MismatchCase{"WriteIndirect", false, kColor, false, 0, kCs, Usage::Indirect, true},
        MismatchCase{"ReadTransferDst", false, kColor, false, 0, kXfer, Usage::TransferDst, false},
        // Imported resources outside their allowed usage.
        MismatchCase{"ImportedImageStorage", true, kColor, true, VK_IMAGE_USAGE_SAMPLED_BIT, kCs,
                     Usage::Storage, true},
        MismatchCase{"ImportedImageSampled", true, kColor, true,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, kGfx, Usage::Sampled, false},
        MismatchCase{"ImportedBufferIndirect", false, kColor, true,
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, kCs, Usage::Indirect, false},
        MismatchCase{"ImportedBufferTransfer", false, kColor, true,
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, kXfer, Usage::TransferDst, true},
        // Usages the kind of pass cannot perform.
        MismatchCase{"ColorInCompute", true, kColor, false, 0, kCs, Usage::ColorAttachment, true},
        MismatchCase{"SampledInTransfer", true, kColor, false, 0, kXfer, Usage::Sampled, false},
        MismatchCase{"VertexInCompute", false, kColor, false, 0, kCs, Usage::Vertex, false}),
    [](const ::testing::TestParamInfo<MismatchCase>& info) { return info.param.label; });

TEST(Errors, ImportedResourceWithinItsAllowedUsageIsAccepted) {
    // The control for the imported mismatch cases above: the same uses, allowed.
    RenderGraph graph;
    ImageHandle image =
        graph.importImage("image", colorDesc(),
                          ImportedImage{VK_NULL_HANDLE, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL,
                                        VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_USAGE_STORAGE_BIT});
    BufferHandle buffer =
        graph.importBuffer("buffer", BufferDesc{64},
                           ImportedBuffer{VK_NULL_HANDLE, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT});
    EXPECT_NO_THROW(graph.addPass("user", PassKind::Compute,
                                  [&](PassBuilder& b) {
                                      b.read(buffer, Usage::Indirect);
                                      (void)b.write(image, Usage::Storage);
                                  },
                                  {}));
}

TEST(Errors, InvalidHandles) {
    RenderGraph graph;
    ImageHandle a = graph.createImage("a", colorDesc());
    auto declare = [&](ImageHandle h) {
        return errorOf([&] {
            graph.addPass("user", PassKind::Graphics,
                          [&](PassBuilder& b) { b.read(h, Usage::Sampled); }, {});
        });
    };
    // Only the graph makes typed handles; a bad one is a valid one with its fields changed.
    auto forged = [&](uint32_t resource, uint32_t version) {
        ImageHandle h = a;
        h.resource = resource;
        h.version = version;
        return h;
    };
    EXPECT_THAT(declare(ImageHandle{}), HasSubstr("invalid"));
    EXPECT_THAT(declare(forged(7, 0)), HasSubstr("resource 7"));
    const std::string future = declare(forged(a.resource, 3));
    EXPECT_THAT(future, HasSubstr("'a' v3"));
    EXPECT_THAT(future, HasSubstr("'user'"));
    EXPECT_THAT(errorOf([&] {
                    graph.addPass("writer", PassKind::Graphics,
                                  [&](PassBuilder& b) {
                                      (void)b.write(forged(a.resource, 1), Usage::ColorAttachment,
                                                    graph::Contents::Discard);
                                  },
                                  {});
                }),
                HasSubstr("'writer'"));
    EXPECT_EQ(graph.passCount(), 0u);

    EXPECT_THROW(graph.requestOutput(Handle{}), GraphError);
    EXPECT_THROW(graph.requestOutput(Handle{9, 0}), GraphError);
    EXPECT_THROW(graph.requestOutput(Handle{a.resource, 1}), GraphError);
    EXPECT_THROW(graph.addDependency(0, 1), GraphError);
    EXPECT_THROW(graph.passName(0), GraphError);
    EXPECT_THROW(graph.resourceName(5), GraphError);
    EXPECT_THROW(graph.bufferDesc(a.resource), GraphError);
    EXPECT_THROW(graph.importedImage(a.resource), GraphError);
}

TEST(Errors, TypedHandleOfAnotherGraph) {
    // Resource 0 is an image in one graph and a buffer in the other: the handle's type is
    // checked against the resource, not trusted.
    RenderGraph images, buffers;
    const ImageHandle image = images.createImage("image", colorDesc());
    const BufferHandle buffer = buffers.createBuffer("buffer", BufferDesc{64});
    ASSERT_EQ(image.resource, buffer.resource);
    const std::string message = errorOf([&] {
        buffers.addPass("user", PassKind::Compute,
                        [&](PassBuilder& b) { b.read(image, Usage::Storage); }, {});
    });
    EXPECT_THAT(message, HasSubstr("'user'"));
    EXPECT_THAT(message, HasSubstr("'buffer' v0"));
    EXPECT_THAT(message, HasSubstr("an image handle, but it is a buffer"));
    EXPECT_EQ(buffers.passCount(), 0u);
}

TEST(Errors, ExecutingBeforeCompileOrAfterAChange) {
    RenderGraph graph;
    int runs = 0;
    const PassId p = graph.addPass(
        "p", PassKind::Compute, [](PassBuilder& b) { b.sideEffect(); },
        [&](PassContext&) { ++runs; });
    FakeContext context;
    EXPECT_THROW(graph.executePass(p, context), GraphError);
    graph.compile();
    graph.executePass(p, context);
    EXPECT_EQ(runs, 1);
    graph.addPass("q", PassKind::Compute, {}, {});
    EXPECT_FALSE(graph.isCompiled());
    EXPECT_THROW(graph.executePass(p, context), GraphError);
    EXPECT_THROW(graph.executePass(99, context), GraphError);
    EXPECT_EQ(runs, 1);
}

TEST(Errors, BuilderUsedOutsideItsSetup) {
    RenderGraph graph;
    ImageHandle a = graph.createImage("a", colorDesc());
    std::optional<PassBuilder> kept;
    graph.addPass("p", PassKind::Graphics, [&](PassBuilder& b) { kept.emplace(b); }, {});
    EXPECT_THROW((void)kept->write(a, Usage::ColorAttachment, graph::Contents::Discard),
                 GraphError);
    EXPECT_THROW(kept->sideEffect(), GraphError);
    EXPECT_EQ(graph.latest(a.resource).version, 0u);
}

TEST(Errors, NestedAddPassIsRejected) {
    RenderGraph graph;
    const std::string message = errorOf([&] {
        graph.addPass("outer", PassKind::Graphics,
                      [&](PassBuilder&) { graph.addPass("inner", PassKind::Graphics, {}, {}); },
                      {});
    });
    EXPECT_THAT(message, HasSubstr("'inner'"));
    EXPECT_THAT(message, HasSubstr("'outer'"));
    EXPECT_EQ(graph.passCount(), 0u);
}

}  // namespace
}  // namespace shadowlab::graph::test
