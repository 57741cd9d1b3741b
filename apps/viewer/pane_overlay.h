#pragma once
// What the viewer draws over its panes each frame, on ImGui's foreground draw list:
//   - per pane a short overlay: its number and technique, what it shows, the parameters that
//     differ from the technique's defaults (so two IZB panes read apart), the technique's GPU
//     time, and the error against the reference once traced; or why a debug view is empty;
//   - a colour bar with its end values on every heat map (error, flicker, debug images);
//   - the pixel inspector under the pointer: the pixel's visibility, reference, error and debug
//     values (list length, texel density, ...), with the pixels around it magnified (the zoom).
// The readouts are plain functions, tested without a window.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "apps/viewer/layout.h"
#include "apps/viewer/viewer_state.h"

namespace shadowlab::viewer {

// "resolution=512 filter=hard": the parameters whose value is not the default, among those
// that apply (ParamSet::applies), in declaration order; empty at the defaults.
std::string differingParams(const shadow::ParamSet& params);

// The overlay's lines for one pane (the first is its title).
std::vector<std::string> overlayLines(const Pane& pane, size_t index);

// A heat map's legend: the values at its two ends, what they mean, and which ramp it is.
struct ColourBar {
    enum class Ramp { Heat, Diverging } ramp = Ramp::Heat;
    float low = 0.0f, high = 1.0f;
    std::string caption;  // "list length", "error: blue too dark, red too bright"
};
// The pane's colour bar, or none when it shows no heat map (lit, visibility, or nothing yet).
std::optional<ColourBar> colourBarOf(const Pane& pane);

// The pane's values at window pixel (x, y) inside `rect`: the image pixel under it and, by
// name, what the pane holds there ("visibility", "reference", "error", then each debug image).
struct PixelReadout {
    uint32_t x = 0, y = 0;
    std::vector<std::pair<std::string, float>> values;
};
std::optional<PixelReadout> pixelAt(const Pane& pane, const Rect& rect, double x, double y);

// Draws the overlays and colour bars of the shown panes (unless switched off, for bare
// screenshots), and the inspector where the pointer is over a pane and not over the panel.
struct OverlayOptions {
    bool overlays = true;
};
void drawPaneOverlays(const PaneSet& panes, const std::vector<Rect>& rects,
                      OverlayOptions options = {});

}  // namespace shadowlab::viewer
