#pragma once
// Exclusive prefix sum (scan) of uint32 values as render-graph passes, for compaction and
// allocation passes that turn per-item counts into offsets on the GPU the same frame.

#include <cstdint>
#include <string>

#include "framework/gpu/pipeline.h"
#include "framework/graph/render_graph.h"

namespace shadowlab::gpu {
class Device;
}

namespace shadowlab::render {

// Values one workgroup scans (64 invocations x 128 consecutive values); must match
// prefix_sum_block.comp and prefix_sum_add.comp.
constexpr uint32_t kPrefixSumBlock = 8192;
// Keeps the shaders' uint indices (count + a block) from overflowing; the input alone would be
// 16 GiB.
constexpr uint32_t kPrefixSumMaxCount = 0xffffffffu - 2 * kPrefixSumBlock;

// Work-efficient multi-level block scan: level 0 scans blocks of kPrefixSumBlock values into
// the output and writes each block's total; the totals are scanned the same way (one pass per
// level) until one block remains, then add passes push the scanned block offsets back down.
// Passes: 1 up to 8191 values, 3 below 8191 * 8192 (~64M), 5 beyond. Level 0 reads the input
// once and the output is written, read and written again; the levels above are ~1/8192 of that.
class PrefixSum {
  public:
    // Each pass splits into dispatches of at most maxGroupsPerDispatch blocks, fewer where the
    // device's maxComputeWorkGroupCount[0] or maxStorageBufferRange (each dispatch binds a
    // window of the buffers) ask for it. Tests lower it to exercise the splitting.
    explicit PrefixSum(gpu::Device& device, uint32_t maxGroupsPerDispatch = 0xffffffffu);
    PrefixSum(const PrefixSum&) = delete;
    PrefixSum& operator=(const PrefixSum&) = delete;

    // Adds passes computing the exclusive prefix sum of `count` uint32 values of buffer `input`
    // (read only, as a storage buffer) into a new transient buffer of (count + 1) uint32 values
    // whose last element is the total. Returns that buffer's handle. `name` prefixes the passes
    // and resources ("<name>.block0", "<name>.sums1", "<name>.add0", ...; the result is
    // "<name>"). Sums wrap modulo 2^32. count 0 gives one value, 0. Throws
    // std::invalid_argument above kPrefixSumMaxCount.
    graph::BufferHandle add(graph::RenderGraph& graph, graph::BufferHandle input, uint32_t count,
                            const std::string& name = "scan") const;

  private:
    graph::BufferHandle addLevel(graph::RenderGraph& graph, graph::BufferHandle input,
                                 uint32_t count, const std::string& name, uint32_t level) const;

    gpu::Pipeline m_block;
    gpu::Pipeline m_add;
    uint32_t m_blocksPerDispatch = 1;
};

}  // namespace shadowlab::render
