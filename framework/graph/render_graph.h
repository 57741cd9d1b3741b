#pragma once
// The render graph: passes declare what they read and write, the graph orders them, culls what
// does not contribute to a requested output, derives barriers and layouts, and plans transient
// memory with aliasing. This header is the whole logical graph; it needs no device (the Vulkan
// types are plain enums here) so its logic is unit-tested without a GPU. executor.h runs a
// compiled graph on a gpu::Device.

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace shadowlab::graph {

// What a pass does with a resource. Image-only: Sampled, ColorAttachment, DepthAttachment.
// Buffer-only: Uniform, Vertex, Index, Indirect. Both: Storage, TransferSrc, TransferDst.
enum class Usage {
    Sampled,
    Storage,
    ColorAttachment,
    DepthAttachment,  // read = depth test only (read-only attachment), write = depth writes
    TransferSrc,
    TransferDst,
    Uniform,
    Vertex,
    Index,
    Indirect,
};
const char* toString(Usage usage);

enum class PassKind { Graphics, Compute, Transfer };

enum class ResourceType { Image, Buffer };

// The resource-type half of the Usage table, constexpr so that UsageFor checks it at compile time.
constexpr bool isImageOnly(Usage usage) {
    return usage == Usage::Sampled || usage == Usage::ColorAttachment ||
           usage == Usage::DepthAttachment;
}
constexpr bool isBufferOnly(Usage usage) {
    return usage == Usage::Uniform || usage == Usage::Vertex || usage == Usage::Index ||
           usage == Usage::Indirect;
}
constexpr bool supportsUsage(ResourceType type, Usage usage) {
    return type == ResourceType::Image ? !isBufferOnly(usage) : !isImageOnly(usage);
}

namespace detail {
// Not constexpr: UsageFor's compile-time constructor calls it for a usage of the other resource
// type, which is what makes that a compile error, and its name is what the compiler reports.
inline void usageIsForTheOtherResourceType() {}
}  // namespace detail

// A Usage a resource of Type supports, as PassBuilder takes it. Converting a constant Usage (the
// usual `Usage::Sampled` argument) is checked at compile time: an image-only usage on a buffer,
// or a buffer-only one on an image, does not compile. A usage known only at run time goes
// through dynamic(); the graph checks it when the pass is added, as it checks every use (pass
// kind, format, read/write, imported allowedUsage), and throws GraphError. A choice between
// constants made at run time converts each: `c ? ImageUsage(Usage::A) : ImageUsage(Usage::B)`.
template <ResourceType Type>
class UsageFor {
  public:
    consteval UsageFor(Usage usage) : m_usage(usage) {
        if (!supportsUsage(Type, usage)) detail::usageIsForTheOtherResourceType();
    }
    static constexpr UsageFor dynamic(Usage usage) { return UsageFor(usage, Dynamic{}); }
    constexpr Usage value() const { return m_usage; }

  private:
    struct Dynamic {};
    constexpr UsageFor(Usage usage, Dynamic) : m_usage(usage) {}
    Usage m_usage;
};

using ImageUsage = UsageFor<ResourceType::Image>;
using BufferUsage = UsageFor<ResourceType::Buffer>;

struct ImageDesc {
    uint32_t width = 1;
    uint32_t height = 1;
    uint32_t layers = 1;
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    // View it as an array even with one layer (a shader's sampler2DArray: a cascaded map of
    // one cascade); more than one layer always is.
    bool array = false;
};

struct BufferDesc {
    VkDeviceSize size = 0;
};

// A resource at one version, of either type. Every write produces a new version; a read names
// the version it depends on. Default-constructed handles are invalid. This untyped form is what
// introspection speaks (requestOutput, PassUse, latest, the dumps); passes hold the typed
// ImageHandle and BufferHandle below, which convert to it.
struct Handle {
    static constexpr uint32_t kInvalid = ~0u;
    uint32_t resource = kInvalid;
    uint32_t version = 0;
    bool valid() const { return resource != kInvalid; }
    bool operator==(const Handle&) const = default;
};

// A handle that knows its resource's type, so that handing a buffer to what needs an image is a
// compile error rather than a GraphError at run time (or none). It converts implicitly to
// Handle; nothing converts to it (only RenderGraph and PassBuilder make one), and an ImageHandle
// never becomes a BufferHandle. Default-constructed ones are invalid, like Handle. The fields
// stay public, so the graph still checks a declared handle against its resource (one edited by
// hand, or taken from another graph, throws GraphError).
template <ResourceType Type>
class TypedHandle : public Handle {
  public:
    static constexpr ResourceType kType = Type;
    TypedHandle() = default;

  private:
    friend class RenderGraph;
    friend class PassBuilder;
    explicit TypedHandle(Handle h) : Handle(h) {}
};

using ImageHandle = TypedHandle<ResourceType::Image>;
using BufferHandle = TypedHandle<ResourceType::Buffer>;

// Handles of different types never name the same resource; comparing them is a mistake.
template <ResourceType A, ResourceType B>
requires(A != B) bool operator==(const TypedHandle<A>&, const TypedHandle<B>&) = delete;

// Imported resources live outside the graph. The graph transitions an imported image from
// initialLayout and leaves it in finalLayout (VK_IMAGE_LAYOUT_UNDEFINED: the last use's layout).
struct ImportedImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkImageLayout initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout finalLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageUsageFlags allowedUsage = 0;  // a declared use outside these is a usage mismatch
};

