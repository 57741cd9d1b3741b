// compile(): validation, dependency edges, cycle detection, culling and ordering. Barriers and
// memory planning live in graph_barriers.cpp and graph_memory.cpp.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>

#include "framework/graph/graph_internal.h"

namespace shadowlab::graph {

namespace {

std::string quoted(const std::string& name) {
    return "'" + name + "'";
}

void sortUnique(std::vector<PassId>& ids) {
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

}  // namespace

void RenderGraph::Impl::checkInitialised() const {
    // Version 0 of a transient resource has undefined contents, so only a discarding write may
    // touch it. Imported version 0 holds whatever the caller put there.
    for (const detail::PassNode& p : m_passes) {
        for (const PassUse& use : p.uses) {
            const detail::ResourceNode& r = m_resources[use.handle.resource];
            if (r.imported || use.handle.version != 0) continue;
            if (!use.write) {
                throw GraphError("pass " + quoted(p.name) + " reads " + quoted(r.name) +
                                 " which no pass writes");
            }
            if (!use.discard) {
                throw GraphError("pass " + quoted(p.name) + " writes " + quoted(r.name) +
                                 " without discard, so it keeps contents which no pass writes "
                                 "(declare its first write with discard = true)");
            }
        }
    }
}

detail::DependencyEdges RenderGraph::Impl::buildEdges() const {
    const size_t passCount = m_passes.size();
    detail::DependencyEdges edges;
    edges.order.resize(passCount);
    edges.keep.resize(passCount);

    // readers[resource][version]: the passes that read that version.
    std::vector<std::vector<std::vector<PassId>>> readers(m_resources.size());
    for (size_t r = 0; r < m_resources.size(); ++r) {
        readers[r].resize(m_resources[r].latestVersion() + 1);
    }
    for (PassId p = 0; p < passCount; ++p) {
        for (const PassUse& use : m_passes[p].uses) {
            if (!use.write) readers[use.handle.resource][use.handle.version].push_back(p);
        }
    }

    for (PassId p = 0; p < passCount; ++p) {
        for (const PassUse& use : m_passes[p].uses) {
            const detail::ResourceNode& r = m_resources[use.handle.resource];
            const uint32_t v = use.handle.version;
            const PassId writer = v > 0 ? r.writers[v - 1] : p;
            if (writer != p) {
                edges.order[p].push_back(writer);  // RAW, or WAW for a write
                // A discarding write does not need what the previous writer produced.
                if (!use.write || !use.discard) edges.keep[p].push_back(writer);
            }
            if (use.write) {
                // WAR: readers of the consumed version run before it is overwritten. They do not
                // contribute to the new version, so they are no reason to keep a pass alive.
                for (PassId reader : readers[use.handle.resource][v]) {
                    if (reader != p) edges.order[p].push_back(reader);
                }
            }
        }
    }
    for (const auto& [before, after] : m_explicitEdges) {
        edges.order[after].push_back(before);
        if (before != after) edges.keep[after].push_back(before);
    }
    for (PassId p = 0; p < passCount; ++p) {
        sortUnique(edges.order[p]);
        sortUnique(edges.keep[p]);
    }
    return edges;
}

void RenderGraph::Impl::checkCycles(const detail::DependencyEdges& edges) const {
    const size_t passCount = m_passes.size();
    std::vector<size_t> pending(passCount);
    std::vector<std::vector<PassId>> successors(passCount);
    for (PassId p = 0; p < passCount; ++p) {
        pending[p] = edges.order[p].size();
        for (PassId pred : edges.order[p]) successors[pred].push_back(p);
    }
    std::vector<PassId> ready;
    for (PassId p = 0; p < passCount; ++p) {
        if (pending[p] == 0) ready.push_back(p);
    }
    std::vector<bool> done(passCount, false);
    size_t doneCount = 0;
    while (!ready.empty()) {
        const PassId p = ready.back();
        ready.pop_back();
        done[p] = true;
        ++doneCount;
        for (PassId s : successors[p]) {
            if (--pending[s] == 0) ready.push_back(s);
        }
    }
    if (doneCount == passCount) return;

    // Every pass left over has a leftover predecessor, so walking predecessors from any of them
    // must revisit a pass; the walk between the two visits is a cycle.
    PassId current = 0;
    while (done[current]) ++current;
    std::vector<PassId> walk;
    std::vector<size_t> position(passCount, SIZE_MAX);
    while (position[current] == SIZE_MAX) {
        position[current] = walk.size();
        walk.push_back(current);
        for (PassId pred : edges.order[current]) {
            if (!done[pred]) {
                current = pred;
                break;
            }
        }
    }
    std::vector<PassId> cycle(walk.begin() + static_cast<std::ptrdiff_t>(position[current]),
                              walk.end());
    std::reverse(cycle.begin(), cycle.end());  // the walk went from later passes to earlier ones
    // Start at the earliest declared pass so the message does not depend on where the walk began.
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    std::string names;
    for (PassId p : cycle) names += quoted(m_passes[p].name) + " -> ";
    names += quoted(m_passes[cycle.front()].name);
    throw GraphError("passes form a dependency cycle: " + names);
}

std::vector<bool> RenderGraph::Impl::cull(const detail::DependencyEdges& edges) const {
    std::vector<bool> survives(m_passes.size(), false);
    std::vector<PassId> stack;
    for (PassId p = 0; p < m_passes.size(); ++p) {
        if (m_passes[p].sideEffect) stack.push_back(p);
    }
    for (const Handle& h : m_outputs) {
        // Version 0 has no writer: requesting it keeps nothing alive.
        if (h.version > 0) stack.push_back(m_resources[h.resource].writers[h.version - 1]);
    }
    while (!stack.empty()) {
        const PassId p = stack.back();
        stack.pop_back();
        if (survives[p]) continue;
        survives[p] = true;
        for (PassId pred : edges.keep[p]) stack.push_back(pred);
    }
    return survives;
}

std::vector<PassId> RenderGraph::Impl::order(const detail::DependencyEdges& edges,
                                             const std::vector<bool>& survives) const {
    const size_t passCount = m_passes.size();
    std::vector<size_t> pending(passCount, 0);
    std::vector<std::vector<PassId>> successors(passCount);
    for (PassId p = 0; p < passCount; ++p) {
        if (!survives[p]) continue;
        for (PassId pred : edges.order[p]) {
            if (!survives[pred]) continue;
            ++pending[p];
            successors[pred].push_back(p);
        }
    }
    // A min-heap keeps declaration order wherever the dependencies allow it.
    std::priority_queue<PassId, std::vector<PassId>, std::greater<>> ready;
    for (PassId p = 0; p < passCount; ++p) {
        if (survives[p] && pending[p] == 0) ready.push(p);
    }
    std::vector<PassId> result;
    while (!ready.empty()) {
        const PassId p = ready.top();
        ready.pop();
        result.push_back(p);
        for (PassId s : successors[p]) {
            if (--pending[s] == 0) ready.push(s);
        }
    }
    return result;
}

void RenderGraph::Impl::compile(const MemoryQuery& memory) {
    if (m_inSetup) {
        throw GraphError("compile() was called from inside the setup of pass " +
                         quoted(m_passes.back().name));
    }
    m_compiled = false;
    checkInitialised();
    const detail::DependencyEdges edges = buildEdges();
    checkCycles(edges);
    std::vector<bool> survives = cull(edges);

    CompiledGraph out;
    for (PassId p : order(edges, survives)) out.passes.push_back(CompiledPass{p, {}, {}});
    for (PassId p = 0; p < m_passes.size(); ++p) {
        if (!survives[p]) out.culled.push_back(p);
    }
    planBarriers(out);
    collectUsageFlags(out);
    planMemory(out, memory);

    m_result = std::move(out);
    m_survives = std::move(survives);
    m_compiled = true;
}

}  // namespace shadowlab::graph
