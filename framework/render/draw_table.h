#pragma once
// A scene's triangles numbered across its draws, for shaders that pull triangles by number
// (draw_table.glsl): a header {draws, triangles, 0, 0}, then per draw {first index, triangles,
// vertex offset, first triangle}. Built once per scene on the host.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "framework/render/gpu_scene.h"

namespace shadowlab::render {

struct DrawTable {
    std::vector<glm::uvec4> words;  // the header, then one uvec4 per draw
    uint32_t triangles = 0;
};

// Throws std::runtime_error for a scene of more than 2^32 triangles (32-bit numbers).
[[nodiscard]] DrawTable makeDrawTable(const GpuScene& scene);

}  // namespace shadowlab::render
