// The generated parameter panel, in a headless ImGui context: no window, no renderer; the font
// atlas is built on the CPU and the draw data is never submitted. Input is injected through
// ImGuiIO as a platform backend would (1.86: io.MousePos and io.MouseDown).

#include "apps/viewer/param_panel.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <imgui.h>

#include "framework/shadow/registry.h"

namespace shadowlab::viewer {
namespace {

using shadow::ParamDecl;
using shadow::ParamSet;
using shadow::ParamType;

// One ImGui context for a test; frames are drawn with frame().
class HeadlessImGui {
  public:
    HeadlessImGui() {
        IMGUI_CHECKVERSION();
        m_context = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;  // no imgui.ini in the test's working directory
        io.LogFilename = nullptr;
        io.DisplaySize = ImVec2(800, 600);
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the atlas NewFrame requires
    }
    ~HeadlessImGui() { ImGui::DestroyContext(m_context); }

    // One frame with the panel alone in a window at the top-left; returns the changes.
    // `firstItem` gets the top-left of the panel's first widget, `lastItem` the rectangle of its
    // last one (both in screen pixels, as the mouse position).
    std::vector<std::string> frame(ParamSet& params, ImVec2* firstItem = nullptr,
                                   ImVec2* lastMin = nullptr, ImVec2* lastMax = nullptr) {
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(700, 500));
        ImGui::Begin("params", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
        if (firstItem) *firstItem = ImGui::GetCursorScreenPos();
        std::vector<std::string> changed = drawParamPanel(params);
        if (lastMin) *lastMin = ImGui::GetItemRectMin();
        if (lastMax) *lastMax = ImGui::GetItemRectMax();
        ImGui::End();
        ImGui::Render();
        return changed;
    }

    void mouse(ImVec2 pos, bool down) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = pos;
        io.MouseDown[0] = down;
    }

