#pragma once
// Default viewpoint and light for scenes whose description does not give them.

#include "framework/scene/scene.h"

namespace shadowlab::scene {

// A camera that sees the whole scene bounds, looking at their centre from a raised diagonal
// (azimuth 45 degrees, elevation ~30 degrees), with near/far planes hugging the bounds.
// `aspect` is width / height. An empty scene gives the default view::Camera.
view::Camera frameCamera(const Scene& scene, float aspect);

// The sun used when a scene has no lights: directional, from a raised diagonal (not parallel to
// any axis, so axis-aligned boxes cast non-degenerate shadows). Directional light needs no
// placement, so the scene only matters for future fitting; it is taken for API stability.
view::Light defaultSun(const Scene& scene);

}  // namespace shadowlab::scene
