#include "apps/viewer/param_panel.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <imgui.h>

namespace shadowlab::viewer {

namespace {

using shadow::ParamDecl;
using shadow::ParamType;
using shadow::ParamValue;

constexpr double kLogRatio = 100.0;           // max/min from which a float slider is logarithmic
constexpr double kHugeRange = 1e4;            // max - min beyond which a float gets a number field
constexpr const char* kFloatFormat = "%.4g";  // %g: the same format suits 1e-7 and 1500

void tooltip(const ParamDecl& d) {
    // AllowWhenDisabled: the resolution slider is disabled while "auto" is ticked, and its help
    // matters most then.
    if (!ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
    if (d.help.empty() && !d.reallocates) return;
    ImGui::SetTooltip("%s%s%s", d.help.c_str(), d.help.empty() || !d.reallocates ? "" : "\n",
                      d.reallocates ? "(reallocates)" : "");
}

std::optional<ParamValue> drawBool(const ParamDecl& d, const ParamValue& current) {
    bool v = std::get<bool>(current);
    const bool changed = ImGui::Checkbox(d.name.c_str(), &v);
    tooltip(d);
    if (!changed) return std::nullopt;
    return v;
}

std::optional<ParamValue> drawInt(const ParamDecl& d, const ParamValue& current) {
    // int64 widgets: a declared range need not fit an int.
    const int64_t lo = int64_t(d.min), hi = int64_t(d.max);
    int64_t v = std::get<int64_t>(current);
    const bool changed = ImGui::SliderScalar(d.name.c_str(), ImGuiDataType_S64, &v, &lo, &hi,
                                             nullptr, ImGuiSliderFlags_AlwaysClamp);
    tooltip(d);
    if (!changed) return std::nullopt;
    return std::clamp(v, lo, hi);
}

std::optional<ParamValue> drawFloat(const ParamDecl& d, const ParamValue& current) {
    // Double widgets: a float round trip could step outside a range like [1e-7, 0.1] by an ulp.
    double v = std::get<double>(current);
    bool changed = false;
    switch (floatWidget(d)) {
        case FloatWidget::Input:
            changed = ImGui::InputScalar(d.name.c_str(), ImGuiDataType_Double, &v, nullptr, nullptr,
                                         "%.6g", ImGuiInputTextFlags_EnterReturnsTrue);
            break;
        case FloatWidget::LogSlider:
        case FloatWidget::Slider: {
            const ImGuiSliderFlags flags =
                ImGuiSliderFlags_AlwaysClamp |
                (floatWidget(d) == FloatWidget::LogSlider ? ImGuiSliderFlags_Logarithmic : 0);
            changed = ImGui::SliderScalar(d.name.c_str(), ImGuiDataType_Double, &v, &d.min, &d.max,
                                          kFloatFormat, flags);
            break;
        }
    }
    tooltip(d);
    if (!changed || !std::isfinite(v)) return std::nullopt;
    return std::clamp(v, d.min, d.max);
}

std::optional<ParamValue> drawEnum(const ParamDecl& d, const ParamValue& current) {
    const std::string& v = std::get<std::string>(current);
    std::optional<ParamValue> picked;
    if (ImGui::BeginCombo(d.name.c_str(), v.c_str())) {
        for (const std::string& choice : d.choices) {
            const bool selected = choice == v;
            if (ImGui::Selectable(choice.c_str(), selected) && !selected) picked = choice;
            if (selected) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
    }
    tooltip(d);
    return picked;
}

size_t nearestStep(const std::vector<int64_t>& steps, int64_t v) {
    size_t best = 0;
    for (size_t i = 1; i < steps.size(); ++i)
        if (std::abs(std::log2(double(steps[i])) - std::log2(double(v))) <
            std::abs(std::log2(double(steps[best])) - std::log2(double(v))))
            best = i;
    return best;
}

std::optional<ParamValue> drawResolution(const ParamDecl& d, const ParamValue& current) {
    const int64_t v = std::get<int64_t>(current);
    std::optional<ParamValue> result;
    bool isAuto = v == 0;
    if (ImGui::Checkbox("auto", &isAuto)) result = isAuto ? int64_t(0) : manualResolution(d);
    tooltip(d);
    ImGui::SameLine();
    ImGui::BeginDisabled(isAuto);
    const std::vector<int64_t> steps = resolutionSteps(d);
    const int64_t shown = v == 0 ? manualResolution(d) : v;
    if (steps.empty()) {
        // No power of two in the range: a plain slider over it.
        const int64_t lo = int64_t(d.min), hi = int64_t(d.max);
        int64_t s = shown;
        if (ImGui::SliderScalar(d.name.c_str(), ImGuiDataType_S64, &s, &lo, &hi, nullptr,
                                ImGuiSliderFlags_AlwaysClamp) &&
            !isAuto)
            result = std::clamp(s, lo, hi);
    } else {
        // The slider moves an index; its text is the resolution itself (a format without a
        // conversion prints as is). NoInput: ctrl+click would type an index, not texels.
        int index = int(nearestStep(steps, shown));
        const std::string text = isAuto ? "auto" : d.valueText(v);
        if (ImGui::SliderInt(d.name.c_str(), &index, 0, int(steps.size()) - 1, text.c_str(),
                             ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_NoInput |
                                 ImGuiSliderFlags_NoRoundToFormat) &&
            !isAuto)
            result = steps[size_t(std::clamp(index, 0, int(steps.size()) - 1))];
    }
    ImGui::EndDisabled();
    tooltip(d);
    if (result && *result == current) return std::nullopt;
    return result;
}

}  // namespace

FloatWidget floatWidget(const ParamDecl& d) {
    if (d.min > 0.0 && d.max / d.min >= kLogRatio) return FloatWidget::LogSlider;
    if (d.max - d.min > kHugeRange) return FloatWidget::Input;
    return FloatWidget::Slider;
}

std::vector<int64_t> resolutionSteps(const ParamDecl& d) {
    std::vector<int64_t> steps;
    for (int64_t p = 1; p > 0 && double(p) <= d.max; p *= 2)
        if (double(p) >= d.min) steps.push_back(p);
    return steps;
}

int64_t manualResolution(const ParamDecl& d) {
    if (const auto* def = std::get_if<int64_t>(&d.defaultValue); def && *def != 0) return *def;
    const std::vector<int64_t> steps = resolutionSteps(d);
    return steps.empty() ? int64_t(d.min) : steps[steps.size() / 2];
}

std::vector<size_t> panelOrder(const std::vector<ParamDecl>& decls) {
    std::vector<size_t> order(decls.size());
    for (size_t i = 0; i < decls.size(); ++i) order[i] = i;
    std::stable_partition(order.begin(), order.end(),
                          [&](size_t i) { return decls[i].type == ParamType::Resolution; });
    return order;
}

std::vector<size_t> shownParams(const shadow::ParamSet& params) {
    std::vector<size_t> shown;
    for (size_t i : panelOrder(params.decls()))
        if (params.applies(params.decls()[i].name)) shown.push_back(i);
    return shown;
}

float labelReserve(const shadow::ParamSet& params) {
    float label = 0.0f;
    for (size_t i : shownParams(params))
        label = std::max(label, ImGui::CalcTextSize(params.decls()[i].name.c_str()).x);
    return label + ImGui::GetStyle().ItemInnerSpacing.x + 2.0f;
}

std::vector<std::string> drawParamPanel(shadow::ParamSet& params,
                                        std::map<std::string, WidgetRect>* rects) {
    std::vector<std::string> changed;
    const std::vector<ParamDecl>& decls = params.decls();
    const std::vector<size_t> shown = shownParams(params);
    ImGui::PushItemWidth(-labelReserve(params));
    for (size_t i : shown) {
        const ParamDecl& d = decls[i];
        const std::string qualified = params.technique() + "." + d.name;
        const ParamValue& current = params.value(d.name);
        ImGui::PushID(d.name.c_str());
        std::optional<ParamValue> next;
        switch (d.type) {
            case ParamType::Bool:
                next = drawBool(d, current);
                break;
            case ParamType::Int:
                next = drawInt(d, current);
                break;
            case ParamType::Float:
                next = drawFloat(d, current);
                break;
            case ParamType::Enum:
                next = drawEnum(d, current);
                break;
            case ParamType::Resolution:
                next = drawResolution(d, current);
                break;
        }
        if (rects) {
            const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
            (*rects)[qualified] = {a.x, a.y, b.x, b.y};
        }
        ImGui::PopID();
        if (!next) continue;
        try {
            params.set(qualified, *next);
            changed.push_back(qualified);
        } catch (const shadow::ParamError&) {
            // The widgets clamp to the declared range, so this is unreachable; dropping the
            // edit keeps the panel alive rather than ending the viewer over one value.
        }
    }
    ImGui::PopItemWidth();
    return changed;
}

bool needsReallocation(const shadow::ParamSet& params, const std::vector<std::string>& changed) {
    return std::any_of(changed.begin(), changed.end(),
                       [&](const std::string& name) { return params.decl(name).reallocates; });
}

}  // namespace shadowlab::viewer
