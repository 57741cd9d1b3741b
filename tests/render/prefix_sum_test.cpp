// The GPU exclusive scan against a CPU scan: partial blocks, counts at and around the block
// size (where the padded output gets a block of its own), three levels, wrapping sums, split
// dispatches, and the input left unchanged. The large cases print their per-pass GPU times.

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/gpu/frame_submitter.h"
#include "framework/graph/executor.h"
#include "framework/render/prefix_sum.h"
#include "framework/render/readback.h"
#include "tests/gpu/gpu_test_env.h"

namespace shadowlab::test {

namespace {

constexpr uint32_t kBlock = render::kPrefixSumBlock;

// Test values as a function of their index, so that the large cases keep no host copies (in
// this VM every 256 MiB of fresh memory costs ~0.5 s of page faults). Roughly a quarter zeros
// (empty bins, as in compaction counts), the rest small or, with `wrap`, anywhere in uint32 so
// that the sums wrap many times.
struct RandomValues {
    uint32_t seed = 0;
    bool wrap = false;
    uint32_t operator()(uint32_t i) const {
        uint32_t x = (i + 1) * 0x9e3779b9u ^ seed * 0x85ebca6bu;
        x ^= x >> 16;
        x *= 0x7feb352du;
        x ^= x >> 15;
        x *= 0x846ca68bu;
        x ^= x >> 16;
        if ((x & 3u) == 0) return 0u;
        return wrap ? x : (x >> 2) % 1000u;
    }
};

struct ScanRun {
    uint32_t count = 0;
    // Against a CPU exclusive scan: the first wrong output (count + 1 when none) with its value
    // and the expected one, and the first input value that changed (count when none).
    uint32_t firstWrong = 0;
    uint32_t got = 0;
    uint32_t want = 0;
    uint32_t firstChangedInput = 0;
    std::vector<uint32_t> out;               // kept for short scans only
    std::vector<graph::PassTiming> timings;  // of the fastest frame after the first
    size_t passes = 0;
};

// GPU time of the scan passes (not the readback).
double totalMs(const std::vector<graph::PassTiming>& timings) {
    double total = 0.0;
    for (const graph::PassTiming& t : timings)
        if (t.name.rfind("readback", 0) != 0) total += t.gpuMs;
    return total;
}

template <typename Values>
ScanRun runScan(gpu::Device& device, const render::PrefixSum& scan, uint32_t count,
                const Values& value, const std::string& name = "scan", int frameCount = 1) {
    // A zero-sized buffer is invalid; count 0 scans a one-value buffer.
    VkDeviceSize inBytes = std::max<VkDeviceSize>(count, 1) * sizeof(uint32_t);
    gpu::Buffer input(device, inBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
    gpu::Buffer result(device, (VkDeviceSize(count) + 1) * sizeof(uint32_t),
                       VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
    // Both are host-visible and coherent: written and checked in place.
    auto* in = static_cast<uint32_t*>(input.mapped());
    const auto* out = static_cast<const uint32_t*>(result.mapped());
    for (uint32_t i = 0; i < count; ++i) in[i] = value(i);

    graph::RenderGraph g;
    graph::BufferHandle src = g.importBuffer("values", {inBytes}, {input.handle(), input.usage()});
    graph::BufferHandle dst = scan.add(g, src, count, name);
    EXPECT_EQ(g.bufferDesc(dst.resource).size, result.size());
    render::addBufferReadback(g, dst, result);

    // Frames after the first reuse the transients (the executor keeps them while the plan is
    // unchanged), so their times are the steady per-frame cost without first-touch page faults;
    // the fastest of them filters out other processes on the CPU that lavapipe runs on.
    ScanRun run;
    graph::GraphExecutor exec(device);
    gpu::FrameSubmitter frames(device, 1);
    for (int f = 0; f < frameCount; ++f) {
        exec.record(g, frames.begin());
        frames.submit();
        frames.waitIdle();
        std::vector<graph::PassTiming> t = exec.timings();
        if (f <= 1 || totalMs(t) < totalMs(run.timings)) run.timings = t;
    }
    run.passes = g.compiled().passes.size();

    run.count = count;
    run.firstWrong = count + 1;
    run.firstChangedInput = count;
    uint32_t sum = 0;
    for (uint32_t i = 0; i <= count; ++i) {
        if (out[i] != sum && run.firstWrong > count) {
            run.firstWrong = i;
            run.got = out[i];
            run.want = sum;
        }
        if (i == count) break;
        uint32_t v = value(i);
        if (in[i] != v && run.firstChangedInput == count) run.firstChangedInput = i;
        sum += v;
    }
    if (count < 64) run.out.assign(out, out + count + 1);
    return run;
}

void expectScan(const ScanRun& run) {
    EXPECT_EQ(run.firstWrong, run.count + 1)
        << "scan of " << run.count << " values: element " << run.firstWrong << " is " << run.got
        << ", want " << run.want << (run.firstWrong == run.count ? " (the total)" : "");
    EXPECT_EQ(run.firstChangedInput, run.count)
        << "the input of " << run.count << " values was modified";
}

void printTimings(uint32_t count, const ScanRun& run) {
    std::string passes;
    for (const graph::PassTiming& t : run.timings) {
        if (t.name.rfind("readback", 0) == 0) continue;
        char buf[96];
        std::snprintf(buf, sizeof buf, " %s %.2f", t.name.c_str(), t.gpuMs);
        passes += buf;
    }
    std::printf("[ scan of %u values: %.2f ms GPU |%s ]\n", count, totalMs(run.timings),
                passes.c_str());
}

}  // namespace

using PrefixSumTest = GpuTest;

TEST_F(PrefixSumTest, MatchesCpuScanForSmallAndPartialCounts) {
    render::PrefixSum scan(device());
    const uint32_t b = kBlock;
    for (uint32_t count : {0u, 1u, 2u, 3u, 5u, 255u, 1024u, 1025u, b - 1, b, b + 1, 3 * b + 17})
        expectScan(runScan(device(), scan, count, RandomValues{count}));
}

TEST_F(PrefixSumTest, MatchesCpuScanOverTwoLevels) {
    render::PrefixSum scan(device());
    for (uint32_t count : {1024u * 1024u + 3, 5 * kBlock, 5 * kBlock - 1}) {
        ScanRun run = runScan(device(), scan, count, RandomValues{count});
        expectScan(run);
        EXPECT_EQ(run.passes, 3u + 1u);  // block0, block1, add0 (+ the readback)
    }
}

TEST_F(PrefixSumTest, MatchesCpuScanOverThreeLevels) {
    render::PrefixSum scan(device());
    // b * b - 1 values (64M - 1) fill exactly b blocks, so the block sums (b of them) get the
    // extra block that holds only their total: level 2 scans 2 values. On lavapipe (128 MiB
    // maxStorageBufferRange) each level-0 pass takes two buffer windows.
    const uint32_t count = kBlock * kBlock - 1;
    ScanRun run = runScan(device(), scan, count, RandomValues{3});
    expectScan(run);
    EXPECT_EQ(run.passes, 5u + 1u);
}

TEST_F(PrefixSumTest, WrapsModulo2To32) {
    render::PrefixSum scan(device());
    for (uint32_t count : {2u, 5000u, 1024u * 1024u + 3})
        expectScan(runScan(device(), scan, count, RandomValues{7 + count, true}));
    const uint32_t top[] = {0xffffffffu, 0xffffffffu, 2u};
    ScanRun run = runScan(device(), scan, 3, [&](uint32_t i) { return top[i]; });
    EXPECT_EQ(run.out, (std::vector<uint32_t>{0u, 0xffffffffu, 0xfffffffeu, 0u}));
}

TEST_F(PrefixSumTest, SplitsPassesIntoDispatchesOverBufferWindows) {
    // At most 3 blocks per dispatch: 100k values need 13 blocks (5 dispatches, the last one
    // short), the add pass 12; 3 * b values 4 blocks, the last one holding only the total (its
    // dispatch reads no input).
    render::PrefixSum scan(device(), 3);
    for (uint32_t count : {100000u, 3 * kBlock, 7 * kBlock - 1})
        expectScan(runScan(device(), scan, count, RandomValues{count, true}));
}

TEST_F(PrefixSumTest, NamesPassesAndResourcesAfterThePrefix) {
    render::PrefixSum scan(device());
    ScanRun run = runScan(device(), scan, 1024u * 1024u + 3, RandomValues{1}, "counts");
    std::vector<std::string> names;
    for (const auto& t : run.timings) names.push_back(t.name);
    EXPECT_EQ(names, (std::vector<std::string>{"counts.block0", "counts.block1", "counts.add0",
                                               "readback.counts"}));
}

TEST_F(PrefixSumTest, RejectsCountsPastTheIndexRange) {
    render::PrefixSum scan(device());
    graph::RenderGraph g;
    graph::BufferHandle in = g.createBuffer("values", {16});
    EXPECT_THROW(scan.add(g, in, render::kPrefixSumMaxCount + 1), std::invalid_argument);
}

TEST_F(PrefixSumTest, LargeScans) {
    render::PrefixSum scan(device());
    for (uint32_t count : {4u << 20, (16u << 20) + 5}) {
        ScanRun run = runScan(device(), scan, count, RandomValues{count}, "scan", 4);
        expectScan(run);
        EXPECT_EQ(run.passes, 3u + 1u);
        printTimings(count, run);
    }
}

}  // namespace shadowlab::test
