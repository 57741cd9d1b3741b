#pragma once
// GPU timestamps around labelled regions and pipeline-statistics queries.

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace shadowlab::gpu {

class Device;

// Records a timestamp before and after each region of one command buffer. Reset on the host
// (hostQueryReset) or with vkCmdResetQueryPool at the start of recording.
class TimestampPool {
  public:
    TimestampPool(Device& device, uint32_t maxRegions);
    ~TimestampPool();
    TimestampPool(const TimestampPool&) = delete;
    TimestampPool& operator=(const TimestampPool&) = delete;

    void reset(VkCommandBuffer cmd);  // call once before the first region
    // Returns the region index. The interval covers all work recorded between begin and end,
    // from the moment the work before it finished.
    uint32_t begin(VkCommandBuffer cmd, std::string label);
    void end(VkCommandBuffer cmd, uint32_t region);

    struct Region {
        std::string label;
        double ms = 0.0;
    };
    // After the command buffer completed. Empty when the device has no timestamps.
    std::vector<Region> results() const;
    bool supported() const { return m_pool != VK_NULL_HANDLE; }

  private:
    Device& m_device;
    VkQueryPool m_pool = VK_NULL_HANDLE;
    uint32_t m_max = 0;
    std::vector<std::string> m_labels;
};

// Pipeline statistics around one region (vertex/primitive/fragment/compute invocations).
// Note: on lavapipe the fragment count is in 4x4 blocks before the depth test.
class PipelineStatsQuery {
  public:
    explicit PipelineStatsQuery(Device& device);
    ~PipelineStatsQuery();
    PipelineStatsQuery(const PipelineStatsQuery&) = delete;
    PipelineStatsQuery& operator=(const PipelineStatsQuery&) = delete;

    bool supported() const { return m_pool != VK_NULL_HANDLE; }
    void reset(VkCommandBuffer cmd);
    void begin(VkCommandBuffer cmd);
    void end(VkCommandBuffer cmd);

    struct Stats {
        uint64_t inputVertices = 0, inputPrimitives = 0, vertexInvocations = 0;
        uint64_t clippingPrimitives = 0, fragmentInvocations = 0, computeInvocations = 0;
    };
    Stats results() const;

  private:
    Device& m_device;
    VkQueryPool m_pool = VK_NULL_HANDLE;
};

}  // namespace shadowlab::gpu
