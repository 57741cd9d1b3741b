// dumpDot(): the declared graph as Graphviz, greyed where the last compile culled passes.

#include <set>
#include <sstream>
#include <utility>

#include "framework/graph/graph_internal.h"

namespace shadowlab::graph {

namespace {

std::string escape(const std::string& text) {
    std::string result;
    for (char c : text) {
        if (c == '"' || c == '\\') result += '\\';
        if (c == '\n') {
            result += "\\n";
            continue;
        }
        result += c;
    }
    return result;
}

std::string passNode(PassId pass) {
    return "p" + std::to_string(pass);
}

std::string versionNode(uint32_t resource, uint32_t version) {
    return "r" + std::to_string(resource) + "_" + std::to_string(version);
}

}  // namespace

std::string RenderGraph::dumpDot() const {
    const Impl& impl = *m_impl;
    std::ostringstream dot;
    dot << "digraph render_graph {\n";
    dot << "    rankdir=LR;\n";
    dot << "    node [fontname=\"Helvetica\"];\n";
    dot << "    edge [fontname=\"Helvetica\", fontsize=10];\n";

    for (PassId p = 0; p < impl.m_passes.size(); ++p) {
        const detail::PassNode& pass = impl.m_passes[p];
        dot << "    " << passNode(p) << " [shape=box, label=\"" << escape(pass.name) << "\\n("
            << detail::toString(pass.kind) << (pass.sideEffect ? ", side effect" : "") << ")\"";
        if (impl.m_compiled && !impl.m_survives[p]) {
            dot << ", style=filled, fillcolor=lightgrey, fontcolor=grey";
        }
        dot << "];\n";
    }

    // Version 0 of every resource, and every version a pass produced.
    for (uint32_t r = 0; r < impl.m_resources.size(); ++r) {
        const detail::ResourceNode& res = impl.m_resources[r];
        for (uint32_t v = 0; v <= res.latestVersion(); ++v) {
            dot << "    " << versionNode(r, v) << " [shape=ellipse, label=\"" << escape(res.name)
                << " v" << v << (res.imported ? " (imported)" : "") << "\"";
            if (res.imported) dot << ", peripheries=2";
            dot << "];\n";
        }
    }

    for (PassId p = 0; p < impl.m_passes.size(); ++p) {
        for (const PassUse& use : impl.m_passes[p].uses) {
            const uint32_t r = use.handle.resource;
            const uint32_t v = use.handle.version;
            const char* usage = toString(use.usage);
            if (!use.write) {
                dot << "    " << versionNode(r, v) << " -> " << passNode(p) << " [label=\"" << usage
                    << "\"];\n";
                continue;
            }
            if (!use.discard) {
                // A write that keeps the old contents also depends on them.
                dot << "    " << versionNode(r, v) << " -> " << passNode(p) << " [style=dotted];\n";
            }
            dot << "    " << passNode(p) << " -> " << versionNode(r, v + 1) << " [label=\"" << usage
                << "\"];\n";
        }
    }

    std::set<std::pair<PassId, PassId>> explicitEdges(impl.m_explicitEdges.begin(),
                                                      impl.m_explicitEdges.end());
    for (const auto& [before, after] : explicitEdges) {
        dot << "    " << passNode(before) << " -> " << passNode(after)
            << " [style=dashed, label=\"dependency\"];\n";
    }
    dot << "}\n";
    return dot.str();
}

}  // namespace shadowlab::graph
