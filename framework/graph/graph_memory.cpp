// Transient memory: lifetimes in execution order and greedy placement into one aliased heap.

#include <algorithm>

#include "framework/gpu/formats.h"
#include "framework/graph/graph_internal.h"

namespace shadowlab::graph {

namespace {

constexpr VkDeviceSize kDefaultAlignment = 256;
// Formats outside the estimate table are assumed as wide as the widest one in it.
constexpr VkDeviceSize kUnknownTexelBytes = 16;

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

struct Placement {
    uint32_t resource = 0;
    uint32_t first = 0;
    uint32_t last = 0;
    VkDeviceSize size = 0;
    VkDeviceSize alignment = 1;
    VkDeviceSize offset = 0;
};

bool lifetimesOverlap(const Placement& a, const Placement& b) {
    return a.first <= b.last && b.first <= a.last;
}

bool rangesOverlap(VkDeviceSize offset, VkDeviceSize size, const Placement& p) {
    return offset < p.offset + p.size && p.offset < offset + size;
}

MemoryRequirement estimate(const detail::ResourceNode& r) {
    if (r.type == ResourceType::Buffer) return {r.buffer.size, kDefaultAlignment};
    VkDeviceSize texel = gpu::bytesPerTexel(r.image.format);
    if (texel == 0) texel = kUnknownTexelBytes;
    return {VkDeviceSize{r.image.width} * r.image.height * r.image.layers * texel,
            kDefaultAlignment};
}

}  // namespace

void RenderGraph::Impl::planMemory(CompiledGraph& out, const MemoryQuery& memory) const {
    constexpr uint32_t kUnused = ~0u;
    std::vector<uint32_t> first(m_resources.size(), kUnused);
    std::vector<uint32_t> last(m_resources.size(), 0);
    for (uint32_t i = 0; i < out.passes.size(); ++i) {
        for (const PassUse& use : m_passes[out.passes[i].pass].uses) {
            const uint32_t r = use.handle.resource;
            if (first[r] == kUnused) first[r] = i;
            last[r] = i;
        }
    }

    std::vector<Placement> items;
    for (uint32_t r = 0; r < m_resources.size(); ++r) {
        if (m_resources[r].imported || first[r] == kUnused) continue;
        const MemoryRequirement req = memory ? memory(r) : estimate(m_resources[r]);
        items.push_back(
            Placement{r, first[r], last[r], req.size, std::max<VkDeviceSize>(req.alignment, 1), 0});
    }

    // Largest first leaves the fewest holes; ties by resource keep the plan deterministic.
    std::vector<size_t> byDescendingSize(items.size());
    for (size_t i = 0; i < items.size(); ++i) byDescendingSize[i] = i;
    std::sort(byDescendingSize.begin(), byDescendingSize.end(), [&](size_t a, size_t b) {
        if (items[a].size != items[b].size) return items[a].size > items[b].size;
        return items[a].resource < items[b].resource;
    });

    std::vector<const Placement*> placed;
    for (size_t index : byDescendingSize) {
        Placement& item = items[index];
        std::vector<const Placement*> live;
        for (const Placement* p : placed) {
            if (lifetimesOverlap(item, *p)) live.push_back(p);
        }
        // The lowest free offset is either 0 or just past a live placement.
        std::vector<VkDeviceSize> candidates{0};
        for (const Placement* p : live) {
            candidates.push_back(alignUp(p->offset + p->size, item.alignment));
        }
        std::sort(candidates.begin(), candidates.end());
        for (VkDeviceSize offset : candidates) {
            const bool free = std::none_of(live.begin(), live.end(), [&](const Placement* p) {
                return rangesOverlap(offset, item.size, *p);
            });
            if (free) {
                item.offset = offset;
                break;
            }
        }
        placed.push_back(&item);
    }

    for (const Placement& item : items) {
        out.allocations.push_back(
            Allocation{item.resource, item.offset, item.size, item.first, item.last});
        out.heapSize = std::max(out.heapSize, item.offset + item.size);
        out.unaliasedSize += item.size;
    }
}

}  // namespace shadowlab::graph
