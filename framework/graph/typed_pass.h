#pragma once
// Passes with typed data, filament-style: setup fills a Data struct (the handles the pass
// declared), execute receives it. The data lives as long as the execute callback, so handles
// assigned during setup are visible at execution (a lambda capturing them by value at
// addPass time would see them before setup ran).

#include <memory>
#include <string>
#include <utility>

#include "framework/graph/render_graph.h"

namespace shadowlab::graph {

template <typename Data, typename Setup, typename Execute>
const Data& addTypedPass(RenderGraph& graph, std::string name, PassKind kind, Setup&& setup,
                         Execute&& execute) {
    auto data = std::make_shared<Data>();
    graph.addPass(
        std::move(name), kind, [&](PassBuilder& b) { setup(b, *data); },
        [data, exec = std::forward<Execute>(execute)](PassContext& ctx) mutable {
            exec(*data, ctx);
        });
    return *data;
}

}  // namespace shadowlab::graph
