#pragma once
// The light transform shared by GPU shadow techniques (light_xform.glsl is its GLSL twin): one
// storage buffer that the host writes (fit to the scene) or render::LightFitPass writes (fit to
// the visible samples, on the GPU, the same frame).

#include <glm/glm.hpp>

#include "framework/render/frame_view.h"
#include "framework/scene/scene.h"

namespace shadowlab::render {

struct LightXform {
    glm::mat4 viewProj;  // camera-relative world -> light clip space (Vulkan depth 0..1)
    glm::vec4 light;     // xyz: direction of travel (w = 0) or camera-relative position (w = 1)
    glm::vec4 spot;      // xyz: spot axis, w: cone half-angle (radians); zero for a sun
};
static_assert(sizeof(LightXform) == 96, "std430 layout of light_xform.glsl");

// The frame's light fitted to the scene's bounds (`localBounds`, scene-local coordinates), as
// view::fitLight does it. viewOnly: viewProj holds the light's view matrix alone, the input
// LightFitPass completes with a projection fitted on the GPU.
LightXform hostLightXform(const FrameView& view, const scene::Bounds& localBounds, bool viewOnly);

}  // namespace shadowlab::render
