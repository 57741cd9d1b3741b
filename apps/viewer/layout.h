#pragma once
// Where the panes go in the window: the area left of the control panel, split by the layout.
// Pure arithmetic, so the split-line drag and the composition agree on every pixel.

#include <cstdint>
#include <vector>

#include "apps/viewer/viewer_config.h"
#include "framework/metrics/image.h"

namespace shadowlab::viewer {

struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
    bool contains(double px, double py) const {
        return px >= x && py >= y && px < x + width && py < y + height;
    }
};

inline constexpr int kPanelWidth = 360;  // the ImGui control panel, at the right
inline constexpr int kSplitGrab = 4;     // pixels either side of the split line that grab it

// One rectangle per pane (paneCount(layout)), inside a width x height window.
std::vector<Rect> paneRects(Layout layout, float split, int width, int height);
// The split line's x for Layout::Two.
int splitX(float split, int width);

// The window's pixels (RGBA8, width x height): each pane's RGB image (0..1, display-encoded)
// scaled into its rectangle (nearest), the background grey, and the split lines.
std::vector<uint8_t> compose(const std::vector<const metrics::ImageF*>& images,
                             const std::vector<Rect>& rects, int width, int height, bool bgra);

}  // namespace shadowlab::viewer
