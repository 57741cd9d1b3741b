#pragma once
// The parameter panel: one ImGui widget per declared parameter, generated from the technique's
// ParamDecls alone, so a new technique or parameter appears in the viewer without UI code.
//
//   Bool       -> checkbox
//   Int        -> slider over min..max (ctrl+click types a value, clamped)
//   Float      -> logarithmic slider when min > 0 and max/min >= 100, else a number field when
//                 the range is huge (max - min > 1e4: a slider pixel would be too coarse), else a
//                 slider; values are clamped to the declared range
//   Enum       -> combo box of the choices
//   Resolution -> an "auto" checkbox and a slider over the powers of two in min..max
// Each widget's tooltip is ParamDecl::help, plus "(reallocates)" when a change re-creates the
// technique. Sliders report a change only when the value actually changes (a power-of-two slider
// at most once per step), so dragging a reallocating one re-creates the technique a few times,
// not every frame; number fields commit on Enter.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "framework/shadow/params.h"

namespace shadowlab::viewer {

// The order the panel shows a technique's parameters in: resolution-type parameters first (grid
// and map resolution are the prominent sliders), then the declaration order.
std::vector<size_t> panelOrder(const std::vector<shadow::ParamDecl>& decls);

// The parameters the panel shows, in panelOrder: those whose declared condition holds
// (ParamSet::applies); "kernel" appears only while filter=pcf.
std::vector<size_t> shownParams(const shadow::ParamSet& params);

// Pixels the panel keeps right of its widgets: the longest shown label and ImGui's spacing
// (ImGui's default item width, 65 % of the window, cut "resolution" to "resoluti"). Needs an
// ImGui frame (the font).
float labelReserve(const shadow::ParamSet& params);

// Draws one widget per shown parameter into the current window (ImGui must be inside a frame and a
// Begin/End). Returns the qualified names ("izb.grid") of the parameters the user changed this
// frame, whose new values are already set in `params`.
// `rects` (optional) receives each parameter's main widget rectangle, in window pixels, by
// qualified name: scripted input clicks the real widgets through it.
struct WidgetRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
std::vector<std::string> drawParamPanel(shadow::ParamSet& params,
                                        std::map<std::string, WidgetRect>* rects = nullptr);

// True when any of `changed` (qualified or local names of `params`) is a reallocating parameter:
// the pane re-creates its technique. Throws shadow::ParamError for an unknown name.
bool needsReallocation(const shadow::ParamSet& params, const std::vector<std::string>& changed);

// The choices drawParamPanel makes, exposed for tests.
enum class FloatWidget { Slider, LogSlider, Input };
FloatWidget floatWidget(const shadow::ParamDecl& decl);
// The powers of two in [min, max] of a Resolution (empty when there is none).
std::vector<int64_t> resolutionSteps(const shadow::ParamDecl& decl);
// The value a Resolution takes when "auto" is unticked: its default if that is not auto, else
// the middle power of two (1024 for 64..8192), else min.
int64_t manualResolution(const shadow::ParamDecl& decl);

}  // namespace shadowlab::viewer