struct ImportedBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkBufferUsageFlags allowedUsage = 0;
};

// Every error names the pass and the resource involved.
class GraphError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Gives a pass's execute callback the physical objects behind handles. Implemented by the
// executor (and by fakes in tests).
class PassContext {
  public:
    virtual ~PassContext() = default;
    virtual VkCommandBuffer commandBuffer() const = 0;
    virtual VkImage image(ImageHandle h) const = 0;
    virtual VkImageView imageView(ImageHandle h) const = 0;
    // A 2D view of one layer (rendering into one layer of an array image).
    virtual VkImageView imageLayerView(ImageHandle h, uint32_t layer) const = 0;
    virtual VkBuffer buffer(BufferHandle h) const = 0;
    virtual const ImageDesc& imageDesc(ImageHandle h) const = 0;
    virtual const BufferDesc& bufferDesc(BufferHandle h) const = 0;
};

using PassId = uint32_t;
using ExecuteFn = std::function<void(PassContext&)>;

// One use a pass declared. handle is the version read, or for a write the version consumed (the
// pass produces handle.version + 1). Untyped: the resource's type is resourceType(resource).
struct PassUse {
    Handle handle;
    Usage usage = Usage::Sampled;
    bool write = false;
    bool discard = false;
};

class RenderGraph;

// What a write does with the contents it consumes: keeps them (the pass reads or adds to what
// was there), or discards them (the pass overwrites everything: a new transient, a clear).
enum class Contents { Keep, Discard };

class PassBuilder {
  public:
    // Declares a read of exactly this version. Returns h (the result may be ignored). The usage
    // must be one h's type supports (UsageFor: checked at compile time for a constant).
    ImageHandle read(ImageHandle h, ImageUsage usage);
    BufferHandle read(BufferHandle h, BufferUsage usage);
    // Declares a write: the pass consumes version h (its contents kept or discarded) and
    // produces version h.version + 1, which it returns with h's type. Later uses must name the
    // returned handle, hence nodiscard.
    [[nodiscard]] ImageHandle write(ImageHandle h, ImageUsage usage,
                                    Contents contents = Contents::Keep);
    [[nodiscard]] BufferHandle write(BufferHandle h, BufferUsage usage,
                                     Contents contents = Contents::Keep);
    // The pass is never culled (readback, presentation, counters read by the host).
    void sideEffect();

  private:
    friend class RenderGraph;
    PassBuilder(RenderGraph& graph, PassId pass) : m_graph(graph), m_pass(pass) {}
    RenderGraph& m_graph;
    PassId m_pass;
};

// One pipeline barrier the executor records before a pass.
struct Barrier {
    uint32_t resource = 0;
    ResourceType type = ResourceType::Image;
    VkPipelineStageFlags srcStage = 0;
    VkAccessFlags srcAccess = 0;
    VkPipelineStageFlags dstStage = 0;
    VkAccessFlags dstAccess = 0;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;  // images only
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
};

// Memory needs of one transient resource, as the device reports them.
struct MemoryRequirement {
    VkDeviceSize size = 0;
    VkDeviceSize alignment = 1;
};
using MemoryQuery = std::function<MemoryRequirement(uint32_t resource)>;

