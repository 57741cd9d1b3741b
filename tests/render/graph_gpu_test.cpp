// A small render graph executed on the device: results are correct, an unrequested pass is
// neither recorded nor allocated, and aliased transients do not corrupt each other.

#include "framework/gpu/frame_submitter.h"
#include "framework/graph/executor.h"
#include "framework/graph/typed_pass.h"
#include "framework/render/readback.h"
#include "tests/gpu/gpu_test_env.h"

namespace shadowlab::test {

using GraphGpuTest = GpuTest;
using graph::Usage;

namespace {
graph::BufferHandle fillPass(graph::RenderGraph& g, const std::string& name,
                             graph::BufferHandle target, uint32_t value, int* calls = nullptr) {
    struct Data {
        graph::BufferHandle out;
    };
    return graph::addTypedPass<Data>(
               g, name, graph::PassKind::Transfer,
               [&](graph::PassBuilder& b, Data& d) {
                   d.out = b.write(target, Usage::TransferDst, graph::Contents::Discard);
               },
               [value, calls](const Data& d, graph::PassContext& ctx) {
                   graph::BufferHandle out = d.out;
                   if (calls) ++*calls;
                   vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(out), 0, VK_WHOLE_SIZE, value);
               })
        .out;
}

graph::BufferHandle copyPass(graph::RenderGraph& g, const std::string& name,
                             graph::BufferHandle src, graph::BufferHandle dst) {
    struct Data {
        graph::BufferHandle out;
    };
    return graph::addTypedPass<Data>(
               g, name, graph::PassKind::Transfer,
               [&](graph::PassBuilder& b, Data& d) {
                   b.read(src, Usage::TransferSrc);
                   d.out = b.write(dst, Usage::TransferDst, graph::Contents::Discard);
               },
               [src](const Data& d, graph::PassContext& ctx) {
                   graph::BufferHandle out = d.out;
                   VkBufferCopy c{0, 0, ctx.bufferDesc(src).size};
                   vkCmdCopyBuffer(ctx.commandBuffer(), ctx.buffer(src), ctx.buffer(out), 1, &c);
               })
        .out;
}
}  // namespace

TEST_F(GraphGpuTest, ExecutesChainCullsUnrequestedAndAliasesSafely) {
    constexpr VkDeviceSize kBytes = 1 << 20;
    gpu::Buffer outA(device(), kBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
    gpu::Buffer outB(device(), kBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
    graph::GraphExecutor exec(device());
    int unusedCalls = 0;
    graph::RenderGraph g;
    // t1 -> t2 (t1 dies), then t3 is born and may take t1's bytes; t2 and t3 both survive.
    graph::BufferHandle t1 = fillPass(g, "fill1", g.createBuffer("t1", {kBytes}), 0x11111111u);
    graph::BufferHandle t2 = copyPass(g, "copy12", t1, g.createBuffer("t2", {kBytes}));
    graph::BufferHandle t3 = fillPass(g, "fill3", g.createBuffer("t3", {kBytes}), 0x33333333u);
    fillPass(g, "unused", g.createBuffer("unused", {kBytes * 4}), 0xdeadbeefu, &unusedCalls);
    render::addBufferReadback(g, t2, outA);
    render::addBufferReadback(g, t3, outB);

    gpu::FrameSubmitter frames(device(), 1);
    exec.record(g, frames.begin());
    frames.submit();
    frames.waitIdle();

    EXPECT_EQ(unusedCalls, 0);
    const auto& c = g.compiled();
    ASSERT_EQ(c.culled.size(), 1u);
    EXPECT_EQ(g.passName(c.culled[0]), "unused");
    EXPECT_LT(c.heapSize, 4 * kBytes) << "the culled pass's 4 MiB buffer must not be allocated";
    EXPECT_GT(exec.savedBytes(), 0u) << "t1 and t3 have disjoint lifetimes and should share memory";
    auto a = outA.read<uint32_t>();
    auto b = outB.read<uint32_t>();
    for (size_t i = 0; i < a.size(); i += 997) {
        ASSERT_EQ(a[i], 0x11111111u) << i;
        ASSERT_EQ(b[i], 0x33333333u) << i;
    }
    std::vector<std::string> timed;
    for (const auto& t : exec.timings()) timed.push_back(t.name);
    EXPECT_EQ(std::count(timed.begin(), timed.end(), "unused"), 0);
    EXPECT_EQ(std::count(timed.begin(), timed.end(), "copy12"), 1);
}

}  // namespace shadowlab::test
