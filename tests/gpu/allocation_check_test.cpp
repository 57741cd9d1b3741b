// gpu::checkBuffer / checkImage / checkTogether against made-up limits (no device), and on the
// test device: a buffer or image it cannot hold is refused before Vulkan sees it, in one
// sentence with the numbers.

#include <functional>
#include <string>

#include "framework/gpu/allocation_check.h"
#include "framework/gpu/resources.h"
#include "framework/shadow/frame_runner.h"
#include "tests/gpu/gpu_test_env.h"

namespace shadowlab::test {

namespace {

constexpr VkDeviceSize kMiB = VkDeviceSize(1) << 20;

// lavapipe's limits (vulkaninfo), named so the sentences can be checked word for word.
gpu::AllocationLimits lavapipeLike() {
    gpu::AllocationLimits l;
    l.deviceName = "test device";
    l.maxBufferSize = (VkDeviceSize(4) << 30) - 1;
    l.maxMemoryAllocationSize = VkDeviceSize(2) << 30;
    l.deviceLocalHeap = VkDeviceSize(2) << 30;
    l.hostVisibleHeap = VkDeviceSize(3) << 30;
    l.maxImageDimension2D = 16384;
    l.maxImageArrayLayers = 2048;
    return l;
}

// The refusal's sentence, or "" when nothing was refused.
std::string refusal(const std::function<void()>& f) {
    try {
        f();
    } catch (const gpu::AllocationRefused& e) {
        return e.what();
    }
    return "";
}

// One sentence: no line break, no Vulkan call or source path as the raw errors had.
void expectOneCleanSentence(const std::string& s) {
    EXPECT_FALSE(s.empty());
    EXPECT_EQ(s.find('\n'), std::string::npos) << s;
    EXPECT_EQ(s.find("Vulkan call"), std::string::npos) << s;
    EXPECT_EQ(s.find("VK_"), std::string::npos) << s;
    EXPECT_EQ(s.find(".cpp"), std::string::npos) << s;
}

}  // namespace

TEST(AllocationCheck, BytesRoundTowardsTheSafeSide) {
    EXPECT_EQ(gpu::formatBytes(512), "512 bytes");
    EXPECT_EQ(gpu::formatBytes(kMiB), "1 MiB");
    EXPECT_EQ(gpu::formatBytes(kMiB + 1), "2 MiB");            // needed: rounded up
    EXPECT_EQ(gpu::formatBytes(2 * kMiB - 1, true), "1 MiB");  // allowed: rounded down
}

TEST(AllocationCheck, BuffersAgainstEveryLimit) {
    const gpu::AllocationLimits l = lavapipeLike();
    EXPECT_EQ(refusal([&] { gpu::checkBuffer(l, "the x buffer", l.maxMemoryAllocationSize); }), "");
    EXPECT_EQ(refusal([&] { gpu::checkBuffer(l, "the x buffer", 0); }),
              "the x buffer would be a buffer of 0 bytes");
    EXPECT_EQ(refusal([&] { gpu::checkBuffer(l, "the x buffer", VkDeviceSize(4) << 30); }),
              "the x buffer needs a buffer of 4096 MiB; device 'test device' allows at most "
              "4095 MiB in one buffer (maxBufferSize)");
    EXPECT_EQ(refusal([&] { gpu::checkBuffer(l, "the x buffer", l.maxMemoryAllocationSize + 1); }),
              "the x buffer needs a buffer of 2049 MiB; device 'test device' allows at most "
              "2048 MiB in one allocation (maxMemoryAllocationSize)");
    gpu::AllocationLimits small = l;
    small.maxMemoryAllocationSize = 0;  // not reported: the heap decides
    small.deviceLocalHeap = 100 * kMiB;
    EXPECT_EQ(refusal([&] { gpu::checkBuffer(small, "the x buffer", 101 * kMiB); }),
              "the x buffer needs a buffer of 101 MiB; device 'test device' has a memory heap of "
              "100 MiB for it");
    // Host-visible buffers go to their own heap.
    EXPECT_EQ(refusal([&] { gpu::checkBuffer(small, "the x buffer", 101 * kMiB, true); }), "");
    gpu::AllocationLimits none;  // nothing reported: nothing but the size 0 is refused
    EXPECT_EQ(refusal([&] { gpu::checkBuffer(none, "b", VkDeviceSize(1) << 40); }), "");
}

TEST(AllocationCheck, ImagesAgainstEveryLimit) {
    const gpu::AllocationLimits l = lavapipeLike();
    auto image = [&](uint32_t w, uint32_t h, uint32_t layers, VkFormat f) {
        return refusal([&] { gpu::checkImage(l, "the y image", w, h, layers, f); });
    };
    EXPECT_EQ(image(16384, 16384, 1, VK_FORMAT_R32_SFLOAT), "");  // 1024 MiB
    EXPECT_EQ(image(16385, 4, 1, VK_FORMAT_R8_UNORM),
              "the y image is an image of 16385x4 texels; device 'test device' allows at most "
              "16384 per side (maxImageDimension2D)");
    EXPECT_EQ(image(4, 4, 2049, VK_FORMAT_R8_UNORM),
              "the y image is an image of 2049 layers; device 'test device' allows at most 2048 "
              "(maxImageArrayLayers)");
    EXPECT_EQ(image(16384, 16384, 1, VK_FORMAT_R32G32B32A32_SFLOAT),
              "the y image (16384x16384 texels) needs 4096 MiB; device 'test device' allows at "
              "most 2048 MiB in one allocation (maxMemoryAllocationSize)");
    EXPECT_EQ(image(0, 4, 1, VK_FORMAT_R8_UNORM), "the y image would be an empty image (0x4)");
    EXPECT_EQ(refusal([&] { gpu::checkTogether(l, "the z images", l.deviceLocalHeap + 1); }),
              "the z images need 2049 MiB together; device 'test device' has a memory heap of "
              "2048 MiB for them");
}

// What every frame allocates, before any GPU object exists: 16384^2 is refused on lavapipe's
// limits at its first G-buffer image; 1080p passes.
TEST(AllocationCheck, FrameSizesBeforeAnyGpuWork) {
    const gpu::AllocationLimits l = lavapipeLike();
    EXPECT_EQ(refusal([&] { shadow::FrameRunner::checkFrameSize(l, 1920, 1080); }), "");
    const std::string s = refusal([&] { shadow::FrameRunner::checkFrameSize(l, 16384, 16384); });
    EXPECT_EQ(s,
              "the G-buffer position image (16384x16384 texels) needs 4096 MiB; device 'test "
              "device' allows at most 2048 MiB in one allocation (maxMemoryAllocationSize)");
    // Each image fits, the five G-buffer attachments together do not.
    const std::string together =
        refusal([&] { shadow::FrameRunner::checkFrameSize(l, 8192, 8192); });
    EXPECT_NE(together.find("the G-buffer's five images at 8192x8192 need 2560 MiB together"),
              std::string::npos)
        << together;
    expectOneCleanSentence(together);
}

using AllocationCheckDevice = GpuTest;

// On the test device: refused before vkCreateBuffer / vkCreateImage (no Vulkan result, no
// validation error), and the device stays usable.
TEST_F(AllocationCheckDevice, OversizedResourcesAreRefusedBeforeVulkan) {
    const gpu::AllocationLimits& l = device().allocationLimits();
    EXPECT_EQ(l.deviceName, device().info().name);
    EXPECT_EQ(l.maxImageDimension2D, device().features().maxImageDimension2D);
    ASSERT_GT(l.maxBufferSize, 0u) << "Vulkan 1.3 reports maintenance4's maxBufferSize";
    const std::string buffer = refusal([&] {
        gpu::Buffer b(device(), l.maxBufferSize + 1, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                      gpu::MemoryUse::Readback, "the test's readback");
    });
    EXPECT_EQ(buffer.rfind("the test's readback needs a buffer of ", 0), 0u) << buffer;
    EXPECT_NE(buffer.find(device().info().name), std::string::npos) << buffer;
    expectOneCleanSentence(buffer);
    const uint32_t side = l.maxImageDimension2D;
    gpu::ImageCreate huge{side,
                          side,
                          1,
                          VK_FORMAT_R32G32B32A32_SFLOAT,
                          VK_IMAGE_USAGE_SAMPLED_BIT,
                          false,
                          "the test's image"};
    const std::string image = refusal([&] { gpu::Image img(device(), huge); });
    if (VkDeviceSize(side) * side * 16 > l.maxMemoryAllocationSize) {
        EXPECT_EQ(image.rfind("the test's image (", 0), 0u) << image;
        expectOneCleanSentence(image);
    }
    gpu::Buffer small(device(), 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    EXPECT_EQ(small.size(), 256u);
}

}  // namespace shadowlab::test