  private:
    ImGuiContext* m_context = nullptr;
};

std::vector<std::string> localNames(const std::vector<ParamDecl>& decls,
                                    const std::vector<size_t>& order) {
    std::vector<std::string> names;
    for (size_t i : order) names.push_back(decls[i].name);
    return names;
}

const ParamDecl& declOf(const std::string& technique, const std::string& name) {
    const auto& params = shadow::Registry::instance().get(technique).params;
    return *std::find_if(params.begin(), params.end(),
                         [&](const ParamDecl& d) { return d.name == name; });
}

TEST(ParamPanel, ResolutionParametersComeFirst) {
    for (const char* technique : {"izb", "shadowmap"}) {
        SCOPED_TRACE(technique);
        const auto& decls = shadow::Registry::instance().get(technique).params;
        const std::vector<size_t> order = panelOrder(decls);
        ASSERT_EQ(order.size(), decls.size());
        std::vector<size_t> sorted = order;
        std::sort(sorted.begin(), sorted.end());
        for (size_t i = 0; i < sorted.size(); ++i) EXPECT_EQ(sorted[i], i);  // a permutation
        EXPECT_EQ(decls[order[0]].type, ParamType::Resolution);
        // Resolutions, then everything else in declaration order.
        bool seenOther = false;
        size_t lastOther = 0;
        for (size_t i : order) {
            if (decls[i].type == ParamType::Resolution) {
                EXPECT_FALSE(seenOther) << decls[i].name;
            } else {
                if (seenOther) {
                    EXPECT_GT(i, lastOther);
                }
                seenOther = true;
                lastOther = i;
            }
        }
    }
    const std::vector<size_t> izb = panelOrder(shadow::Registry::instance().get("izb").params);
    EXPECT_EQ(localNames(shadow::Registry::instance().get("izb").params, izb)[0], "grid");
    EXPECT_EQ(localNames(shadow::Registry::instance().get("izb").params, izb)[1], "spp");
    const auto& sm = shadow::Registry::instance().get("shadowmap").params;
    EXPECT_EQ(localNames(sm, panelOrder(sm))[0], "resolution");
}

TEST(ParamPanel, WidgetChoices) {
    EXPECT_EQ(floatWidget(declOf("izb", "epsilon")), FloatWidget::LogSlider);          // 1e-7..0.1
    EXPECT_EQ(floatWidget(declOf("izb", "lambda")), FloatWidget::Slider);              // 0..1
    EXPECT_EQ(floatWidget(declOf("shadowmap", "bias_constant")), FloatWidget::Input);  // 0..1e6
    EXPECT_EQ(floatWidget(ParamDecl::real("x", 10, 1, 1e6, "")), FloatWidget::LogSlider);
    EXPECT_EQ(resolutionSteps(declOf("izb", "grid")),
              (std::vector<int64_t>{64, 128, 256, 512, 1024, 2048, 4096, 8192}));
    EXPECT_EQ(resolutionSteps(ParamDecl::resolution("r", 0, 100, 1000, "")),
              (std::vector<int64_t>{128, 256, 512}));
    EXPECT_TRUE(resolutionSteps(ParamDecl::resolution("r", 0, 100, 120, "")).empty());
    EXPECT_EQ(manualResolution(declOf("izb", "grid")), 1024);  // default auto: the middle step
    EXPECT_EQ(manualResolution(declOf("shadowmap", "resolution")), 2048);  // its default
    EXPECT_EQ(manualResolution(ParamDecl::resolution("r", 0, 100, 120, "")), 100);
}

TEST(ParamPanel, NeedsReallocation) {
    const ParamSet izb = shadow::Registry::instance().defaults("izb");
    EXPECT_FALSE(needsReallocation(izb, {}));
    EXPECT_FALSE(needsReallocation(izb, {"izb.cull", "izb.lambda"}));
    EXPECT_TRUE(needsReallocation(izb, {"izb.cull", "izb.grid"}));
    EXPECT_TRUE(needsReallocation(izb, {"fit"}));
    EXPECT_THROW(needsReallocation(izb, {"izb.nosuch"}), shadow::ParamError);
}

TEST(ParamPanel, DrawsEveryTechniqueWithoutInputAndChangesNothing) {
    HeadlessImGui ui;
    const auto techniques = shadow::Registry::instance().all();
    ASSERT_GE(techniques.size(), 4u);  // reference, izb, shadowmap, cascades
    for (const shadow::TechniqueInfo* info : techniques) {
        SCOPED_TRACE(info->name);
        ParamSet params(info->name, info->params);
        const nlohmann::json before = params.toJson();
        for (int f = 0; f < 3; ++f) EXPECT_TRUE(ui.frame(params).empty());
        EXPECT_EQ(params.toJson(), before);
        ASSERT_NE(ImGui::GetDrawData(), nullptr);
        EXPECT_GT(ImGui::GetDrawData()->TotalVtxCount, 0);
    }
    // Non-default values draw too (auto resolutions, values off the power-of-two steps).
    ParamSet izb = shadow::Registry::instance().defaults("izb");
    izb.assign("izb.grid=1000");
    izb.assign("izb.epsilon=1e-7");
    EXPECT_TRUE(ui.frame(izb).empty());
    EXPECT_EQ(izb.getInt("grid"), 1000);
}

// Parameters whose declared condition does not hold are not drawn: the EVSM exponents appear
// with filter=evsm only, the PCF kernel with pcf only.
TEST(ParamPanel, ParametersThatDoNotApplyAreHidden) {
    ParamSet map = shadow::Registry::instance().defaults("shadowmap");
    auto shown = [&] { return localNames(map.decls(), shownParams(map)); };
    auto has = [](const std::vector<std::string>& names, const char* name) {
        return std::find(names.begin(), names.end(), name) != names.end();
    };
    EXPECT_TRUE(has(shown(), "kernel"));  // pcf, the default
    EXPECT_FALSE(has(shown(), "evsm_positive"));
    EXPECT_FALSE(has(shown(), "radius"));
    map.assign("filter=evsm");
    EXPECT_FALSE(has(shown(), "kernel"));
    EXPECT_TRUE(has(shown(), "evsm_positive"));
    EXPECT_FALSE(has(shown(), "receiver_plane"));
    EXPECT_TRUE(has(shown(), "bias_slope"));  // no condition: always
    EXPECT_LT(shownParams(map).size(), map.decls().size());
    HeadlessImGui ui;
    EXPECT_TRUE(ui.frame(map).empty());  // drawn with the item width the labels leave
}

// Press and release the left button over `at`, a frame each, after a frame that only moves there
// (ImGui decides hovering from the previous position). Returns every change reported.
std::vector<std::string> click(HeadlessImGui& ui, ParamSet& params, ImVec2 at) {
    std::vector<std::string> all;
    for (bool down : {false, true, false}) {
        ui.mouse(at, down);
        for (const std::string& c : ui.frame(params)) all.push_back(c);
    }
    return all;
}

TEST(ParamPanel, ClickingACheckboxChangesTheValue) {
    // The real izb.cull declaration alone, so the checkbox is the panel's only widget.
    ParamSet params("izb", {declOf("izb", "cull")});
    ASSERT_TRUE(params.getBool("cull"));
    HeadlessImGui ui;
    ImVec2 first;
    ui.frame(params, &first);
    // The box is a square of the frame height at the start of the line.
    const float box = ImGui::GetFrameHeight();
    const ImVec2 at(first.x + box * 0.5f, first.y + box * 0.5f);
    EXPECT_EQ(click(ui, params, at), std::vector<std::string>{"izb.cull"});
    EXPECT_FALSE(params.getBool("cull"));
    EXPECT_FALSE(needsReallocation(params, {"izb.cull"}));
    // And back.
    EXPECT_EQ(click(ui, params, at), std::vector<std::string>{"izb.cull"});
    EXPECT_TRUE(params.getBool("cull"));
    // Clicking outside any widget changes nothing.
    EXPECT_TRUE(click(ui, params, ImVec2(first.x + 600, first.y + 300)).empty());
}

TEST(ParamPanel, ClickingAutoPicksAManualResolutionAndBack) {
    ParamSet params("izb", {declOf("izb", "grid")});
    ASSERT_EQ(params.getInt("grid"), 0);  // auto
    HeadlessImGui ui;
    ImVec2 first;
    ui.frame(params, &first);
    const float box = ImGui::GetFrameHeight();
    const ImVec2 at(first.x + box * 0.5f, first.y + box * 0.5f);
    EXPECT_EQ(click(ui, params, at), std::vector<std::string>{"izb.grid"});
    EXPECT_EQ(params.getInt("grid"), 1024);
    EXPECT_TRUE(needsReallocation(params, {"izb.grid"}));
    EXPECT_EQ(click(ui, params, at), std::vector<std::string>{"izb.grid"});
    EXPECT_EQ(params.getInt("grid"), 0);
}

TEST(ParamPanel, ClickingASliderEndSetsAPowerOfTwoInRange) {
    ParamSet params("izb", {declOf("izb", "grid")});
    params.assign("grid=1024");
    HeadlessImGui ui;
    ImVec2 min, max;
    ui.frame(params, nullptr, &min, &max);
    // The slider is the last item; its frame starts at the item's left edge and is
    // CalcItemWidth() wide under the panel's item width (the label follows). A click jumps the
    // grab to the click.
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(700, 500));
    ImGui::Begin("params", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    ImGui::SetCursorScreenPos(min);  // a negative item width counts from the cursor
    ImGui::PushItemWidth(-labelReserve(params));
    const float width = ImGui::CalcItemWidth();
    ImGui::PopItemWidth();
    ImGui::End();
    ImGui::Render();
    const float y = (min.y + max.y) * 0.5f;
    const std::vector<std::string> right = click(ui, params, ImVec2(min.x + width - 2, y));
    EXPECT_FALSE(right.empty());
    EXPECT_EQ(params.getInt("grid"), 8192);
    click(ui, params, ImVec2(min.x + 2, y));
    EXPECT_EQ(params.getInt("grid"), 64);
}

}  // namespace
}  // namespace shadowlab::viewer
