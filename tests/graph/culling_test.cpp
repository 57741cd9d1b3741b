#include "tests/graph/graph_test_util.h"

namespace shadowlab::graph::test {
namespace {

TEST(Culling, UnrequestedPassIsCulledAndNeverExecuted) {
    RenderGraph graph;
    ImageHandle color = graph.createImage("color", colorDesc());
    ImageHandle debug = graph.createImage("debug", colorDesc());
    int mainRuns = 0;
    int debugRuns = 0;
    const PassId mainPass = graph.addPass(
        "main", PassKind::Graphics,
        [&](PassBuilder& b) {
            color = b.write(color, Usage::ColorAttachment, graph::Contents::Discard);
        },
        [&](PassContext&) { ++mainRuns; });
    const PassId debugPass = graph.addPass(
        "debug", PassKind::Graphics,
        [&](PassBuilder& b) {
            debug = b.write(debug, Usage::ColorAttachment, graph::Contents::Discard);
        },
        [&](PassContext&) { ++debugRuns; });
    graph.requestOutput(color);

    const CompiledGraph& compiled = graph.compile();
    EXPECT_EQ(executionOrder(compiled), std::vector<PassId>{mainPass});
    EXPECT_EQ(compiled.culled, std::vector<PassId>{debugPass});

    FakeContext context;
    executeAll(graph, context);
    EXPECT_EQ(mainRuns, 1);
    EXPECT_EQ(debugRuns, 0);
    EXPECT_THROW(graph.executePass(debugPass, context), GraphError);
    EXPECT_EQ(debugRuns, 0);
    // A culled pass's resources get neither memory nor usage flags.
    EXPECT_EQ(findAllocation(compiled, debug.resource), nullptr);
    EXPECT_EQ(compiled.imageUsage[debug.resource], 0u);
    EXPECT_NE(findAllocation(compiled, color.resource), nullptr);
}

TEST(Culling, SideEffectPassIsKept) {
    RenderGraph graph;
    BufferHandle counters = graph.importBuffer("counters", BufferDesc{64},
                                               ImportedBuffer{VK_NULL_HANDLE, kAllBufferUsage});
    const PassId plain =
        graph.addPass("plain", PassKind::Compute,
                      [&](PassBuilder& b) { counters = b.write(counters, Usage::Storage); }, {});
    const PassId readback = graph.addPass("readback", PassKind::Transfer,
                                          [&](PassBuilder& b) {
                                              b.read(counters, Usage::TransferSrc);
                                              b.sideEffect();
                                          },
                                          {});
    const CompiledGraph& compiled = graph.compile();
    // readback is kept for its side effect, and keeps the writer of what it reads.
    EXPECT_EQ(executionOrder(compiled), (std::vector<PassId>{plain, readback}));
    EXPECT_TRUE(compiled.culled.empty());
    EXPECT_TRUE(graph.isSideEffect(readback));
    EXPECT_FALSE(graph.isSideEffect(plain));
}

TEST(Culling, TransitiveDependenciesAreKept) {
    RenderGraph graph;
    ImageHandle a = graph.createImage("a", colorDesc());
    ImageHandle b = graph.createImage("b", colorDesc());
    ImageHandle c = graph.createImage("c", colorDesc());
    ImageHandle unused = graph.createImage("unused", colorDesc());
    std::vector<std::string> ran;
    auto record = [&](const std::string& name) {
        return [&ran, name](PassContext&) { ran.push_back(name); };
    };
    const PassId pa = graph.addPass(
        "pa", PassKind::Graphics,
        [&](PassBuilder& pb) { a = pb.write(a, Usage::ColorAttachment, graph::Contents::Discard); },
        record("pa"));
    const PassId side = graph.addPass(
        "side", PassKind::Graphics,
        [&](PassBuilder& pb) {
            pb.read(a, Usage::Sampled);
            unused = pb.write(unused, Usage::ColorAttachment, graph::Contents::Discard);
        },
        record("side"));
    const PassId pb = graph.addPass(
        "pb", PassKind::Graphics,
        [&](PassBuilder& builder) {
            builder.read(a, Usage::Sampled);
            b = builder.write(b, Usage::ColorAttachment, graph::Contents::Discard);
        },
        record("pb"));
    const PassId pc = graph.addPass(
        "pc", PassKind::Compute,
        [&](PassBuilder& builder) {
            builder.read(b, Usage::Sampled);
            c = builder.write(c, Usage::Storage, graph::Contents::Discard);
        },
        record("pc"));
    graph.requestOutput(c);
    const CompiledGraph& compiled = graph.compile();
    EXPECT_EQ(executionOrder(compiled), (std::vector<PassId>{pa, pb, pc}));
    EXPECT_EQ(compiled.culled, std::vector<PassId>{side});
    FakeContext context;
    executeAll(graph, context);
    EXPECT_EQ(ran, (std::vector<std::string>{"pa", "pb", "pc"}));
}

TEST(Culling, NothingRequestedCullsEverything) {
    RenderGraph graph;
    ImageHandle a = graph.createImage("a", colorDesc());
    graph.addPass(
        "p0", PassKind::Graphics,
        [&](PassBuilder& b) { a = b.write(a, Usage::ColorAttachment, graph::Contents::Discard); },
        {});
    graph.addPass("p1", PassKind::Graphics, [&](PassBuilder& b) { b.read(a, Usage::Sampled); }, {});
    const CompiledGraph& compiled = graph.compile();
    EXPECT_TRUE(compiled.passes.empty());
    EXPECT_EQ(compiled.culled, (std::vector<PassId>{0, 1}));
    EXPECT_TRUE(compiled.allocations.empty());
    EXPECT_EQ(compiled.heapSize, 0u);
}

TEST(Culling, RequestingImportedVersionZeroKeepsNothing) {
    RenderGraph graph;
    ImageHandle history = graph.importImage(
        "history", colorDesc(),
        ImportedImage{VK_NULL_HANDLE, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_IMAGE_LAYOUT_UNDEFINED, kAllImageUsage});
    ImageHandle out = graph.createImage("out", colorDesc());
    graph.addPass("reader", PassKind::Graphics,
                  [&](PassBuilder& b) {
                      b.read(history, Usage::Sampled);
                      out = b.write(out, Usage::ColorAttachment, graph::Contents::Discard);
                  },
                  {});
    graph.requestOutput(history);
    EXPECT_TRUE(graph.compile().passes.empty());
    graph.requestOutput(out);
    EXPECT_EQ(graph.compile().passes.size(), 1u);
}

TEST(Culling, DiscardingWriteDoesNotKeepThePreviousWriter) {
    for (Contents contents : {Contents::Discard, Contents::Keep}) {
        const bool discard = contents == Contents::Discard;
        SCOPED_TRACE(discard ? "discard" : "keep contents");
        RenderGraph graph;
        ImageHandle r = graph.createImage("r", colorDesc());
        const PassId first =
            graph.addPass("first", PassKind::Graphics,
                          [&](PassBuilder& b) {
                              r = b.write(r, Usage::ColorAttachment, graph::Contents::Discard);
                          },
                          {});
        const PassId second = graph.addPass(
            "second", PassKind::Graphics,
            [&](PassBuilder& b) { r = b.write(r, Usage::ColorAttachment, contents); }, {});
        graph.requestOutput(r);
        const CompiledGraph& compiled = graph.compile();
        if (discard) {
            EXPECT_EQ(executionOrder(compiled), std::vector<PassId>{second});
            EXPECT_EQ(compiled.culled, std::vector<PassId>{first});
        } else {
            EXPECT_EQ(executionOrder(compiled), (std::vector<PassId>{first, second}));
        }
    }
}

TEST(Culling, ReaderOfAnOverwrittenVersionDoesNotContribute) {
    RenderGraph graph;
    ImageHandle r = graph.createImage("r", colorDesc());
    ImageHandle peek = graph.createImage("peek", colorDesc());
    const PassId writer = graph.addPass(
        "writer", PassKind::Graphics,
        [&](PassBuilder& b) { r = b.write(r, Usage::ColorAttachment, graph::Contents::Discard); },
        {});
    const PassId reader =
        graph.addPass("reader", PassKind::Graphics,
                      [&](PassBuilder& b) {
                          b.read(r, Usage::Sampled);
                          peek = b.write(peek, Usage::ColorAttachment, graph::Contents::Discard);
                      },
                      {});
    const PassId overwrite =
        graph.addPass("overwrite", PassKind::Graphics,
                      [&](PassBuilder& b) { r = b.write(r, Usage::ColorAttachment); }, {});
    graph.requestOutput(r);
    const CompiledGraph& compiled = graph.compile();
    EXPECT_EQ(executionOrder(compiled), (std::vector<PassId>{writer, overwrite}));
    EXPECT_EQ(compiled.culled, std::vector<PassId>{reader});
}

TEST(Culling, ExplicitDependencyKeepsItsSource) {
    RenderGraph graph;
    ImageHandle a = graph.createImage("a", colorDesc());
    const PassId setup = graph.addPass("setup", PassKind::Transfer, {}, {});
    const PassId unrelated = graph.addPass("unrelated", PassKind::Transfer, {}, {});
    const PassId draw = graph.addPass(
        "draw", PassKind::Graphics,
        [&](PassBuilder& b) { a = b.write(a, Usage::ColorAttachment, graph::Contents::Discard); },
        {});
    graph.addDependency(setup, draw);
    graph.requestOutput(a);
    const CompiledGraph& compiled = graph.compile();
    EXPECT_EQ(executionOrder(compiled), (std::vector<PassId>{setup, draw}));
    EXPECT_EQ(compiled.culled, std::vector<PassId>{unrelated});
}

}  // namespace
}  // namespace shadowlab::graph::test
