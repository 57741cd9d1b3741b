// Declaration side of the render graph: resources, passes, the builder's checks, introspection.

#include <utility>

#include "framework/gpu/formats.h"
#include "framework/graph/graph_internal.h"

namespace shadowlab::graph {

namespace {

std::string quoted(const std::string& name) {
    return "'" + name + "'";
}

}  // namespace

// ---- Impl helpers -------------------------------------------------------------------------------

Handle RenderGraph::Impl::addResource(detail::ResourceNode node) {
    m_resources.push_back(std::move(node));
    m_compiled = false;
    return Handle{static_cast<uint32_t>(m_resources.size() - 1), 0};
}

const detail::PassNode& RenderGraph::Impl::pass(PassId id) const {
    if (id >= m_passes.size()) {
        throw GraphError("pass id " + std::to_string(id) + " does not exist (the graph has " +
                         std::to_string(m_passes.size()) + " passes)");
    }
    return m_passes[id];
}

const detail::ResourceNode& RenderGraph::Impl::resource(uint32_t id) const {
    if (id >= m_resources.size()) {
        throw GraphError("resource " + std::to_string(id) + " does not exist (the graph has " +
                         std::to_string(m_resources.size()) + " resources)");
    }
    return m_resources[id];
}

std::string RenderGraph::Impl::handleName(Handle h) const {
    return quoted(m_resources[h.resource].name) + " v" + std::to_string(h.version);
}

void RenderGraph::Impl::checkInSetup(PassId passId) const {
    // A builder kept past its setup callback would declare uses the compiled graph never saw.
    if (!m_inSetup || passId + 1 != m_passes.size()) {
        throw GraphError("a PassBuilder was used outside its pass's setup callback");
    }
}

void RenderGraph::Impl::checkHandle(PassId passId, Handle h, ResourceType type) const {
    checkInSetup(passId);
    const std::string who = "pass " + quoted(m_passes[passId].name);
    if (!h.valid()) throw GraphError(who + " uses an invalid (default-constructed) handle");
    if (h.resource >= m_resources.size()) {
        throw GraphError(who + " uses resource " + std::to_string(h.resource) +
                         ", which does not exist (the graph has " +
                         std::to_string(m_resources.size()) + " resources)");
    }
    const detail::ResourceNode& r = m_resources[h.resource];
    if (h.version > r.latestVersion()) {
        throw GraphError(who + " uses " + handleName(h) + ", which does not exist (latest is v" +
                         std::to_string(r.latestVersion()) + ")");
    }
    // A typed handle matches its resource unless it was edited by hand or is of another graph.
    if (r.type != type) {
        throw GraphError(who + " uses " + handleName(h) + " through " +
                         (type == ResourceType::Image ? "an image" : "a buffer") +
                         " handle, but it is " +
                         (r.type == ResourceType::Image ? "an image" : "a buffer") +
                         " (a handle of another graph?)");
    }
}

void RenderGraph::Impl::checkUsage(PassId passId, Handle h, Usage usage, bool write) const {
    const detail::PassNode& p = m_passes[passId];
    const detail::ResourceNode& r = m_resources[h.resource];
    const std::string who = "pass " + quoted(p.name);
    const std::string what = quoted(r.name) + " as " + toString(usage);
    // UsageFor rejects a constant usage of the other type at compile time; dynamic() ones get here.
    if (r.type == ResourceType::Buffer && isImageOnly(usage)) {
        throw GraphError(who + " uses buffer " + what + ", which only images support");
    }
    if (r.type == ResourceType::Image && isBufferOnly(usage)) {
        throw GraphError(who + " uses image " + what + ", which only buffers support");
    }
    if (write && detail::isReadOnly(usage)) {
        throw GraphError(who + " writes " + what + ", which is a read-only usage");
    }
    if (!write && usage == Usage::TransferDst) {
        throw GraphError(who + " reads " + what +
                         ", which is a write-only usage (declare a write without discard)");
    }
    if (const char* why = detail::kindMismatch(usage, p.kind); *why != '\0') {
        throw GraphError(who + " uses " + what + " in a " + detail::toString(p.kind) +
                         " pass, but " + why);
    }
    if (r.type == ResourceType::Image) {
        const bool depth = gpu::isDepthFormat(r.image.format);
        if (usage == Usage::DepthAttachment && !depth) {
            throw GraphError(who + " uses " + what + ", but its format is not a depth format");
        }
        if (usage == Usage::ColorAttachment && depth) {
            throw GraphError(who + " uses " + what + ", but its format is a depth format");
        }
    }
    if (r.imported) {
        const bool allowed =
            r.type == ResourceType::Image
                ? (r.importedImage.allowedUsage & detail::imageUsageFlag(usage)) != 0
                : (r.importedBuffer.allowedUsage & detail::bufferUsageFlag(usage)) != 0;
        if (!allowed) {
            throw GraphError(who + " uses imported " + what +
                             ", which its allowedUsage does not include");
        }
    }
}

Handle RenderGraph::Impl::declareRead(PassId passId, Handle h, ResourceType type, Usage usage) {
    checkHandle(passId, h, type);
    checkUsage(passId, h, usage, false);
    const detail::ResourceNode& r = m_resources[h.resource];
    if (h.version < r.latestVersion()) {
        const PassId writer = r.writers[h.version];
        throw GraphError("pass " + quoted(m_passes[passId].name) + " reads " + handleName(h) +
                         ", but pass " + quoted(m_passes[writer].name) + " has since written v" +
                         std::to_string(h.version + 1) + " (stale read)");
    }
    m_passes[passId].uses.push_back(PassUse{h, usage, false, false});
    return h;
}

Handle RenderGraph::Impl::declareWrite(PassId passId, Handle h, ResourceType type, Usage usage,
                                       bool discard) {
    checkHandle(passId, h, type);
    checkUsage(passId, h, usage, true);
    detail::ResourceNode& r = m_resources[h.resource];
    if (h.version < r.latestVersion()) {
        const PassId other = r.writers[h.version];
        if (other == passId) {
            throw GraphError("pass " + quoted(m_passes[passId].name) + " writes " + handleName(h) +
                             " twice; write the handle its first write returned");
        }
        throw GraphError("passes " + quoted(m_passes[other].name) + " and " +
                         quoted(m_passes[passId].name) + " both write " + handleName(h) +
                         " (two writers without ordering); write the handle " +
                         quoted(m_passes[other].name) + " returned instead");
    }
    r.writers.push_back(passId);
    m_passes[passId].uses.push_back(PassUse{h, usage, true, discard});
    return Handle{h.resource, h.version + 1};
}

// ---- PassBuilder --------------------------------------------------------------------------------

ImageHandle PassBuilder::read(ImageHandle h, ImageUsage usage) {
    return ImageHandle(m_graph.m_impl->declareRead(m_pass, h, ResourceType::Image, usage.value()));
}

BufferHandle PassBuilder::read(BufferHandle h, BufferUsage usage) {
    return BufferHandle(
        m_graph.m_impl->declareRead(m_pass, h, ResourceType::Buffer, usage.value()));
}

ImageHandle PassBuilder::write(ImageHandle h, ImageUsage usage, Contents contents) {
    const bool discard = contents == Contents::Discard;
    return ImageHandle(
        m_graph.m_impl->declareWrite(m_pass, h, ResourceType::Image, usage.value(), discard));
}

BufferHandle PassBuilder::write(BufferHandle h, BufferUsage usage, Contents contents) {
    const bool discard = contents == Contents::Discard;
    return BufferHandle(
        m_graph.m_impl->declareWrite(m_pass, h, ResourceType::Buffer, usage.value(), discard));
}

void PassBuilder::sideEffect() {
    m_graph.m_impl->checkInSetup(m_pass);
    m_graph.m_impl->m_passes[m_pass].sideEffect = true;
}

// ---- RenderGraph --------------------------------------------------------------------------------

RenderGraph::RenderGraph() : m_impl(std::make_unique<Impl>()) {}
RenderGraph::~RenderGraph() = default;

ImageHandle RenderGraph::createImage(std::string name, const ImageDesc& desc) {
    detail::ResourceNode node;
    node.name = std::move(name);
    node.type = ResourceType::Image;
    node.image = desc;
    return ImageHandle(m_impl->addResource(std::move(node)));
}

BufferHandle RenderGraph::createBuffer(std::string name, const BufferDesc& desc) {
    detail::ResourceNode node;
    node.name = std::move(name);
    node.type = ResourceType::Buffer;
    node.buffer = desc;
    return BufferHandle(m_impl->addResource(std::move(node)));
}

ImageHandle RenderGraph::importImage(std::string name, const ImageDesc& desc,
                                     const ImportedImage& image) {
    detail::ResourceNode node;
    node.name = std::move(name);
    node.type = ResourceType::Image;
    node.imported = true;
    node.image = desc;
    node.importedImage = image;
    return ImageHandle(m_impl->addResource(std::move(node)));
}

BufferHandle RenderGraph::importBuffer(std::string name, const BufferDesc& desc,
                                       const ImportedBuffer& buffer) {
    detail::ResourceNode node;
    node.name = std::move(name);
    node.type = ResourceType::Buffer;
    node.imported = true;
    node.buffer = desc;
    node.importedBuffer = buffer;
    return BufferHandle(m_impl->addResource(std::move(node)));
}

PassId RenderGraph::addPass(std::string name, PassKind kind,
                            const std::function<void(PassBuilder&)>& setup, ExecuteFn execute) {
    Impl& impl = *m_impl;
    if (impl.m_inSetup) {
        throw GraphError("addPass(" + quoted(name) + ") was called from inside the setup of pass " +
                         quoted(impl.m_passes.back().name));
    }
    const PassId id = static_cast<PassId>(impl.m_passes.size());
    detail::PassNode node;
    node.name = std::move(name);
    node.kind = kind;
    node.execute = std::move(execute);
    impl.m_passes.push_back(std::move(node));
    impl.m_compiled = false;
    if (!setup) return id;

    PassBuilder builder(*this, id);
    impl.m_inSetup = true;
    try {
        setup(builder);
    } catch (...) {
        // Only this pass has written since setup began, so its versions are the newest ones.
        const std::vector<PassUse>& uses = impl.m_passes.back().uses;
        for (auto it = uses.rbegin(); it != uses.rend(); ++it) {
            if (it->write) impl.m_resources[it->handle.resource].writers.pop_back();
        }
        impl.m_passes.pop_back();
        impl.m_inSetup = false;
        throw;
    }
    impl.m_inSetup = false;
    return id;
}

void RenderGraph::addDependency(PassId before, PassId after) {
    m_impl->pass(before);
    m_impl->pass(after);
    m_impl->m_explicitEdges.emplace_back(before, after);
    m_impl->m_compiled = false;
}

void RenderGraph::requestOutput(Handle h) {
    if (!h.valid()) throw GraphError("requestOutput got an invalid (default-constructed) handle");
    const detail::ResourceNode& r = m_impl->resource(h.resource);
    if (h.version > r.latestVersion()) {
        throw GraphError("requestOutput names " + m_impl->handleName(h) +
                         ", which does not exist (latest is v" + std::to_string(r.latestVersion()) +
                         ")");
    }
    m_impl->m_outputs.push_back(h);
    m_impl->m_compiled = false;
}

const CompiledGraph& RenderGraph::compile(const MemoryQuery& memory) {
    m_impl->compile(memory);
    return m_impl->m_result;
}

const CompiledGraph& RenderGraph::compiled() const {
    if (!m_impl->m_compiled) {
        throw GraphError("the render graph has not been compiled since it last changed");
    }
    return m_impl->m_result;
}

bool RenderGraph::isCompiled() const {
    return m_impl->m_compiled;
}

void RenderGraph::executePass(PassId pass, PassContext& context) const {
    const detail::PassNode& p = m_impl->pass(pass);
    if (!m_impl->m_compiled) {
        throw GraphError("pass " + quoted(p.name) +
                         " cannot execute: the graph has not been compiled since it last changed");
    }
    if (!m_impl->m_survives[pass]) {
        throw GraphError("pass " + quoted(p.name) + " was culled and cannot execute");
    }
    if (p.execute) p.execute(context);
}

size_t RenderGraph::passCount() const {
    return m_impl->m_passes.size();
}
size_t RenderGraph::resourceCount() const {
    return m_impl->m_resources.size();
}
const std::string& RenderGraph::passName(PassId pass) const {
    return m_impl->pass(pass).name;
}
PassKind RenderGraph::passKind(PassId pass) const {
    return m_impl->pass(pass).kind;
}

const std::string& RenderGraph::resourceName(uint32_t resource) const {
    return m_impl->resource(resource).name;
}

ResourceType RenderGraph::resourceType(uint32_t resource) const {
    return m_impl->resource(resource).type;
}

bool RenderGraph::isImported(uint32_t resource) const {
    return m_impl->resource(resource).imported;
}

const ImageDesc& RenderGraph::imageDesc(uint32_t resource) const {
    const detail::ResourceNode& r = m_impl->resource(resource);
    if (r.type != ResourceType::Image) throw GraphError(quoted(r.name) + " is not an image");
    return r.image;
}

const BufferDesc& RenderGraph::bufferDesc(uint32_t resource) const {
    const detail::ResourceNode& r = m_impl->resource(resource);
    if (r.type != ResourceType::Buffer) throw GraphError(quoted(r.name) + " is not a buffer");
    return r.buffer;
}

const ImportedImage& RenderGraph::importedImage(uint32_t resource) const {
    const detail::ResourceNode& r = m_impl->resource(resource);
    if (r.type != ResourceType::Image || !r.imported) {
        throw GraphError(quoted(r.name) + " is not an imported image");
    }
    return r.importedImage;
}

const ImportedBuffer& RenderGraph::importedBuffer(uint32_t resource) const {
    const detail::ResourceNode& r = m_impl->resource(resource);
    if (r.type != ResourceType::Buffer || !r.imported) {
        throw GraphError(quoted(r.name) + " is not an imported buffer");
    }
    return r.importedBuffer;
}

const std::vector<PassUse>& RenderGraph::passUses(PassId pass) const {
    return m_impl->pass(pass).uses;
}

bool RenderGraph::isSideEffect(PassId pass) const {
    return m_impl->pass(pass).sideEffect;
}

Handle RenderGraph::latest(uint32_t resource) const {
    return Handle{resource, m_impl->resource(resource).latestVersion()};
}

}  // namespace shadowlab::graph
