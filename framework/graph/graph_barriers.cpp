// Barrier derivation: walks the surviving passes in execution order, tracking per resource what
// has been written and which reads were made visible since, and emits a barrier wherever the
// next use is not already covered.

#include <algorithm>

#include "framework/graph/graph_internal.h"

namespace shadowlab::graph {

namespace {

struct ResourceState {
    // False only for a transient buffer before its first use: there is nothing to wait for.
    bool hasHistory = false;
    // The scope of the last write, or of the last layout transition (whose own writes Vulkan
    // makes available, so its access is 0). writeAccess is always produced by writeStage, which
    // keeps every barrier's srcAccess supported by its srcStage.
    VkPipelineStageFlags writeStage = 0;
    VkAccessFlags writeAccess = 0;
    // Reads since then. Each was behind a barrier that made the write available and visible to it.
    VkPipelineStageFlags readStages = 0;
    VkAccessFlags readAccess = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool writtenInGraph = false;

    // What a write or transition must wait for. After reads it chains through them: they already
    // waited for the write, which is already available.
    VkPipelineStageFlags hazardStage() const { return readStages != 0 ? readStages : writeStage; }
    VkAccessFlags hazardAccess() const { return readStages != 0 ? 0 : writeAccess; }
};

// Every use one pass makes of one resource, merged.
struct MergedUse {
    uint32_t resource = 0;
    VkPipelineStageFlags stage = 0;
    VkAccessFlags access = 0;
    std::vector<VkImageLayout> layouts;  // distinct
    bool write = false;
};

std::vector<MergedUse> mergeUses(const detail::PassNode& pass,
                                 const std::vector<detail::ResourceNode>& resources) {
    std::vector<MergedUse> merged;
    for (const PassUse& use : pass.uses) {
        const uint32_t r = use.handle.resource;
        auto it = std::find_if(merged.begin(), merged.end(),
                               [r](const MergedUse& m) { return m.resource == r; });
        if (it == merged.end()) {
            merged.push_back(MergedUse{r, 0, 0, {}, false});
            it = merged.end() - 1;
        }
        const detail::AccessInfo info = detail::accessFor(use.usage, pass.kind, use.write);
        it->stage |= info.stage;
        it->access |= info.access;
        it->write = it->write || use.write;
        if (resources[r].type == ResourceType::Image &&
            std::find(it->layouts.begin(), it->layouts.end(), info.layout) == it->layouts.end()) {
            it->layouts.push_back(info.layout);
        }
    }
    std::sort(merged.begin(), merged.end(),
              [](const MergedUse& a, const MergedUse& b) { return a.resource < b.resource; });
    return merged;
}

ResourceState initialState(const detail::ResourceNode& r) {
    ResourceState s;
    if (r.imported) {
        // Whatever happened before the graph (uploads, last frame) is unknown, so wait for all.
        s.hasHistory = true;
        s.writeStage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
        s.writeAccess = VK_ACCESS_MEMORY_WRITE_BIT;
        if (r.type == ResourceType::Image) s.layout = r.importedImage.initialLayout;
    } else if (r.type == ResourceType::Image) {
        // The first use transitions from UNDEFINED, which must still be a barrier.
        s.hasHistory = true;
        s.writeStage = VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT;
    }
    return s;
}

Barrier makeBarrier(uint32_t resource, ResourceType type, VkPipelineStageFlags srcStage,
                    VkAccessFlags srcAccess, VkPipelineStageFlags dstStage, VkAccessFlags dstAccess,
                    VkImageLayout oldLayout, VkImageLayout newLayout) {
    Barrier b;
    b.resource = resource;
    b.type = type;
    b.srcStage = srcStage != 0 ? srcStage : VkPipelineStageFlags{VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT};
    b.srcAccess = srcAccess;
    b.dstStage = dstStage;
    b.dstAccess = dstAccess;
    if (type == ResourceType::Image) {
        b.oldLayout = oldLayout;
        b.newLayout = newLayout;
    }
    return b;
}

}  // namespace

void RenderGraph::Impl::planBarriers(CompiledGraph& out) const {
    std::vector<ResourceState> states;
    states.reserve(m_resources.size());
    for (const detail::ResourceNode& r : m_resources) states.push_back(initialState(r));

    for (CompiledPass& cp : out.passes) {
        for (const MergedUse& use : mergeUses(m_passes[cp.pass], m_resources)) {
            const ResourceType type = m_resources[use.resource].type;
            const bool image = type == ResourceType::Image;
            const VkImageLayout layout =
                image ? detail::mergeLayouts(use.layouts) : VK_IMAGE_LAYOUT_UNDEFINED;
            if (image) cp.layouts.push_back(ImageLayoutInPass{use.resource, layout});
            ResourceState& s = states[use.resource];
            const VkAccessFlags writeAccess = use.access & detail::kWriteAccessMask;

            if (!s.hasHistory) {
                s.hasHistory = true;
                s.writeStage = use.stage;
                s.writeAccess = writeAccess;
                s.readStages = use.write ? 0 : use.stage;
                s.readAccess = use.write ? 0 : use.access;
                s.writtenInGraph = s.writtenInGraph || use.write;
                continue;
            }

            const bool layoutChange = image && s.layout != layout;
            if (use.write || layoutChange) {
                // WAW, WAR or a layout transition (which writes the image too).
                cp.barriers.push_back(makeBarrier(use.resource, type, s.hazardStage(),
                                                  s.hazardAccess(), use.stage, use.access, s.layout,
                                                  layout));
                s.writeStage = use.stage;
                if (use.write) {
                    s.writeAccess = writeAccess;
                    s.readStages = 0;
                    s.readAccess = 0;
                    s.writtenInGraph = true;
                } else {
                    s.writeAccess = 0;
                    s.readStages = use.stage;
                    s.readAccess = use.access;
                }
                s.layout = layout;
                continue;
            }
            const bool covered =
                (use.stage & ~s.readStages) == 0 && (use.access & ~s.readAccess) == 0;
            if (!covered) {
                // RAW, or a read at a stage the earlier barriers did not make the data visible to.
                cp.barriers.push_back(makeBarrier(use.resource, type, s.writeStage, s.writeAccess,
                                                  use.stage, use.access, s.layout, layout));
                s.readStages |= use.stage;
                s.readAccess |= use.access;
            }
        }
    }

    for (uint32_t r = 0; r < m_resources.size(); ++r) {
        const detail::ResourceNode& node = m_resources[r];
        const ResourceState& s = states[r];
        if (!node.imported) continue;
        if (node.type == ResourceType::Image) {
            const VkImageLayout finalLayout = node.importedImage.finalLayout;
            if (finalLayout == VK_IMAGE_LAYOUT_UNDEFINED || finalLayout == s.layout) continue;
            out.finalBarriers.push_back(makeBarrier(
                r, node.type, s.hazardStage(), s.hazardAccess(), VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT, s.layout, finalLayout));
        } else if (s.writtenInGraph) {
            // Makes the writes available for whoever reads the buffer after the graph; host reads
            // additionally need the executor's host barrier.
            out.finalBarriers.push_back(makeBarrier(
                r, node.type, s.hazardStage(), s.hazardAccess(), VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                VK_ACCESS_MEMORY_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_UNDEFINED));
        }
    }
}

void RenderGraph::Impl::collectUsageFlags(CompiledGraph& out) const {
    out.imageUsage.assign(m_resources.size(), 0);
    out.bufferUsage.assign(m_resources.size(), 0);
    for (const CompiledPass& cp : out.passes) {
        for (const PassUse& use : m_passes[cp.pass].uses) {
            const uint32_t r = use.handle.resource;
            if (m_resources[r].type == ResourceType::Image) {
                out.imageUsage[r] |= detail::imageUsageFlag(use.usage);
            } else {
                out.bufferUsage[r] |= detail::bufferUsageFlag(use.usage);
            }
        }
    }
}

}  // namespace shadowlab::graph