// The layout an image is in while a pass runs (for attachment infos and descriptors).
struct ImageLayoutInPass {
    uint32_t resource = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

struct CompiledPass {
    PassId pass = 0;
    std::vector<Barrier> barriers;           // recorded before the pass
    std::vector<ImageLayoutInPass> layouts;  // every image the pass uses, by resource
};

struct Allocation {
    uint32_t resource = 0;
    VkDeviceSize offset = 0;  // into the one transient heap
    VkDeviceSize size = 0;
    // Lifetime as indices into CompiledGraph::passes; allocations whose lifetimes are disjoint
    // may share memory.
    uint32_t firstPass = 0;
    uint32_t lastPass = 0;
};

struct CompiledGraph {
    std::vector<CompiledPass> passes;     // execution order, culled passes left out
    std::vector<PassId> culled;           // passes that do not contribute
    std::vector<Barrier> finalBarriers;   // after the last pass: imported finalLayout
    std::vector<Allocation> allocations;  // transient resources that are used
    VkDeviceSize heapSize = 0;            // with aliasing
    VkDeviceSize unaliasedSize = 0;       // sum of all transient sizes
    // Alignment padding can make the heap larger than the sum when little aliases; that saves 0.
    VkDeviceSize savedBytes() const {
        return unaliasedSize > heapSize ? unaliasedSize - heapSize : 0;
    }
    // Usage flags each used resource needs, from all its declared uses (for creating it).
    std::vector<VkImageUsageFlags> imageUsage;    // indexed by resource, 0 for buffers/unused
    std::vector<VkBufferUsageFlags> bufferUsage;  // indexed by resource, 0 for images/unused
};

class RenderGraph {
  public:
    RenderGraph();
    ~RenderGraph();
    RenderGraph(const RenderGraph&) = delete;
    RenderGraph& operator=(const RenderGraph&) = delete;

    // The handle is version 0 of the new resource; dropping it leaves a resource nothing can
    // name, hence nodiscard.
    [[nodiscard]] ImageHandle createImage(std::string name, const ImageDesc& desc);
    [[nodiscard]] BufferHandle createBuffer(std::string name, const BufferDesc& desc);
    [[nodiscard]] ImageHandle importImage(std::string name, const ImageDesc& desc,
                                          const ImportedImage& image);
    [[nodiscard]] BufferHandle importBuffer(std::string name, const BufferDesc& desc,
                                            const ImportedBuffer& buffer);

    // setup runs immediately and declares the pass's resources; execute runs at execution time.
    // A declaration error (invalid or stale handle, second writer of a version, usage mismatch)
    // throws GraphError from addPass, and the pass is not added. The PassId is only needed for
    // addDependency and introspection, so it may be ignored.
    PassId addPass(std::string name, PassKind kind, const std::function<void(PassBuilder&)>& setup,
                   ExecuteFn execute);
    // Orders `before` ahead of `after` without a resource between them.
    void addDependency(PassId before, PassId after);
    // A resource version the caller wants; passes that do not contribute to one are culled.
    void requestOutput(Handle h);

    // Throws GraphError. memory gives transient sizes; without it they are estimated from the
    // descriptions (texel size * extent, buffer size), which is what GPU-free tests use.
    const CompiledGraph& compile(const MemoryQuery& memory = {});
    const CompiledGraph& compiled() const;
    bool isCompiled() const;

    // Calls each surviving pass's execute in order (the executor wraps this with barriers,
    // timestamps and physical resources).
    void executePass(PassId pass, PassContext& context) const;

    // Graphviz of the compiled graph: passes as boxes, resources as ellipses, culled passes grey.
    std::string dumpDot() const;

    // Introspection for the executor, the statistics and tests.
    size_t passCount() const;
    size_t resourceCount() const;
    const std::string& passName(PassId pass) const;
    PassKind passKind(PassId pass) const;
    const std::string& resourceName(uint32_t resource) const;
    ResourceType resourceType(uint32_t resource) const;
    bool isImported(uint32_t resource) const;
    const ImageDesc& imageDesc(uint32_t resource) const;
    const BufferDesc& bufferDesc(uint32_t resource) const;
    const ImportedImage& importedImage(uint32_t resource) const;
    const ImportedBuffer& importedBuffer(uint32_t resource) const;
    const std::vector<PassUse>& passUses(PassId pass) const;
    bool isSideEffect(PassId pass) const;
    // The latest version of a resource: what the next write must consume.
    Handle latest(uint32_t resource) const;

  private:
    friend class PassBuilder;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace shadowlab::graph
