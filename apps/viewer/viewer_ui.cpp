#include "apps/viewer/viewer_ui.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "apps/viewer/history_stats.h"
#include "apps/viewer/param_panel.h"
#include "framework/shadow/registry.h"

#ifndef SHADOWLAB_ASSET_DIR
#define SHADOWLAB_ASSET_DIR ""
#endif

namespace shadowlab::viewer {

namespace {

std::vector<std::string> techniqueNames() {
    std::vector<std::string> names = {shadow::kUnshadowed};
    for (const shadow::TechniqueInfo* t : shadow::Registry::instance().all())
        names.push_back(t->name);
    return names;
}

bool combo(const char* label, std::string& value, const std::vector<std::string>& items) {
    bool changed = false;
    if (ImGui::BeginCombo(label, value.c_str())) {
        for (const std::string& item : items) {
            if (ImGui::Selectable(item.c_str(), item == value)) {
                changed = item != value;
                value = item;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

// The last item's rectangle, for scripted clicks (viewer_script.h).
void recordButton(Interaction& ui, const std::string& name) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    ui.widgetRects[name] = {a.x, a.y, b.x, b.y};
}

// The technique's time over the last renders, with its median, 95th percentile and maximum
// beside the graph (over an animation a median alone hides the frames that hitch).
void historyPlot(const Pane& pane) {
    const std::vector<float> h(pane.history().begin(), pane.history().end());
    if (h.empty()) return;
    constexpr float kStatsWidth = 120.0f;  // pixels right of the graph: "median 123.45 ms"
    // A width in pixels: ImGui 1.86's PlotLines takes a negative width as is (an empty frame)
    // where other widgets count it from the right edge.
    const float width = std::max(40.0f, ImGui::GetContentRegionAvail().x - kStatsWidth);
    ImGui::PlotLines("##history", h.data(), int(h.size()), 0, "GPU ms per render", 0.0f, FLT_MAX,
                     ImVec2(width, 48));
    const HistoryStats s = historyStats(pane.history());
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::Text("median %.2f ms", s.medianMs);
    ImGui::Text("p95    %.2f ms", s.p95Ms);
    ImGui::Text("max    %.2f ms", s.maxMs);
    ImGui::EndGroup();
    ImGui::TextDisabled("over the last %zu renders", s.renders);
}

// The flicker view's numbers and legend: what the colours mean and what it costs.
void flickerLegend(const Pane& pane) {
    const FlickerWindow& f = pane.flicker();
    ImGui::Text("%zu of %zu frames, %.2f %% of pixels flicker", f.frames(), kFlickerFrames,
                100.0 * f.flickeringShare(&pane.flickerValid()));
    ImGui::TextWrapped(
        "Traces a reference per frame (slow). Sum of |dv - dv_ref| over the frames: black 0, "
        "purple, red, yellow >= %.0f; grey: no geometry.",
        double(kFlickerSaturation));
}

void timingTable(const Pane& pane) {
    if (!ImGui::BeginTable("passes", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp))
        return;
    for (const shadow::PassStat& p : pane.passes()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(p.name.c_str());
        ImGui::TableNextColumn();
        ImGui::Text(p.technique ? "%.2f ms" : "(%.2f ms)", p.gpuMs);
    }
    ImGui::EndTable();
    double frameMs = 0.0;
    for (const shadow::PassStat& p : pane.passes()) frameMs += p.gpuMs;
    // Two lines: one ran past the panel's edge ("6.5 MiE").
    ImGui::Text("technique %.2f ms of a %.2f ms frame", pane.techniqueMs(), frameMs);
    ImGui::Text("memory %.1f MiB", double(pane.memoryBytes()) / 1048576.0);
    historyPlot(pane);
    if (ImGui::TreeNode("counters")) {
        for (const auto& [name, value] : pane.counters())
            ImGui::Text("%s %.6g", name.c_str(), value);
        ImGui::TreePop();
    }
}

// Pane i's tab; its parameter widgets are recorded as "pane<i>/<qualified name>". The
// parameters come before the timing, so that they fit the screen whatever the passes.
void paneTab(Pane& pane, size_t i, Interaction& ui) {
    {
        std::string technique = pane.technique();
        if (combo("technique", technique, techniqueNames())) pane.setTechnique(technique);
        std::vector<std::string> shows = {"lit", "visibility", "error", "flicker"};
        for (const std::string& d : pane.debugNames()) shows.push_back("debug:" + d);
        combo("show", pane.show, shows);
        if (!pane.error().empty()) ImGui::TextWrapped("error: %s", pane.error().c_str());
        if (pane.show == "flicker") flickerLegend(pane);
        if (pane.show == "error") {
            // The reference traces on worker threads: the interface keeps drawing meanwhile.
            if (pane.referenceRunning()) {
                ImGui::ProgressBar(pane.referenceProgress(), ImVec2(-1, 0),
                                   "tracing the reference");
            } else if (const auto& e = pane.referenceError()) {
                ImGui::Text("MAE %.5f, wrong %.3f %%", e->all.mae, 100.0 * e->all.wrongFraction);
                ImGui::Text("wrong: interior %.3f %%, edge %.3f %%",
                            100.0 * e->interior.wrongFraction, 100.0 * e->edge.wrongFraction);
                ImGui::TextUnformatted("red: too bright, blue: too dark");
            }
        }
        if (pane.technique() != shadow::kUnshadowed) {
            std::map<std::string, WidgetRect> rects;
            const std::vector<std::string> changed = drawParamPanel(pane.params(), &rects);
            for (const auto& [name, r] : rects)
                ui.widgetRects["pane" + std::to_string(i) + "/" + name] = r;
            if (!changed.empty()) pane.changed();
        }
        if (const std::string missing = pane.missingView(); !missing.empty())
            ImGui::TextWrapped("%s", missing.c_str());
        if (ImGui::CollapsingHeader("timing", ImGuiTreeNodeFlags_DefaultOpen)) timingTable(pane);
    }
}

// One tab per shown pane ("1 izb", "2 shadowmap", ...), recorded as "tab/pane<i>" for scripted
// clicks: with four panes the sections stacked would not fit the screen.
void paneTabs(ViewerState& s) {
    if (!ImGui::BeginTabBar("panes")) return;
    for (size_t i = 0; i < s.panes.shown(); ++i) {
        Pane& pane = *s.panes.all[i];
        char title[64];
        std::snprintf(title, sizeof title, "%zu %s###pane%zu", i + 1, pane.technique().c_str(), i);
        const bool open = ImGui::BeginTabItem(title);
        recordButton(s.ui, "tab/pane" + std::to_string(i));
        if (!open) continue;
        ImGui::PushID(int(i));
        paneTab(pane, i, s.ui);
        ImGui::PopID();
        ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
}

// The project's scene files, for the picker (empty when the source tree is not there).
std::vector<std::string> sceneFiles() {
    std::vector<std::string> out = {"default"};
    const std::filesystem::path dir = SHADOWLAB_ASSET_DIR;
    std::error_code ec;
    if (dir.empty() || !std::filesystem::is_directory(dir, ec)) return out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec))
        if (e.path().extension() == ".json") out.push_back(e.path().string());
    std::sort(out.begin() + 1, out.end());
    return out;
}

void sceneSection(ViewerState& s) {
    if (!ImGui::CollapsingHeader("scene")) return;
    static const std::vector<std::string> files = sceneFiles();
    std::string picked;
    if (combo("scene file", picked, files))
        std::snprintf(s.ui.scenePath, sizeof s.ui.scenePath, "%s", picked.c_str());
    ImGui::InputText("path", s.ui.scenePath, sizeof s.ui.scenePath);
    if (ImGui::Button("load")) {
        try {
            switchScene(s, s.ui.scenePath);
            s.ui.status = "loaded " + std::string(s.ui.scenePath);
        } catch (const std::exception& e) {
            s.ui.status = e.what();
        }
    }
}

// The layout menu. New panes start as the first pane's technique, at its defaults.
void layoutSection(ViewerState& s) {
    const char* layouts[] = {"one pane", "two panes", "2x2 grid"};
    int layout = int(s.panes.layout);
    if (!ImGui::Combo("layout", &layout, layouts, 3)) return;
    s.panes.layout = Layout(layout);
    while (s.panes.all.size() < paneCount(s.panes.layout))
        makePanes(s.panes, s.scene, {PaneConfig{s.panes.all.front()->technique()}});
    s.panes.invalidate();
}

// The camera mode, the light (the scene's, with spot controls, or the sun) and the animation.
void viewSection(ViewerState& s) {
    Navigation& nav = s.nav;
    bool fly = nav.fly;
    if (ImGui::Checkbox("fly (WASD, Q/E, drag to look)", &fly)) setFly(s, fly);
    bool light = false;
    light |= ImGui::Checkbox("scene light", &nav.lightFromScene);
    if (nav.lightFromScene && nav.sceneLight.type == view::LightType::Spot) {
        float cone = glm::degrees(nav.sceneLight.coneAngle);
        if (ImGui::SliderFloat("cone", &cone, 0.25f, 85.0f, "%.2f deg half-angle")) {
            nav.sceneLight.coneAngle = glm::radians(cone);
            light = true;
        }
        glm::vec3 pos(nav.sceneLight.position);
        if (ImGui::DragFloat3("spot position", &pos.x, 0.05f)) {
            nav.sceneLight.position = glm::dvec3(pos);
            light = true;
        }
    }
    if (s.scene.setup->scene.animation) {
        bool playing = nav.playing;
        if (ImGui::Checkbox("play animation", &playing)) {
            setPlaying(s, playing);
            light = true;
        }
        ImGui::SameLine();
        ImGui::Text("t = %.1f s", nav.animationTime);
    }
    if (!nav.lightFromScene) {
        light |= ImGui::SliderFloat("azimuth", &nav.sunAzimuthDeg, -180.0f, 180.0f, "%.1f deg");
        light |= ImGui::SliderFloat("elevation", &nav.sunElevationDeg, 0.5f, 90.0f, "%.1f deg");
    }
    if (light) s.panes.invalidate();
}

// "save layout", "screenshot", "export EXR" and the status line their outcome goes to.
void buttonRow(const ViewerState& s, Interaction& ui) {
    ImGui::Checkbox("overlays (labels, colour bars)", &ui.overlays);
    if (ImGui::Button("save layout")) {
        try {
            writeViewerConfig(ui.configPath, currentConfig(s));
            ui.status = "saved " + ui.configPath.string();
        } catch (const std::exception& e) {
            ui.status = e.what();
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("screenshot")) ui.screenshotRequest = ui.exportDir / "viewer_screenshot.png";
    recordButton(ui, "button/screenshot");
    ImGui::SameLine();
    const bool exportClicked = ImGui::Button("export EXR");
    recordButton(ui, "button/export");
    if (exportClicked) {
        try {
            exportVisibility(s.panes, ui.exportDir);
            ui.status = "wrote pane*_visibility.exr to " + ui.exportDir.string();
        } catch (const std::exception& e) {
            ui.status = e.what();
        }
    }
    if (!ui.status.empty()) ImGui::TextWrapped("%s", ui.status.c_str());
}

// The split line: grabbed by a press on it, it follows the pointer while the button is held.
// Returns whether it is being dragged.
bool dragSplit(PaneSet& panes, Interaction& ui, int width) {
    const ImGuiIO& io = ImGui::GetIO();
    const float lineX = float(splitX(panes.split, width));
    if (panes.layout == Layout::Two && ImGui::IsMouseClicked(0) && !io.WantCaptureMouse &&
        std::fabs(io.MousePos.x - lineX) <= float(kSplitGrab))
        ui.draggingSplit = true;
    if (!ImGui::IsMouseDown(0)) ui.draggingSplit = false;
    if (!ui.draggingSplit) return false;
    panes.split = std::clamp(io.MousePos.x / float(std::max(1, width - kPanelWidth)), 0.05f, 0.95f);
    ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    return true;
}

// Drags and the wheel over the panes; returns whether the camera moved.
bool mouseCamera(Navigation& nav) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool delta = io.MouseDelta.x != 0 || io.MouseDelta.y != 0;
    bool moved = false;
    // Not on the press frame: its delta is how far the cursor moved before the press.
    if (ImGui::IsMouseDragging(0, 0.0f) && !ImGui::IsMouseClicked(0) && delta) {
        if (nav.fly)
            nav.flyCam.look(io.MouseDelta.x, io.MouseDelta.y);
        else
            nav.orbit.rotate(io.MouseDelta.x, io.MouseDelta.y);
        moved = true;
    }
    if (!nav.fly && ImGui::IsMouseDragging(1, 0.0f) && !ImGui::IsMouseClicked(1) && delta) {
        nav.orbit.pan(io.MouseDelta.x, io.MouseDelta.y);
        moved = true;
    }
    if (!nav.fly && io.MouseWheel != 0.0f) {
        nav.orbit.zoom(io.MouseWheel);
        moved = true;
    }
    return moved;
}

// WASD and Q/E fly; W/S zoom and A/D orbit. Returns whether the camera moved.
bool keyCamera(Navigation& nav) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard) return false;
    bool moved = false;
    if (nav.fly) {
        view::FlyInput in;
        in.forward = float(ImGui::IsKeyDown(GLFW_KEY_W)) - float(ImGui::IsKeyDown(GLFW_KEY_S));
        in.right = float(ImGui::IsKeyDown(GLFW_KEY_D)) - float(ImGui::IsKeyDown(GLFW_KEY_A));
        in.up = float(ImGui::IsKeyDown(GLFW_KEY_E)) - float(ImGui::IsKeyDown(GLFW_KEY_Q));
        in.speedScale = io.KeyShift ? 4.0f : 1.0f;
        if (in.forward != 0 || in.right != 0 || in.up != 0) {
            nav.flyCam.move(in, io.DeltaTime);
            moved = true;
        }
        return moved;
    }
    const float step = 60.0f * io.DeltaTime;  // pixels of drag per frame, as if dragged
    if (ImGui::IsKeyDown(GLFW_KEY_W)) nav.orbit.zoom(2.0f * io.DeltaTime), moved = true;
    if (ImGui::IsKeyDown(GLFW_KEY_S)) nav.orbit.zoom(-2.0f * io.DeltaTime), moved = true;
    if (ImGui::IsKeyDown(GLFW_KEY_A)) nav.orbit.rotate(-step, 0), moved = true;
    if (ImGui::IsKeyDown(GLFW_KEY_D)) nav.orbit.rotate(step, 0), moved = true;
    return moved;
}

// The arrow keys turn the sun (the panel's azimuth and elevation); returns whether it turned.
bool sunKeys(Navigation& nav) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard) return false;
    const float degrees = 45.0f * io.DeltaTime;
    const float az =
        float(ImGui::IsKeyDown(GLFW_KEY_RIGHT)) - float(ImGui::IsKeyDown(GLFW_KEY_LEFT));
    const float el = float(ImGui::IsKeyDown(GLFW_KEY_UP)) - float(ImGui::IsKeyDown(GLFW_KEY_DOWN));
    if (az == 0 && el == 0) return false;
    nav.lightFromScene = false;
    nav.sunAzimuthDeg = std::remainder(nav.sunAzimuthDeg + az * degrees, 360.0f);
    nav.sunElevationDeg = std::clamp(nav.sunElevationDeg + el * degrees, 0.5f, 90.0f);
    return true;
}

}  // namespace

