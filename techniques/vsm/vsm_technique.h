#pragma once
// The virtual shadow map technique's class, shared by its two sources: vsm_technique.cpp (set-up,
// the host's part of a frame, the frame's pass list, counters and the registration) and
// vsm_passes.cpp (the passes: marking and allocation, binning, the apply and the density).
// Internal to techniques/vsm: the registry is the technique's interface.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "framework/gpu/device.h"
#include "framework/gpu/pipeline.h"
#include "framework/gpu/resources.h"
#include "framework/graph/render_graph.h"
#include "framework/shadow/technique.h"
#include "techniques/shadowmap/map_filter.h"
#include "techniques/vsm/vsm_interface.h"
#include "techniques/vsm/vsm_layout.h"

namespace shadowlab::vsm {

inline constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
inline constexpr auto kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
inline constexpr auto kRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

// Compute -> compute and indirect-command visibility between the dispatches of one pass.
void computeBarrier(VkCommandBuffer cmd);

// The persistent buffers as one frame's graph sees them (every pass declares what it touches,
// so the graph orders and synchronises them), and the frame's page requests.
struct Bufs {
    graph::BufferHandle state, table, free, dirty, pairs, owner, request, requests;
};

class VsmTechnique final : public shadow::ShadowTechnique {
  public:
    VsmTechnique(gpu::Device& device, const shadow::ParamSet& p);
    ~VsmTechnique() override { vkDestroySampler(m_device.handle(), m_sampler, nullptr); }

    shadow::TechniqueOutput addPasses(shadow::FrameContext& ctx) override;
    std::map<std::string, double> counters() const override;
    uint64_t persistentBytes() const override {
        return m_poolBytes + m_table.size() + m_state.size() + m_free.size() + m_dirty.size() +
               m_owner.size() + m_pairs.size() + m_levels.size() + m_drawTable.size();
    }

  private:
    void prepareFrame(const shadow::FrameContext& ctx);
    [[nodiscard]] Bufs importBuffers(graph::RenderGraph& g, uint64_t requestBytes) const;
    [[nodiscard]] VsmPush framePush(const shadow::FrameContext& ctx) const;
    [[nodiscard]] Bufs addMarkAndAlloc(shadow::FrameContext& ctx, Bufs in, const VsmPush& pc);
    [[nodiscard]] Bufs addBin(shadow::FrameContext& ctx, Bufs in, VsmPush pc);
    [[nodiscard]] graph::ImageHandle addDensity(shadow::FrameContext& ctx, const Bufs& bufs,
                                                VsmPush pc);
    [[nodiscard]] graph::ImageHandle addApply(shadow::FrameContext& ctx, Bufs bufs,
                                              graph::ImageHandle pool, const VsmPush& pc);
    void bindAlloc(VkCommandBuffer cmd, graph::PassContext& c, const Bufs& d,
                   graph::BufferHandle request) const;
    void recordAlloc(graph::PassContext& c, const Bufs& d, VsmPush pc, bool init) const;

    gpu::Device& m_device;
    LayoutSettings m_layout;
    shadowmap::MapFilter m_filter;
    uint32_t m_poolPages;
    uint32_t m_tilesPerRow;
    bool m_cache;
    float m_texelsPerFootprint;  // vsm.density (vsmLevelFor)
    uint32_t m_fitSteps;         // vsm.fit: half-level steps the pool fit may take
    gpu::Pipeline m_mark, m_alloc, m_bin, m_apply, m_clear, m_render;
    std::optional<gpu::Pipeline> m_density;      // vsm.stats
    std::optional<gpu::Pipeline> m_renderAlpha;  // built for the first scene with alpha tests
    VkSampler m_sampler = VK_NULL_HANDLE;
    // Kept between frames: the page table, the pool's state and free stack, the pool itself.
    gpu::Buffer m_table, m_state, m_free, m_dirty, m_owner, m_pairs, m_stateHost;
    gpu::Buffer m_levels, m_light, m_moved, m_drawTable;
    gpu::Image m_pool;
    uint64_t m_poolBytes = 0;
    uint32_t m_pairCapacity = 0;
    // Host state of the cache: the epoch, the scene last drawn, its meshes' prints.
    std::optional<LayoutEpoch> m_epoch;
    const render::GpuScene* m_scene = nullptr;
    std::vector<MeshPrint> m_prints;
    uint32_t m_triangles = 0;
    uint32_t m_frame = 0;
    bool m_needInit = true, m_invalidate = true;
    uint32_t m_levelCount = 1;
    VsmState m_last{};
};

}  // namespace shadowlab::vsm
