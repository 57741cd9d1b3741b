#include "framework/render/prefix_sum.h"

#include <algorithm>
#include <stdexcept>

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"
#include "shaders/prefix_sum_add_comp.h"
#include "shaders/prefix_sum_block_comp.h"

namespace shadowlab::render {

namespace {

// Push constants of both shaders (16 bytes).
struct ScanPush {
    uint32_t count;
    uint32_t firstBlock;  // of the dispatch, where its buffer windows start
    uint32_t writeSums;   // block pass only
    uint32_t pad;
};

// Blocks covering the count + 1 outputs of a level.
uint32_t blocksFor(uint32_t count) {
    return count / kPrefixSumBlock + 1;
}

VkDeviceSize words(uint64_t n) {
    return VkDeviceSize(n) * sizeof(uint32_t);
}

// The bytes of values [begin, end) of a buffer: the window a dispatch binds (begin is a block
// start, so the offset is a multiple of 32 KiB, far above minStorageBufferOffsetAlignment).
struct Window {
    VkDeviceSize offset = 0;
    VkDeviceSize range = 0;
};
Window window(uint64_t begin, uint64_t end) {
    return {words(begin), words(end - begin)};
}

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

}  // namespace

PrefixSum::PrefixSum(gpu::Device& device, uint32_t maxGroupsPerDispatch) {
    // A dispatch's groups are bounded by maxComputeWorkGroupCount[0] (at least 65535), its
    // windows by maxStorageBufferRange (at least 128 MiB = 4096 blocks).
    const gpu::Features& f = device.features();
    uint32_t groups = f.maxComputeWorkGroupCount[0] ? f.maxComputeWorkGroupCount[0] : 65535;
    VkDeviceSize range = f.maxStorageBufferRange ? f.maxStorageBufferRange : (1u << 27);
    VkDeviceSize windowBlocks = range / words(kPrefixSumBlock);
    m_blocksPerDispatch = static_cast<uint32_t>(std::max<VkDeviceSize>(
        1, std::min<VkDeviceSize>({maxGroupsPerDispatch, groups, windowBlocks})));
    // Bindings as in the shaders: the block pass sees its input and output twice (uvec4 and
    // uint views), the add pass its data.
    m_block = gpu::createComputePipeline(device, kPrefixSumBlockCompSpv, sizeof(ScanPush));
    m_add = gpu::createComputePipeline(device, kPrefixSumAddCompSpv, sizeof(ScanPush));
}

graph::BufferHandle PrefixSum::add(graph::RenderGraph& graph, graph::BufferHandle input,
                                   uint32_t count, const std::string& name) const {
    if (count > kPrefixSumMaxCount)
        throw std::invalid_argument("PrefixSum '" + name + "': " + std::to_string(count) +
                                    " values, more than " + std::to_string(kPrefixSumMaxCount));
    return addLevel(graph, input, count, name, 0);
}

graph::BufferHandle PrefixSum::addLevel(graph::RenderGraph& graph, graph::BufferHandle input,
                                        uint32_t count, const std::string& name,
                                        uint32_t level) const {
    using graph::Usage;
    const std::string lv = std::to_string(level);
    const uint32_t blocks = blocksFor(count);
    const bool last = blocks == 1;
    graph::BufferHandle out =
        graph.createBuffer(level == 0 ? name : name + ".scan" + lv, {words(uint64_t(count) + 1)});
    graph::BufferHandle sums;
    if (!last)
        sums = graph.createBuffer(name + ".sums" + std::to_string(level + 1), {words(blocks)});

    struct BlockData {
        graph::BufferHandle out;
        graph::BufferHandle sums;
    };
    const BlockData scanned = graph::addTypedPass<BlockData>(
        graph, name + ".block" + lv, graph::PassKind::Compute,
        [&](graph::PassBuilder& b, BlockData& d) {
            b.read(input, Usage::Storage);
            d.out = b.write(out, Usage::Storage, graph::Contents::Discard);
            if (!last) d.sums = b.write(sums, Usage::Storage, graph::Contents::Discard);
        },
        [this, input, count, blocks, last](const BlockData& d, graph::PassContext& ctx) {
            VkBuffer in = ctx.buffer(input);
            VkBuffer out = ctx.buffer(d.out);
            VkBuffer sums = last ? out : ctx.buffer(d.sums);
            VkCommandBuffer cmd = ctx.commandBuffer();
            m_block.bind(cmd);
            for (uint32_t first = 0; first < blocks; first += m_blocksPerDispatch) {
                const uint32_t n = std::min(m_blocksPerDispatch, blocks - first);
                const uint64_t begin = uint64_t(first) * kPrefixSumBlock;
                const uint64_t end = begin + uint64_t(n) * kPrefixSumBlock;
                // A dispatch holding only the extra block past a multiple of the block size
                // reads no input; its input window must still be a valid range.
                Window src =
                    begin < count ? window(begin, std::min<uint64_t>(end, count)) : window(0, 1);
                Window dst = window(begin, std::min<uint64_t>(end, uint64_t(count) + 1));
                // The last level writes no sums, but the binding must hold a valid buffer.
                Window sum = last ? dst : Window{0, VK_WHOLE_SIZE};
                m_block.pushBuffer(cmd, 0, kStorage, in, src.offset, src.range);
                m_block.pushBuffer(cmd, 1, kStorage, out, dst.offset, dst.range);
                m_block.pushBuffer(cmd, 2, kStorage, sums, sum.offset, sum.range);
                m_block.pushBuffer(cmd, 3, kStorage, in, src.offset, src.range);
                m_block.pushBuffer(cmd, 4, kStorage, out, dst.offset, dst.range);
                ScanPush pc{count, first, last ? 0u : 1u, 0};
                m_block.pushConstants(cmd, &pc, sizeof pc);
                vkCmdDispatch(cmd, n, 1, 1);
            }
        });
    if (last) return scanned.out;

    // The scanned block sums: element b is the offset of block b (element [blocks] the total).
    graph::BufferHandle offsets = addLevel(graph, scanned.sums, blocks, name, level + 1);
    graph::BufferHandle partial = scanned.out;

    struct AddData {
        graph::BufferHandle out;
    };
    return graph::addTypedPass<AddData>(
               graph, name + ".add" + lv, graph::PassKind::Compute,
               [&](graph::PassBuilder& b, AddData& d) {
                   b.read(offsets, Usage::Storage);
                   d.out = b.write(partial, Usage::Storage);
               },
               [this, offsets, count, blocks](const AddData& d, graph::PassContext& ctx) {
                   VkBuffer data = ctx.buffer(d.out);
                   VkCommandBuffer cmd = ctx.commandBuffer();
                   m_add.bind(cmd);
                   m_add.pushBuffer(cmd, 1, kStorage, ctx.buffer(offsets));
                   // Block 0's offset is 0: blocks 1..blocks-1 only.
                   for (uint32_t first = 1; first < blocks; first += m_blocksPerDispatch) {
                       const uint32_t n = std::min(m_blocksPerDispatch, blocks - first);
                       const uint64_t begin = uint64_t(first) * kPrefixSumBlock;
                       const uint64_t end = begin + uint64_t(n) * kPrefixSumBlock;
                       Window w = window(begin, std::min<uint64_t>(end, uint64_t(count) + 1));
                       m_add.pushBuffer(cmd, 0, kStorage, data, w.offset, w.range);
                       m_add.pushBuffer(cmd, 2, kStorage, data, w.offset, w.range);
                       ScanPush pc{count, first, 0, 0};
                       m_add.pushConstants(cmd, &pc, sizeof pc);
                       vkCmdDispatch(cmd, n, 1, 1);
                   }
               })
        .out;
}

}  // namespace shadowlab::render
