#include "tests/graph/graph_test_util.h"

namespace shadowlab::graph::test {
namespace {

bool rangesOverlap(const Allocation& a, const Allocation& b) {
    return a.offset < b.offset + b.size && b.offset < a.offset + a.size;
}

// a -> b -> c -> imported output, one pass each step, so a and c never live at the same time.
struct Chain {
    RenderGraph graph;
    ImageHandle a, b, c, out;
    PassId p0 = 0, p1 = 0, p2 = 0, p3 = 0;

    Chain() {
        a = graph.createImage("a", colorDesc(1024, 1024));
        b = graph.createImage("b", colorDesc(1024, 1024));
        c = graph.createImage("c", colorDesc(1024, 1024));
        out = graph.importImage(
            "out", colorDesc(1024, 1024),
            ImportedImage{VK_NULL_HANDLE, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_UNDEFINED, kAllImageUsage});
        p0 = graph.addPass("p0", PassKind::Graphics,
                           [&](PassBuilder& pb) {
                               a = pb.write(a, Usage::ColorAttachment, graph::Contents::Discard);
                           },
                           {});
        p1 = graph.addPass("p1", PassKind::Graphics,
                           [&](PassBuilder& pb) {
                               pb.read(a, Usage::Sampled);
                               b = pb.write(b, Usage::ColorAttachment, graph::Contents::Discard);
                           },
                           {});
        p2 = graph.addPass("p2", PassKind::Graphics,
                           [&](PassBuilder& pb) {
                               pb.read(b, Usage::Sampled);
                               c = pb.write(c, Usage::ColorAttachment, graph::Contents::Discard);
                           },
                           {});
        p3 = graph.addPass("p3", PassKind::Graphics,
                           [&](PassBuilder& pb) {
                               pb.read(c, Usage::Sampled);
                               out =
                                   pb.write(out, Usage::ColorAttachment, graph::Contents::Discard);
                           },
                           {});
        graph.requestOutput(out);
    }
};

TEST(Memory, ResourcesWithDisjointLifetimesShareMemory) {
    Chain chain;
    const CompiledGraph& compiled = chain.graph.compile();
    const VkDeviceSize size = 1024 * 1024 * 4;
    ASSERT_EQ(compiled.allocations.size(), 3u);  // the imported output needs no memory
    const Allocation* a = findAllocation(compiled, chain.a.resource);
    const Allocation* b = findAllocation(compiled, chain.b.resource);
    const Allocation* c = findAllocation(compiled, chain.c.resource);
    ASSERT_TRUE(a && b && c);
    EXPECT_EQ(a->size, size);
    EXPECT_EQ(a->firstPass, 0u);
    EXPECT_EQ(a->lastPass, 1u);
    EXPECT_EQ(b->firstPass, 1u);
    EXPECT_EQ(b->lastPass, 2u);
    EXPECT_EQ(c->firstPass, 2u);
    EXPECT_EQ(c->lastPass, 3u);
    EXPECT_EQ(a->offset, c->offset);
    EXPECT_FALSE(rangesOverlap(*a, *b));
    EXPECT_FALSE(rangesOverlap(*b, *c));
    EXPECT_EQ(compiled.unaliasedSize, 3 * size);
    EXPECT_EQ(compiled.heapSize, 2 * size);
    EXPECT_EQ(compiled.savedBytes(), size);
    EXPECT_GT(compiled.savedBytes(), 0u);
}

TEST(Memory, ResourcesAliveTogetherNeverShare) {
    RenderGraph graph;
    std::vector<ImageHandle> targets;
    for (int i = 0; i < 4; ++i) {
        targets.push_back(graph.createImage("mrt" + std::to_string(i), colorDesc(100 + i, 50)));
    }
    ImageHandle out = graph.createImage("out", colorDesc());
    graph.addPass("gbuffer", PassKind::Graphics,
                  [&](PassBuilder& b) {
                      for (ImageHandle& t : targets)
                          t = b.write(t, Usage::ColorAttachment, graph::Contents::Discard);
                  },
                  {});
    graph.addPass("resolve", PassKind::Graphics,
                  [&](PassBuilder& b) {
                      for (ImageHandle& t : targets) b.read(t, Usage::Sampled);
                      out = b.write(out, Usage::ColorAttachment, graph::Contents::Discard);
                  },
                  {});
    graph.requestOutput(out);
    const CompiledGraph& compiled = graph.compile();
    ASSERT_EQ(compiled.allocations.size(), 5u);
    for (size_t i = 0; i < compiled.allocations.size(); ++i) {
        for (size_t j = i + 1; j < compiled.allocations.size(); ++j) {
            EXPECT_FALSE(rangesOverlap(compiled.allocations[i], compiled.allocations[j]))
                << i << " and " << j;
        }
        EXPECT_EQ(compiled.allocations[i].offset % 256, 0u);
    }
    // Padding makes the heap larger than the sum of sizes; that must not wrap around.
    EXPECT_GT(compiled.heapSize, compiled.unaliasedSize);
    EXPECT_EQ(compiled.savedBytes(), 0u);
}

TEST(Memory, MemoryQueryGivesSizesAndAlignments) {
    Chain chain;
    const CompiledGraph& compiled = chain.graph.compile([&](uint32_t resource) {
        // b is smaller and oddly aligned; a and c are equal.
        if (resource == chain.b.resource) return MemoryRequirement{1000, 4096};
        return MemoryRequirement{5000, 512};
    });
    const Allocation* a = findAllocation(compiled, chain.a.resource);
    const Allocation* b = findAllocation(compiled, chain.b.resource);
    const Allocation* c = findAllocation(compiled, chain.c.resource);
    ASSERT_TRUE(a && b && c);
    EXPECT_EQ(a->size, 5000u);
    EXPECT_EQ(b->size, 1000u);
    EXPECT_EQ(a->offset, 0u);
    EXPECT_EQ(c->offset, 0u);
    EXPECT_EQ(b->offset, 8192u);  // first 4096-aligned offset past a and c
    EXPECT_EQ(compiled.heapSize, 9192u);
    EXPECT_EQ(compiled.unaliasedSize, 11000u);
}

TEST(Memory, EstimatesFromDescriptions) {
    struct Case {
        ImageDesc desc;
        VkDeviceSize bytes;
    };
    const std::vector<Case> cases = {
        {{16, 8, 2, VK_FORMAT_R16G16B16A16_SFLOAT}, 16 * 8 * 2 * 8},
        {{10, 10, 1, VK_FORMAT_R8_UNORM}, 100},
        {{10, 10, 1, VK_FORMAT_R8G8_UNORM}, 200},
        {{10, 10, 1, VK_FORMAT_R16_SFLOAT}, 200},
        {{10, 10, 1, VK_FORMAT_R16G16_SFLOAT}, 400},
        {{10, 10, 1, VK_FORMAT_R32_UINT}, 400},
        {{10, 10, 1, VK_FORMAT_R32G32_SFLOAT}, 800},
        {{10, 10, 1, VK_FORMAT_R32G32B32_SFLOAT}, 1200},
        {{10, 10, 1, VK_FORMAT_R32G32B32A32_SFLOAT}, 1600},
        {{10, 10, 6, VK_FORMAT_D16_UNORM}, 1200},
        {{10, 10, 1, VK_FORMAT_D32_SFLOAT}, 400},
        {{10, 10, 1, VK_FORMAT_D24_UNORM_S8_UINT}, 400},
        {{10, 10, 1, VK_FORMAT_D32_SFLOAT_S8_UINT}, 800},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(static_cast<int>(c.desc.format));
        RenderGraph graph;
        ImageHandle image = graph.createImage("image", c.desc);
        const bool depth =
            c.desc.format >= VK_FORMAT_D16_UNORM && c.desc.format <= VK_FORMAT_D32_SFLOAT_S8_UINT;
        graph.addPass("write", PassKind::Graphics,
                      [&](PassBuilder& b) {
                          image = b.write(image,
                                          depth ? ImageUsage(Usage::DepthAttachment)
                                                : ImageUsage(Usage::ColorAttachment),
                                          graph::Contents::Discard);
                      },
                      {});
        graph.requestOutput(image);
        const CompiledGraph& compiled = graph.compile();
        ASSERT_EQ(compiled.allocations.size(), 1u);
        EXPECT_EQ(compiled.allocations[0].size, c.bytes);
    }
    RenderGraph graph;
    BufferHandle buffer = graph.createBuffer("buffer", BufferDesc{12345});
    graph.addPass("fill", PassKind::Transfer,
                  [&](PassBuilder& b) {
                      buffer = b.write(buffer, Usage::TransferDst, graph::Contents::Discard);
                  },
                  {});
    graph.requestOutput(buffer);
    ASSERT_EQ(graph.compile().allocations.size(), 1u);
    EXPECT_EQ(graph.compiled().allocations[0].size, 12345u);
}

}  // namespace
}  // namespace shadowlab::graph::test
