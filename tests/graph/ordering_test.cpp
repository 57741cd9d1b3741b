#include "tests/graph/graph_test_util.h"

namespace shadowlab::graph::test {
namespace {

size_t positionOf(const std::vector<PassId>& order, PassId pass) {
    return static_cast<size_t>(std::find(order.begin(), order.end(), pass) - order.begin());
}

PassId sideEffectPass(RenderGraph& graph, const std::string& name) {
    return graph.addPass(name, PassKind::Transfer, [](PassBuilder& b) { b.sideEffect(); }, {});
}

TEST(Ordering, IndependentPassesKeepDeclarationOrder) {
    RenderGraph graph;
    for (int i = 0; i < 5; ++i) sideEffectPass(graph, "p" + std::to_string(i));
    EXPECT_EQ(executionOrder(graph.compile()), (std::vector<PassId>{0, 1, 2, 3, 4}));
}

TEST(Ordering, ExplicitDependencyMovesOnlyWhatItMust) {
    RenderGraph graph;
    const PassId p0 = sideEffectPass(graph, "p0");
    const PassId p1 = sideEffectPass(graph, "p1");
    const PassId p2 = sideEffectPass(graph, "p2");
    graph.addDependency(p2, p0);
    EXPECT_EQ(executionOrder(graph.compile()), (std::vector<PassId>{p1, p2, p0}));
}

TEST(Ordering, ReadAfterWriteIsRespected) {
    RenderGraph graph;
    ImageHandle a = graph.createImage("a", colorDesc());
    const PassId writer = graph.addPass(
        "writer", PassKind::Graphics,
        [&](PassBuilder& b) { a = b.write(a, Usage::ColorAttachment, graph::Contents::Discard); },
        {});
    const PassId reader = graph.addPass("reader", PassKind::Graphics,
                                        [&](PassBuilder& b) {
                                            b.read(a, Usage::Sampled);
                                            b.sideEffect();
                                        },
                                        {});
    const PassId late = sideEffectPass(graph, "late");
    graph.addDependency(late, writer);
    // reader is ready before late in declaration order, but must follow writer, which follows late.
    EXPECT_EQ(executionOrder(graph.compile()), (std::vector<PassId>{late, writer, reader}));
}

TEST(Ordering, WriteAfterReadIsRespected) {
    RenderGraph graph;
    BufferHandle r = graph.createBuffer("r", BufferDesc{256});
    const PassId writer = graph.addPass(
        "writer", PassKind::Compute,
        [&](PassBuilder& b) { r = b.write(r, Usage::Storage, graph::Contents::Discard); }, {});
    const PassId reader = graph.addPass("reader", PassKind::Compute,
                                        [&](PassBuilder& b) {
                                            b.read(r, Usage::Storage);
                                            b.sideEffect();
                                        },
                                        {});
    const PassId overwrite =
        graph.addPass("overwrite", PassKind::Compute,
                      [&](PassBuilder& b) { r = b.write(r, Usage::Storage); }, {});
    const PassId late = sideEffectPass(graph, "late");
    graph.addDependency(late, reader);
    graph.requestOutput(r);
    // Without the WAR edge, overwrite (ready right after writer) would run before reader.
    EXPECT_EQ(executionOrder(graph.compile()),
              (std::vector<PassId>{writer, late, reader, overwrite}));
}

TEST(Ordering, WriteAfterWriteIsRespectedEvenWhenDiscarding) {
    RenderGraph graph;
    BufferHandle r = graph.createBuffer("r", BufferDesc{256});
    const PassId first = graph.addPass("first", PassKind::Compute,
                                       [&](PassBuilder& b) {
                                           r = b.write(r, Usage::Storage, graph::Contents::Discard);
                                           b.sideEffect();
                                       },
                                       {});
    const PassId second = graph.addPass(
        "second", PassKind::Compute,
        [&](PassBuilder& b) { r = b.write(r, Usage::Storage, graph::Contents::Discard); }, {});
    const PassId late = sideEffectPass(graph, "late");
    graph.addDependency(late, first);
    graph.requestOutput(r);
    EXPECT_EQ(executionOrder(graph.compile()), (std::vector<PassId>{late, first, second}));
}

TEST(Ordering, EveryEdgeOfALargerGraphIsRespected) {
    // A diamond plus explicit edges against declaration order.
    RenderGraph graph;
    ImageHandle a = graph.createImage("a", colorDesc());
    ImageHandle b = graph.createImage("b", colorDesc());
    ImageHandle c = graph.createImage("c", colorDesc());
    ImageHandle out = graph.createImage("out", colorDesc());
    const PassId pa =
        graph.addPass("pa", PassKind::Graphics,
                      [&](PassBuilder& builder) {
                          a = builder.write(a, Usage::ColorAttachment, graph::Contents::Discard);
                      },
                      {});
    const PassId pb =
        graph.addPass("pb", PassKind::Graphics,
                      [&](PassBuilder& builder) {
                          builder.read(a, Usage::Sampled);
                          b = builder.write(b, Usage::ColorAttachment, graph::Contents::Discard);
                      },
                      {});
    const PassId pc =
        graph.addPass("pc", PassKind::Graphics,
                      [&](PassBuilder& builder) {
                          builder.read(a, Usage::Sampled);
                          c = builder.write(c, Usage::ColorAttachment, graph::Contents::Discard);
                      },
                      {});
    const PassId pd = graph.addPass("pd", PassKind::Graphics,
                                    [&](PassBuilder& builder) {
                                        builder.read(b, Usage::Sampled);
                                        builder.read(c, Usage::Sampled);
                                        out = builder.write(out, Usage::ColorAttachment,
                                                            graph::Contents::Discard);
                                    },
                                    {});
    graph.addDependency(pc, pb);
    graph.requestOutput(out);
    const std::vector<PassId> order = executionOrder(graph.compile());
    ASSERT_EQ(order.size(), 4u);
    const std::vector<std::pair<PassId, PassId>> edges = {
        {pa, pb}, {pa, pc}, {pb, pd}, {pc, pd}, {pc, pb}};
    for (const auto& [before, after] : edges) {
        EXPECT_LT(positionOf(order, before), positionOf(order, after))
            << graph.passName(before) << " before " << graph.passName(after);
    }
    EXPECT_EQ(order, (std::vector<PassId>{pa, pc, pb, pd}));
}

}  // namespace
}  // namespace shadowlab::graph::test
