#pragma once
// The viewer's ImGui interface: the control panel (layout, light, one tab per pane with its
// technique, what it shows, its parameters and its timing table) and the mouse and keyboard
// camera (the overlays over the panes are pane_overlay.h's). The state it edits is
// viewer_state.h's.

#include <vector>

#include "apps/viewer/layout.h"
#include "apps/viewer/viewer_state.h"

namespace shadowlab::viewer {

// Mouse (left drag: orbit, right drag: pan, wheel: zoom, drag on the split line: move it) and
// keys (GLFW key codes, as ImGui 1.86's GLFW backend reports them: W/S zoom, A/D orbit; in fly
// mode WASD and Q/E move; the arrows turn the sun), where ImGui does not want them. Invalidates
// the panes when the camera or the sun moves. `width`: the window's, in pixels.
void handleInput(ViewerState& state, int width);
void drawPanel(ViewerState& state, int width, int height);

}  // namespace shadowlab::viewer
