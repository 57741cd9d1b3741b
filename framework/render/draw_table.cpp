#include "framework/render/draw_table.h"

#include <stdexcept>

namespace shadowlab::render {

DrawTable makeDrawTable(const GpuScene& scene) {
    DrawTable d;
    d.words.emplace_back(0u);  // header, filled below
    uint64_t triangles = 0;
    for (const DrawRange& r : scene.draws()) {
        if (r.indexCount < 3) continue;
        d.words.emplace_back(r.firstIndex, r.indexCount / 3, uint32_t(r.vertexOffset),
                             uint32_t(triangles));
        triangles += r.indexCount / 3;
    }
    if (triangles > 0xffffffffull)
        throw std::runtime_error(
            "the scene has more than 2^32 triangles, which a draw table "
            "cannot number");
    d.triangles = uint32_t(triangles);
    d.words[0] = glm::uvec4(uint32_t(d.words.size() - 1), d.triangles, 0u, 0u);
    return d;
}

}  // namespace shadowlab::render
