#include <sstream>

#include "tests/graph/graph_test_util.h"

namespace shadowlab::graph::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The line declaring a node, e.g. `p1 [shape=box, ...];`.
std::string nodeLine(const std::string& dot, const std::string& id) {
    std::istringstream lines(dot);
    std::string line;
    while (std::getline(lines, line)) {
        const size_t start = line.find_first_not_of(' ');
        if (start != std::string::npos && line.compare(start, id.size() + 2, id + " [") == 0) {
            return line;
        }
    }
    return {};
}

struct SmallGraph {
    RenderGraph graph;
    ImageHandle lit, debug, backbuffer;
    PassId shade = 0, debugPass = 0, present = 0;

    SmallGraph() {
        lit = graph.createImage("lit", colorDesc());
        debug = graph.createImage("debug \"view\"", colorDesc());
        backbuffer = graph.importImage(
            "backbuffer", colorDesc(),
            ImportedImage{VK_NULL_HANDLE, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, kAllImageUsage});
        shade =
            graph.addPass("shade", PassKind::Graphics,
                          [&](PassBuilder& b) {
                              lit = b.write(lit, Usage::ColorAttachment, graph::Contents::Discard);
                          },
                          {});
        debugPass = graph.addPass("debug", PassKind::Graphics,
                                  [&](PassBuilder& b) {
                                      b.read(lit, Usage::Sampled);
                                      debug = b.write(debug, Usage::ColorAttachment,
                                                      graph::Contents::Discard);
                                  },
                                  {});
        present = graph.addPass("present", PassKind::Graphics,
                                [&](PassBuilder& b) {
                                    b.read(lit, Usage::Sampled);
                                    backbuffer = b.write(backbuffer, Usage::ColorAttachment,
                                                         graph::Contents::Discard);
                                },
                                {});
        graph.requestOutput(backbuffer);
    }
};

TEST(Dot, BeforeCompileNothingIsGrey) {
    SmallGraph g;
    const std::string dot = g.graph.dumpDot();
    EXPECT_EQ(dot.rfind("digraph", 0), 0u);
    EXPECT_EQ(dot.back(), '\n');
    EXPECT_EQ(std::count(dot.begin(), dot.end(), '{'), std::count(dot.begin(), dot.end(), '}'));
    EXPECT_THAT(dot, Not(HasSubstr("lightgrey")));
    EXPECT_THAT(nodeLine(dot, "p0"), HasSubstr("shape=box"));
    EXPECT_THAT(nodeLine(dot, "p0"), HasSubstr("shade"));
    EXPECT_THAT(nodeLine(dot, "r0_1"), HasSubstr("shape=ellipse"));
    EXPECT_THAT(nodeLine(dot, "r0_1"), HasSubstr("label=\"lit v1\""));
    EXPECT_THAT(nodeLine(dot, "r2_0"), HasSubstr("backbuffer v0 (imported)"));
    EXPECT_THAT(nodeLine(dot, "r1_0"), HasSubstr("debug \\\"view\\\" v0"));  // quotes escaped
    EXPECT_THAT(dot, HasSubstr("p0 -> r0_1"));  // write: pass -> new version
    EXPECT_THAT(dot, HasSubstr("r0_1 -> p1"));  // read: version -> pass
    EXPECT_THAT(dot, HasSubstr("r0_1 -> p2"));
    EXPECT_THAT(dot, HasSubstr("p2 -> r2_1"));
}

TEST(Dot, AfterCompileCulledPassesAreGrey) {
    SmallGraph g;
    g.graph.compile();
    const std::string dot = g.graph.dumpDot();
    EXPECT_THAT(nodeLine(dot, "p1"),
                HasSubstr("style=filled, fillcolor=lightgrey, fontcolor=grey"));
    EXPECT_THAT(nodeLine(dot, "p0"), Not(HasSubstr("lightgrey")));
    EXPECT_THAT(nodeLine(dot, "p2"), Not(HasSubstr("lightgrey")));
}

TEST(Recompile, AddingPassesRecomputesEverything) {
    SmallGraph g;
    const CompiledGraph first = g.graph.compile();
    ASSERT_EQ(first.culled, std::vector<PassId>{g.debugPass});
    ASSERT_EQ(first.passes.size(), 2u);

    // A later pass that consumes the debug view brings the debug pass back.
    BufferHandle copy = g.graph.createBuffer("copy", BufferDesc{64 * 64 * 4});
    int readbackRuns = 0;
    const PassId readback = g.graph.addPass(
        "readback", PassKind::Transfer,
        [&](PassBuilder& b) {
            b.read(g.debug, Usage::TransferSrc);
            copy = b.write(copy, Usage::TransferDst, graph::Contents::Discard);
            b.sideEffect();
        },
        [&](PassContext&) { ++readbackRuns; });
    EXPECT_FALSE(g.graph.isCompiled());
    EXPECT_THROW(g.graph.compiled(), GraphError);
    EXPECT_THAT(g.graph.dumpDot(), Not(HasSubstr("lightgrey")));

    const CompiledGraph& second = g.graph.compile();
    EXPECT_TRUE(second.culled.empty());
    EXPECT_EQ(executionOrder(second),
              (std::vector<PassId>{g.shade, g.debugPass, g.present, readback}));
    // Nothing left over from the first compile.
    EXPECT_EQ(second.finalBarriers.size(), first.finalBarriers.size());
    EXPECT_EQ(barriersFor(second, g.shade, g.lit.resource).size(), 1u);
    EXPECT_EQ(second.allocations.size(), 3u);  // lit, debug, copy
    EXPECT_EQ(second.imageUsage.size(), 4u);
    EXPECT_EQ(
        second.imageUsage[g.debug.resource],
        VkImageUsageFlags{VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    FakeContext context;
    executeAll(g.graph, context);
    EXPECT_EQ(readbackRuns, 1);

    // Compiling again without changes gives the same result.
    const size_t passes = second.passes.size();
    EXPECT_EQ(g.graph.compile().passes.size(), passes);
    EXPECT_THAT(g.graph.dumpDot(), Not(HasSubstr("lightgrey")));
}

}  // namespace
}  // namespace shadowlab::graph::test
