#pragma once
// Internal state of RenderGraph shared by its translation units. Not part of the public API.

#include <string>
#include <utility>
#include <vector>

#include "framework/graph/render_graph.h"

namespace shadowlab::graph::detail {

struct PassNode {
    std::string name;
    PassKind kind = PassKind::Graphics;
    ExecuteFn execute;
    std::vector<PassUse> uses;
    bool sideEffect = false;
};

struct ResourceNode {
    std::string name;
    ResourceType type = ResourceType::Image;
    bool imported = false;
    ImageDesc image;
    BufferDesc buffer;
    ImportedImage importedImage;
    ImportedBuffer importedBuffer;
    // writers[v - 1] produced version v, so the latest version is writers.size().
    std::vector<PassId> writers;
    uint32_t latestVersion() const { return static_cast<uint32_t>(writers.size()); }
};

// The synchronisation scope and layout one use needs.
struct AccessInfo {
    VkPipelineStageFlags stage = 0;
    VkAccessFlags access = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

inline constexpr VkAccessFlags kWriteAccessMask =
    VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT |
    VK_ACCESS_HOST_WRITE_BIT | VK_ACCESS_MEMORY_WRITE_BIT;

// usage.cpp: the Usage tables (which resource type supports a usage: render_graph.h).
bool isReadOnly(Usage usage);
// Empty when the usage is allowed in this kind of pass, otherwise why not.
const char* kindMismatch(Usage usage, PassKind kind);
AccessInfo accessFor(Usage usage, PassKind kind, bool write);
VkImageUsageFlags imageUsageFlag(Usage usage);
VkBufferUsageFlags bufferUsageFlag(Usage usage);
// The one layout that serves every use of an image within a pass (distinct layouts given).
VkImageLayout mergeLayouts(const std::vector<VkImageLayout>& layouts);
const char* toString(PassKind kind);

// Predecessor lists per pass, sorted and without duplicates. Resource edges never point at the
// pass itself; an explicit self dependency stays in `order` so that it is reported as a cycle.
struct DependencyEdges {
    std::vector<std::vector<PassId>> order;  // everything that must run before
    std::vector<std::vector<PassId>> keep;   // what contributes (keeps it alive when culling)
};

}  // namespace shadowlab::graph::detail

namespace shadowlab::graph {

struct RenderGraph::Impl {
    std::vector<detail::PassNode> m_passes;
    std::vector<detail::ResourceNode> m_resources;
    std::vector<std::pair<PassId, PassId>> m_explicitEdges;
    std::vector<Handle> m_outputs;
    bool m_inSetup = false;

    bool m_compiled = false;
    CompiledGraph m_result;
    std::vector<bool> m_survives;  // by pass, meaningful when m_compiled

    Handle addResource(detail::ResourceNode node);
    const detail::PassNode& pass(PassId id) const;
    const detail::ResourceNode& resource(uint32_t id) const;
    std::string handleName(Handle h) const;

    // render_graph.cpp: declaration-time checks, throwing before any state changes.
    void checkInSetup(PassId pass) const;
    // type is the handle's static type (ImageHandle or BufferHandle).
    void checkHandle(PassId pass, Handle h, ResourceType type) const;
    void checkUsage(PassId pass, Handle h, Usage usage, bool write) const;
    Handle declareRead(PassId pass, Handle h, ResourceType type, Usage usage);
    Handle declareWrite(PassId pass, Handle h, ResourceType type, Usage usage, bool discard);

    // graph_compile.cpp
    void compile(const MemoryQuery& memory);
    void checkInitialised() const;
    detail::DependencyEdges buildEdges() const;
    void checkCycles(const detail::DependencyEdges& edges) const;
    std::vector<bool> cull(const detail::DependencyEdges& edges) const;
    std::vector<PassId> order(const detail::DependencyEdges& edges,
                              const std::vector<bool>& survives) const;

    // graph_barriers.cpp
    void planBarriers(CompiledGraph& out) const;
    void collectUsageFlags(CompiledGraph& out) const;

    // graph_memory.cpp
    void planMemory(CompiledGraph& out, const MemoryQuery& memory) const;
};

}  // namespace shadowlab::graph
