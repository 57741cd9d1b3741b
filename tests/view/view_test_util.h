#pragma once
// Small checks shared by the view tests.

#include <cmath>

#include <glm/glm.hpp>

namespace shadowlab::view::test {

inline glm::vec3 toNdc(const glm::mat4& m, const glm::vec3& p) {
    const glm::vec4 c = m * glm::vec4(p, 1.0f);
    return glm::vec3(c) / c.w;
}

inline bool finiteMatrix(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

}  // namespace shadowlab::view::test