void handleInput(ViewerState& s, int width) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool inPanes = io.MousePos.x < float(width - kPanelWidth);
    bool moved = false;
    if (!dragSplit(s.panes, s.ui, width) && !io.WantCaptureMouse && inPanes)
        moved = mouseCamera(s.nav);
    moved |= keyCamera(s.nav);
    if (sunKeys(s.nav)) s.panes.invalidate();
    const bool wasDragging = s.ui.dragging;
    s.ui.dragging = moved && (ImGui::IsMouseDown(0) || ImGui::IsMouseDown(1));
    // Moving, or a drag that just ended (the panes refine to full size).
    if (moved || wasDragging != s.ui.dragging) s.panes.invalidate();
}

void drawPanel(ViewerState& s, int width, int height) {
    ImGui::SetNextWindowPos(ImVec2(float(width - kPanelWidth), 0));
    ImGui::SetNextWindowSize(ImVec2(float(kPanelWidth), float(height)));
    ImGui::Begin("shadowlab", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    const scene::Scene& scene = s.scene.setup->scene;
    ImGui::Text("%s, %zu triangles", scene.name.c_str(), scene.triangleCount());
    layoutSection(s);
    viewSection(s);
    buttonRow(s, s.ui);
    sceneSection(s);
    paneTabs(s);
    ImGui::End();
}

}  // namespace shadowlab::viewer
