#pragma once
// Scenes whose shadows the closed-form oracle (closed_form.h) knows exactly: a ground quad and
// convex occluders, one mesh each, with a camera that sees the shadows and a directional and a
// spot light that cast them into view. Camera and light positions are exact in fp32, so the
// GPU's camera-relative offsets are the oracle's.

#include <string>

#include "framework/scene/scene.h"
#include "framework/view/camera.h"
#include "framework/view/light.h"

namespace shadowlab::test {

struct ClosedFormScene {
    std::string name;
    scene::Scene scene;
    view::Camera camera;
    view::Light sun;   // directional
    view::Light spot;  // its cone's edge crosses the view
};

// A square tilted about an oblique axis, floating, and a box turned about the vertical, standing
// on the ground (its contact with the ground is a concave crease).
ClosedFormScene squareAndBoxScene();
// Two floating bars along oblique directions: one about a pixel thick at the test resolution
// (160x90), one about a third of a pixel.
ClosedFormScene thinBarsScene();
// A floating UV sphere (48 segments, 24 rings).
ClosedFormScene sphereScene();

}  // namespace shadowlab::test
