#include "framework/gpu/queries.h"

#include "framework/gpu/device.h"
#include "framework/gpu/vk_check.h"

namespace shadowlab::gpu {

TimestampPool::TimestampPool(Device& device, uint32_t maxRegions)
    : m_device(device), m_max(maxRegions) {
    if (!device.features().timestamps) return;
    VkQueryPoolCreateInfo ci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    ci.queryCount = 3 * maxRegions;  // begin, end, and begin's flush (see begin())
    SL_VK_CHECK(vkCreateQueryPool(device.handle(), &ci, nullptr, &m_pool));
}

TimestampPool::~TimestampPool() {
    if (m_pool) vkDestroyQueryPool(m_device.handle(), m_pool, nullptr);
}

void TimestampPool::reset(VkCommandBuffer cmd) {
    m_labels.clear();
    if (m_pool) vkCmdResetQueryPool(cmd, m_pool, 0, 3 * m_max);
}

uint32_t TimestampPool::begin(VkCommandBuffer cmd, std::string label) {
    if (m_labels.size() >= m_max) throw GpuError("too many timestamp regions in one frame");
    uint32_t region = static_cast<uint32_t>(m_labels.size());
    m_labels.push_back(std::move(label));
    // ALL_COMMANDS: the pass's time starts once the work before it finished (passes are
    // serialised by barriers anyway). The second stamp is for lavapipe, where a timestamp is
    // binned into the rasteriser's scene and taken only at the next flush, which every
    // non-TOP_OF_PIPE stamp causes: without it the begin stamp of a compute or transfer pass
    // was taken after the work (which does not go through the scene), and a 16M-element scan
    // measured 0.02 ms. Elsewhere it costs one timestamp.
    if (m_pool) {
        vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, m_pool, 3 * region);
        vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, m_pool, 3 * region + 2);
    }
    return region;
}

void TimestampPool::end(VkCommandBuffer cmd, uint32_t region) {
    if (m_pool)
        vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, m_pool, 3 * region + 1);
}

std::vector<TimestampPool::Region> TimestampPool::results() const {
    std::vector<Region> out;
    if (!m_pool || m_labels.empty()) return out;
    std::vector<uint64_t> ticks(3 * m_labels.size());
    SL_VK_CHECK(
        vkGetQueryPoolResults(m_device.handle(), m_pool, 0, static_cast<uint32_t>(ticks.size()),
                              ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    uint32_t bits = m_device.features().timestampValidBits;
    uint64_t mask = bits >= 64 ? ~0ull : ((1ull << bits) - 1);
    double period = m_device.features().timestampPeriodNs;
    for (size_t i = 0; i < m_labels.size(); ++i) {
        uint64_t delta = (ticks[3 * i + 1] - ticks[3 * i]) & mask;  // wraps within valid bits
        out.push_back({m_labels[i], double(delta) * period * 1e-6});
    }
    return out;
}

PipelineStatsQuery::PipelineStatsQuery(Device& device) : m_device(device) {
    if (!device.features().pipelineStatistics) return;
    VkQueryPoolCreateInfo ci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    ci.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    ci.queryCount = 1;
    ci.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_VERTICES_BIT |
                            VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_PRIMITIVES_BIT |
                            VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT |
                            VK_QUERY_PIPELINE_STATISTIC_CLIPPING_PRIMITIVES_BIT |
                            VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT |
                            VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT;
    SL_VK_CHECK(vkCreateQueryPool(device.handle(), &ci, nullptr, &m_pool));
}

PipelineStatsQuery::~PipelineStatsQuery() {
    if (m_pool) vkDestroyQueryPool(m_device.handle(), m_pool, nullptr);
}

void PipelineStatsQuery::reset(VkCommandBuffer cmd) {
    if (m_pool) vkCmdResetQueryPool(cmd, m_pool, 0, 1);
}
void PipelineStatsQuery::begin(VkCommandBuffer cmd) {
    if (m_pool) vkCmdBeginQuery(cmd, m_pool, 0, 0);
}
void PipelineStatsQuery::end(VkCommandBuffer cmd) {
    if (m_pool) vkCmdEndQuery(cmd, m_pool, 0);
}

PipelineStatsQuery::Stats PipelineStatsQuery::results() const {
    Stats s;
    if (!m_pool) return s;
    uint64_t v[6] = {};
    SL_VK_CHECK(vkGetQueryPoolResults(m_device.handle(), m_pool, 0, 1, sizeof v, v, sizeof v,
                                      VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    // Results come in bit order of the enabled statistics.
    s.inputVertices = v[0];
    s.inputPrimitives = v[1];
    s.vertexInvocations = v[2];
    s.clippingPrimitives = v[3];
    s.fragmentInvocations = v[4];
    s.computeInvocations = v[5];
    return s;
}

}  // namespace shadowlab::gpu
