#pragma once
// A scene file's animation (scene.h's Animation) evaluated at time t, in seconds: the camera on
// its path, the light turned about world +Y, and the moving object displaced. Pure functions:
// the viewer plays them; tests check them without a window.

#include "framework/scene/scene.h"

namespace shadowlab::scene {

// The camera path's key frames are one second apart and loop; between two, position, forward
// and up are interpolated linearly (forward and up renormalised), the lens is the earlier key's.
// Requires a non-empty path.
view::Camera cameraAt(const Animation& animation, double t);

// `light` turned by lightRotationSpeed * t about world +Y (direction, and a spot's position).
view::Light lightAt(const Animation& animation, const view::Light& light, double t);

// The moving object's displacement: it moves at movingAxis * sin(pi t / 2) world units per
// second (the file's "sin-modulated, period 4 s"), so its offset is the integral,
// movingAxis * (2 / pi) * (1 - cos(pi t / 2)): 0 at t = 0, back to 0 every 4 s.
glm::vec3 movingOffset(const Animation& animation, double t);

// `base` with the moving object's meshes displaced by movingOffset(t) (a copy; the scene's
// other meshes are unchanged). Without a moving object, a plain copy.
Scene animatedScene(const Scene& base, double t);

}  // namespace shadowlab::scene
