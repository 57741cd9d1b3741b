#pragma once
// Host mirror of cascade_set.glsl's CascadeSet (std430).

#include <cstdint>

#include <glm/glm.hpp>

#include "framework/render/cascade_layout.h"
#include "framework/render/light_xform.h"

namespace shadowlab::render {

inline constexpr uint32_t kFitHost = 0, kFitSamples = 1;  // CASCADE_FIT_*

struct CascadeSet {
    render::LightXform xforms[kMaxCascades];
    glm::vec4 splits[3];
    glm::uvec4 info;
    glm::vec4 params;
    glm::vec4 forward;
    glm::mat4 lightView;
    glm::vec4 sceneDepth;
    uint32_t samples[kMaxCascades];
    uint32_t boundsMin[3 * kMaxCascades];
    uint32_t boundsMax[3 * kMaxCascades];
};
static_assert(sizeof(CascadeSet) == 1168, "std430 layout of cascade_set.glsl");

}  // namespace shadowlab::render
