#include "apps/viewer/pane_overlay.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "apps/viewer/flicker_window.h"
#include "framework/shadow/registry.h"

namespace shadowlab::viewer {

namespace {

constexpr float kPad = 4.0f;  // pixels between an overlay's text and its box
constexpr ImU32 kText = IM_COL32(255, 240, 120, 255);
constexpr ImU32 kBox = IM_COL32(0, 0, 0, 170);
constexpr float kBarWidth = 160.0f;  // the colour bar, pixels
constexpr float kBarHeight = 10.0f;
constexpr int kZoomRadius = 7;      // the magnifier shows (2 r + 1)^2 pixels ...
constexpr float kZoomScale = 8.0f;  // ... each this many window pixels wide

std::string fixed(const char* format, double v) {
    char text[64];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

// The unit a technique declares for its debug image `name` ("" when it declares none).
std::string debugUnit(const std::string& technique, const std::string& name) {
    const shadow::TechniqueInfo* info = shadow::Registry::instance().find(technique);
    static const std::vector<shadow::OutputDecl> kNone;
    for (const shadow::OutputDecl& d : info ? info->outputs : kNone)
        if (d.kind == shadow::OutputDecl::Kind::DebugImage && d.matches(name)) return d.unit;
    return "";
}

// A box of text lines at `at` (its top-left), clipped to `clip`.
void textBox(ImDrawList* draw, ImVec2 at, const std::vector<std::string>& lines, const Rect& clip) {
    float width = 0.0f;
    for (const std::string& l : lines) width = std::max(width, ImGui::CalcTextSize(l.c_str()).x);
    const float line = ImGui::GetTextLineHeight();
    draw->PushClipRect(ImVec2(float(clip.x), float(clip.y)),
                       ImVec2(float(clip.x + clip.width), float(clip.y + clip.height)), true);
    draw->AddRectFilled(
        at, ImVec2(at.x + width + 2 * kPad, at.y + line * float(lines.size()) + 2 * kPad), kBox);
    for (size_t i = 0; i < lines.size(); ++i)
        draw->AddText(ImVec2(at.x + kPad, at.y + kPad + line * float(i)), kText, lines[i].c_str());
    draw->PopClipRect();
}

ImU32 rampColour(ColourBar::Ramp ramp, float t) {
    if (ramp == ColourBar::Ramp::Heat) {
        const glm::vec3 c = heatColour(t);
        return IM_COL32(int(c.r * 255), int(c.g * 255), int(c.b * 255), 255);
    }
    // As compare::signedErrorImage: blue (too dark) at 0, white at 1/2, red (too bright) at 1.
    const float d = 2.0f * t - 1.0f, m = std::min(1.0f, std::fabs(d));
    const float r = d < 0 ? 1 - m : 1, g = 1 - m, b = d > 0 ? 1 - m : 1;
    return IM_COL32(int(r * 255), int(g * 255), int(b * 255), 255);
}

void drawColourBar(ImDrawList* draw, const ColourBar& bar, const Rect& r) {
    const float line = ImGui::GetTextLineHeight();
    const ImVec2 at(float(r.x) + 6.0f, float(r.y + r.height) - kBarHeight - 2 * line - 3 * kPad);
    if (at.y < float(r.y) + 4 * line) return;  // a pane too small for it
    draw->AddRectFilled(ImVec2(at.x - kPad, at.y - kPad),
                        ImVec2(at.x + kBarWidth + kPad, at.y + kBarHeight + 2 * line + 2 * kPad),
                        kBox);
    constexpr int kSteps = 32;
    for (int i = 0; i < kSteps; ++i) {
        const float x0 = at.x + kBarWidth * float(i) / kSteps;
        const float x1 = at.x + kBarWidth * float(i + 1) / kSteps;
        draw->AddRectFilled(ImVec2(x0, at.y), ImVec2(x1, at.y + kBarHeight),
                            rampColour(bar.ramp, (float(i) + 0.5f) / kSteps));
    }
    const std::string lo = fixed("%.3g", bar.low), hi = fixed("%.3g", bar.high);
    const float textY = at.y + kBarHeight + 1.0f;
    draw->AddText(ImVec2(at.x, textY), kText, lo.c_str());
    draw->AddText(ImVec2(at.x + kBarWidth - ImGui::CalcTextSize(hi.c_str()).x, textY), kText,
                  hi.c_str());
    draw->AddText(ImVec2(at.x, textY + line), kText, bar.caption.c_str());
}

// The pixels around the inspected one, magnified, from the image the pane shows.
void drawMagnifier(ImDrawList* draw, const Pane& pane, const PixelReadout& at, ImVec2 corner) {
    const metrics::ImageF& im = pane.image();
    if (im.empty() || im.channels < 3) return;
    const float side = kZoomScale * float(2 * kZoomRadius + 1);
    draw->AddRectFilled(ImVec2(corner.x - 2, corner.y - 2),
                        ImVec2(corner.x + side + 2, corner.y + side + 2), kBox);
    for (int dy = -kZoomRadius; dy <= kZoomRadius; ++dy) {
        for (int dx = -kZoomRadius; dx <= kZoomRadius; ++dx) {
            const int x = int(at.x) + dx, y = int(at.y) + dy;
            if (x < 0 || y < 0 || x >= int(im.width) || y >= int(im.height)) continue;
            const float* p = &im.data[(size_t(y) * im.width + size_t(x)) * im.channels];
            const ImVec2 a(corner.x + kZoomScale * float(dx + kZoomRadius),
                           corner.y + kZoomScale * float(dy + kZoomRadius));
            draw->AddRectFilled(a, ImVec2(a.x + kZoomScale, a.y + kZoomScale),
                                IM_COL32(int(std::clamp(p[0], 0.0f, 1.0f) * 255),
                                         int(std::clamp(p[1], 0.0f, 1.0f) * 255),
                                         int(std::clamp(p[2], 0.0f, 1.0f) * 255), 255));
        }
    }
    const ImVec2 c(corner.x + kZoomScale * kZoomRadius, corner.y + kZoomScale * kZoomRadius);
    draw->AddRect(c, ImVec2(c.x + kZoomScale, c.y + kZoomScale), IM_COL32(255, 0, 255, 255));
}

void drawInspector(const Pane& pane, size_t index, const Rect& rect) {
    const ImGuiIO& io = ImGui::GetIO();
    const std::optional<PixelReadout> at = pixelAt(pane, rect, io.MousePos.x, io.MousePos.y);
    if (!at) return;
    ImGui::BeginTooltip();
    ImGui::Text("pane %zu, pixel (%u, %u)", index + 1, at->x, at->y);
    for (const auto& [name, value] : at->values) ImGui::Text("%-12s %.4g", name.c_str(), value);
    const float side = kZoomScale * float(2 * kZoomRadius + 1);
    const ImVec2 corner = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(side, side));
    drawMagnifier(ImGui::GetWindowDrawList(), pane, *at, corner);
    ImGui::EndTooltip();
}

}  // namespace

std::string differingParams(const shadow::ParamSet& params) {
    std::string out;
    for (const shadow::ParamDecl& d : params.decls()) {
        if (!params.applies(d.name)) continue;
        const std::string now = d.valueText(params.value(d.name));
        if (now == d.valueText(d.defaultValue)) continue;
        out += (out.empty() ? "" : " ") + d.name + "=" + now;
    }
    return out;
}

std::vector<std::string> overlayLines(const Pane& pane, size_t index) {
    std::vector<std::string> lines = {"pane " + std::to_string(index + 1) + ": " +
                                      pane.technique() + " (" + pane.show + ")"};
    if (pane.technique() != shadow::kUnshadowed) {
        const std::string differs = differingParams(pane.params());
        if (!differs.empty()) lines.push_back(differs);
    }
    if (!pane.error().empty()) {
        lines.push_back("failed: see the panel");
        return lines;
    }
    lines.push_back(fixed("%.2f ms", pane.techniqueMs()));
    if (const auto& e = pane.referenceError(); e && pane.reference())
        lines.push_back(fixed("wrong: interior %.3f %%", 100.0 * e->interior.wrongFraction) +
                        fixed(", edge %.3f %%", 100.0 * e->edge.wrongFraction));
    if (const std::string missing = pane.missingView(); !missing.empty()) lines.push_back(missing);
    return lines;
}

std::optional<ColourBar> colourBarOf(const Pane& pane) {
    if (pane.show == "error" && pane.reference())
        return ColourBar{ColourBar::Ramp::Diverging, -1.0f, 1.0f,
                         "error: blue too dark, red too bright"};
    if (pane.show == "flicker" && pane.flicker().frames() > 0)
        return ColourBar{ColourBar::Ramp::Heat, 0.0f, kFlickerSaturation,
                         "excess flicker over the frames"};
    if (pane.show.rfind("debug:", 0) == 0 && pane.missingView().empty() && pane.heatTop() > 0) {
        const std::string name = pane.show.substr(6);
        const std::string unit = debugUnit(pane.technique(), name);
        return ColourBar{ColourBar::Ramp::Heat, 0.0f, pane.heatTop(),
                         name + (unit.empty() ? "" : " (" + unit + ")")};
    }
    return std::nullopt;
}

std::optional<PixelReadout> pixelAt(const Pane& pane, const Rect& rect, double x, double y) {
    const metrics::ImageF& vis = pane.visibility();
    if (!rect.contains(x, y) || vis.empty() || rect.width <= 0 || rect.height <= 0)
        return std::nullopt;
    // As compose() scales the pane's image into its rectangle (nearest).
    PixelReadout r;
    r.x = std::min(vis.width - 1, uint32_t((x - rect.x) * vis.width / rect.width));
    r.y = std::min(vis.height - 1, uint32_t((y - rect.y) * vis.height / rect.height));
    auto valueOf = [&](const metrics::ImageF& im) { return im.at(r.x, r.y, 0); };
    r.values.emplace_back("visibility", valueOf(vis));
    if (const metrics::ImageF* ref = pane.reference()) {
        r.values.emplace_back("reference", valueOf(*ref));
        r.values.emplace_back("error", valueOf(vis) - valueOf(*ref));
    }
    for (const auto& [name, image] : pane.debugImages())
        if (image.width == vis.width && image.height == vis.height)
            r.values.emplace_back(name, valueOf(image));
    return r;
}

void drawPaneOverlays(const PaneSet& panes, const std::vector<Rect>& rects,
                      OverlayOptions options) {
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    const ImGuiIO& io = ImGui::GetIO();
    for (size_t i = 0; i < rects.size() && i < panes.all.size(); ++i) {
        const Pane& pane = *panes.all[i];
        const Rect& r = rects[i];
        if (options.overlays) {
            textBox(draw, ImVec2(float(r.x) + 4.0f, float(r.y) + 4.0f), overlayLines(pane, i), r);
            if (const std::optional<ColourBar> bar = colourBarOf(pane))
                drawColourBar(draw, *bar, r);
        }
        if (!io.WantCaptureMouse && r.contains(io.MousePos.x, io.MousePos.y))
            drawInspector(pane, i, r);
    }
}

}  // namespace shadowlab::viewer
