#include <algorithm>
#include <cstring>
#include <numeric>

#include "framework/gpu/frame_submitter.h"
#include "framework/gpu/pipeline.h"
#include "framework/gpu/queries.h"
#include "framework/gpu/resources.h"
#include "framework/gpu/vk_check.h"
#include "shaders/fill_comp.h"
#include "tests/gpu/gpu_test_env.h"

namespace shadowlab::test {

using DeviceTest = GpuTest;

TEST_F(DeviceTest, ReportsNameDriverAndFeatures) {
    const auto& info = device().info();
    EXPECT_FALSE(info.name.empty());
    EXPECT_FALSE(info.driver.empty());
    EXPECT_GE(info.apiVersion, VK_API_VERSION_1_3);
    const auto& f = device().features();
    EXPECT_GE(f.maxImageDimension2D, 4096u);
    EXPECT_GT(f.maxStorageBufferRange, 0u);
    if (info.type == "cpu") {
        // lavapipe: what the probes measured (research/lavapipe-probes.md).
        EXPECT_TRUE(f.geometryShader);
        EXPECT_TRUE(f.fragmentStoresAndAtomics);
        EXPECT_TRUE(f.bufferInt64Atomics);
        EXPECT_FALSE(f.conservativeRasterization);
        EXPECT_TRUE(f.timestamps);
    }
}

TEST_F(DeviceTest, UnknownDeviceNameIsRefusedWithTheAvailableNames) {
    try {
        gpu::Device d({false, "no-such-gpu-xyz"});
        FAIL() << "expected an error";
    } catch (const gpu::GpuError& e) {
        EXPECT_NE(std::string(e.what()).find("no-such-gpu-xyz"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("available"), std::string::npos) << e.what();
    }
}

TEST_F(DeviceTest, BufferRoundTripThroughDeviceCopy) {
    std::vector<uint32_t> data(1000);
    std::iota(data.begin(), data.end(), 7u);
    gpu::Buffer a(device(), data.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    gpu::Buffer b(device(), data.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    a.upload(data.data(), data.size() * 4);
    device().oneShot([&](VkCommandBuffer cmd) {
        VkBufferCopy copy{0, 0, data.size() * 4};
        vkCmdCopyBuffer(cmd, a.handle(), b.handle(), 1, &copy);
    });
    EXPECT_EQ(b.read<uint32_t>(), data);
}

TEST_F(DeviceTest, ZeroSizedResourcesAreRefused) {
    EXPECT_THROW(gpu::Buffer(device(), 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT), gpu::GpuError);
    EXPECT_THROW(
        gpu::Image(device(), {0, 4, 1, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT}),
        gpu::GpuError);
    uint32_t tooBig = device().features().maxImageDimension2D + 1;
    EXPECT_THROW(
        gpu::Image(device(), {tooBig, 4, 1, VK_FORMAT_R8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT}),
        gpu::GpuError);
}

// More memory than a heap holds is refused before vkAllocateMemory, with the numbers; the
// device stays usable.
TEST_F(DeviceTest, OversizedAllocationIsRefusedWithTheNumbers) {
    const VkPhysicalDeviceMemoryProperties& m = device().memoryProperties();
    VkDeviceSize largest = 0;
    for (uint32_t i = 0; i < m.memoryHeapCount; ++i)
        largest = std::max(largest, m.memoryHeaps[i].size);
    const VkDeviceSize huge = largest + (VkDeviceSize(1) << 30);
    try {
        gpu::Heap heap(device(), huge, ~0u);
        FAIL() << "expected a refusal";
    } catch (const gpu::GpuError& e) {
        const std::string what = e.what();
        const VkDeviceSize mib = (huge + (VkDeviceSize(1) << 20) - 1) >> 20;
        EXPECT_NE(what.find("transient resources need " + std::to_string(mib) + " MiB"),
                  std::string::npos)
            << what;
        EXPECT_NE(what.find("MiB for it (heap"), std::string::npos) << what;
        EXPECT_NE(what.find(device().info().name), std::string::npos) << what;
    }
    gpu::Buffer small(device(), 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    EXPECT_EQ(small.size(), 256u);
}

// What this device already holds counts: two allocations that each fit the heap but not
// together are refused at the second, with the bytes in use; freeing makes room again.
TEST_F(DeviceTest, AllocationsAddUpAgainstTheHeap) {
    const VkPhysicalDeviceMemoryProperties& m = device().memoryProperties();
    const uint32_t type = device().memoryType(~0u, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    const uint32_t heap = m.memoryTypes[type].heapIndex;
    const VkDeviceSize size = m.memoryHeaps[heap].size;
    if (size > (VkDeviceSize(8) << 30)) GTEST_SKIP() << "a heap this large is not filled in a test";
    const VkDeviceSize before = device().allocatedBytes(heap);
    const VkDeviceSize part = (size - before) / 2 + (VkDeviceSize(64) << 20);
    {
        gpu::Heap first(device(), part, ~0u);
        EXPECT_EQ(device().allocatedBytes(heap), before + part);
        try {
            gpu::Heap second(device(), part, ~0u);
            FAIL() << "expected a refusal";
        } catch (const gpu::GpuError& e) {
            EXPECT_NE(std::string(e.what()).find("MiB in use"), std::string::npos) << e.what();
        }
    }
    EXPECT_EQ(device().allocatedBytes(heap), before);
    EXPECT_NO_THROW(gpu::Heap(device(), part, ~0u));
}

TEST_F(DeviceTest, ImageClearAndReadback) {
    gpu::Image img(device(), {16, 8, 1, VK_FORMAT_R32_SFLOAT,
                              VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    device().oneShot([&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
        b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.image = img.handle();
        b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             0, 0, nullptr, 0, nullptr, 1, &b);
        VkClearColorValue c{};
        c.float32[0] = 0.25f;
        vkCmdClearColorImage(cmd, img.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &c, 1,
                             &b.subresourceRange);
    });
    std::vector<uint8_t> bytes =
        gpu::readImage(device(), img, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    ASSERT_EQ(bytes.size(), 16u * 8u * 4u);
    for (size_t i = 0; i < 16 * 8; ++i) {
        float v;
        std::memcpy(&v, &bytes[i * 4], 4);
        ASSERT_EQ(v, 0.25f);
    }
}

TEST_F(DeviceTest, TimestampsMeasureRecordedWork) {
    if (!device().features().timestamps) GTEST_SKIP() << "device has no timestamps";
    gpu::TimestampPool pool(device(), 4);
    gpu::Buffer big(device(), 64u << 20, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    device().oneShot([&](VkCommandBuffer cmd) {
        pool.reset(cmd);
        uint32_t r = pool.begin(cmd, "fill");
        for (int i = 0; i < 8; ++i)
            vkCmdFillBuffer(cmd, big.handle(), 0, VK_WHOLE_SIZE, 0x12345678u);
        pool.end(cmd, r);
        uint32_t e = pool.begin(cmd, "empty");
        pool.end(cmd, e);
    });
    auto results = pool.results();
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(results[0].label, "fill");
    EXPECT_GT(results[0].ms, 0.0);  // 512 MiB of fills cannot take zero time
    EXPECT_GE(results[1].ms, 0.0);
}

TEST_F(DeviceTest, FrameSubmitterRunsFramesInFlight) {
    gpu::FrameSubmitter frames(device(), 2);
    gpu::Buffer buf(device(), 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    for (uint32_t i = 0; i < 5; ++i) {
        VkCommandBuffer cmd = frames.begin();
        vkCmdFillBuffer(cmd, buf.handle(), 0, VK_WHOLE_SIZE, i);
        frames.submit();
    }
    frames.waitIdle();
    EXPECT_EQ(frames.frameIndex(), 5u);
    EXPECT_EQ(buf.read<uint32_t>()[0], 4u);
    EXPECT_THROW(frames.submit(), gpu::GpuError);  // submit without begin
}

TEST_F(DeviceTest, ComputePipelineWithPushDescriptorsAndStatistics) {
    constexpr uint32_t kCount = 1000;
    gpu::Pipeline p = gpu::createComputePipeline(device(), kFillCompSpv, 8);
    gpu::Buffer buf(device(), kCount * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    gpu::PipelineStatsQuery stats(device());
    device().oneShot([&](VkCommandBuffer cmd) {
        stats.reset(cmd);
        stats.begin(cmd);
        p.bind(cmd);
        p.pushBuffer(cmd, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buf.handle());
        uint32_t pc[2] = {kCount, 5};
        p.pushConstants(cmd, pc, sizeof pc);
        vkCmdDispatch(cmd, gpu::groupCount(kCount, 64), 1, 1);
        stats.end(cmd);
    });
    auto data = buf.read<uint32_t>();
    for (uint32_t i = 0; i < kCount; ++i) ASSERT_EQ(data[i], i * 3 + 5) << i;
    if (stats.supported()) {
        // Whole groups run: 16 groups of 64 for 1000 items.
        EXPECT_EQ(stats.results().computeInvocations, 16u * 64u);
    }
}

}  // namespace shadowlab::test
