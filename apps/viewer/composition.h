#pragma once
// This frame's panes: each rendered at its rectangle of the window (layout.h) with the shared
// camera and light, and what the composed window depends on, so that an unchanged window is
// not composed and uploaded again.

#include <string>
#include <vector>

#include "apps/viewer/layout.h"
#include "apps/viewer/viewer_state.h"
#include "framework/metrics/image.h"

namespace shadowlab::viewer {

struct Composition {
    std::vector<Rect> rects;
    std::vector<const metrics::ImageF*> images;  // the shown panes', in rects' order
    std::string key;  // equal keys: the composed window is unchanged (re-use the upload)
};

// Renders the shown panes for a width x height window (those that changed render again).
// While the camera is dragged they render at half size, so a slow technique on a CPU device
// keeps up; the full size follows when the drag ends.
Composition renderPanes(ViewerState& state, int width, int height);

}  // namespace shadowlab::viewer
