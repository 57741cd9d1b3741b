#pragma once
// How the camera's view depth range is split into cascades and how each cascade's light
// frustum is fitted, on the host (pure functions, tested without a device). The GPU side of
// the same decisions (SDSM splits, fits to each partition's samples) is in cascade_setup.comp.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "framework/render/frame_view.h"
#include "framework/scene/scene.h"
#include "framework/view/light_space.h"

namespace shadowlab::render {

inline constexpr int kMaxCascades = 8;

enum class SplitScheme { Uniform, Logarithmic, Practical, Sdsm };
enum class CascadeFit { Stable, Tight, Samples };
// Their parameter names (typed enums, framework/shadow/params.h).
constexpr std::array<std::pair<SplitScheme, const char*>, 4> enumNames(SplitScheme) {
    return {{{SplitScheme::Uniform, "uniform"},
             {SplitScheme::Logarithmic, "log"},
             {SplitScheme::Practical, "practical"},
             {SplitScheme::Sdsm, "sdsm"}}};
}
constexpr std::array<std::pair<CascadeFit, const char*>, 3> enumNames(CascadeFit) {
    return {{{CascadeFit::Stable, "stable"}, {CascadeFit::Tight, "tight"},
             {CascadeFit::Samples, "samples"}}};
}

// count + 1 increasing view depths from near to far: uniform (near + (far - near) i / n),
// logarithmic (near (far / near)^(i / n)), or practical (PSSM: lambda log + (1 - lambda)
// uniform). Sdsm is computed the same way as Practical, over the visible samples' depth range
// instead (on the GPU). Throws std::invalid_argument for count outside [1, kMaxCascades],
// lambda outside [0, 1], or not 0 < near < far (all finite).
std::vector<float> splitDistances(SplitScheme scheme, int count, float near, float far,
                                  float lambda);

// The camera depth range the host-side schemes split: the camera's near and far planes clamped
// to the view depths the scene's bounds reach (local bounds, moved by view.sceneOffset), so no
// cascade is spent on empty space. Returns {near, far} with 0 < near < far.
glm::vec2 sceneDepthRange(const render::FrameView& view, const scene::Bounds& localBounds);

// The eight camera-relative corners of the view frustum between view depths d0 and d1.
std::array<glm::vec3, 8> sliceCorners(const render::FrameView& view, float d0, float d1);

// Directional light fitted to a slice (corners) for a map of `resolution` texels:
//  - Stable: an orthographic square of the slice's bounding-sphere diameter, its centre
//    snapped to whole texels in world light space (view::snapToTexels with the camera's world
//    position): the map's texel grid stays fixed in the world while the camera moves or turns,
//    so static shadows do not shimmer;
//  - Tight: the slice corners' light-space box (sharpest, shimmers).
// x and y cover the slice; the depth range spans the scene's light-space depth (localBounds),
// so every caster between the light and the slice is in the map.
view::LightSpace fitCascade(CascadeFit fit, const render::FrameView& view,
                            const std::array<glm::vec3, 8>& corners,
                            const scene::Bounds& localBounds, uint32_t resolution);

}  // namespace shadowlab::render
