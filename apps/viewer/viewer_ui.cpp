#include "apps/viewer/viewer_ui.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "apps/viewer/param_panel.h"
#include "framework/metrics/image_io.h"
#include "framework/scene/animation.h"
#include "framework/shadow/registry.h"

#ifndef SHADOWLAB_ASSET_DIR
#define SHADOWLAB_ASSET_DIR ""
#endif

namespace shadowlab::viewer {

namespace {

void invalidateAll(ViewerState& s) {
    for (auto& p : s.panes) p->invalidate();
}

std::vector<std::string> techniqueNames() {
    std::vector<std::string> names = {"none"};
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
void recordButton(ViewerState& s, const std::string& name) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    s.widgetRects[name] = {a.x, a.y, b.x, b.y};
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
    ImGui::Text("technique %.2f ms of a %.2f ms frame, %.1f MiB", pane.techniqueMs(), frameMs,
                double(pane.memoryBytes()) / 1048576.0);
    std::vector<float> h(pane.history().begin(), pane.history().end());
    if (!h.empty())
        ImGui::PlotLines("##history", h.data(), int(h.size()), 0, "GPU ms per render", 0.0f,
                         FLT_MAX, ImVec2(-1, 40));
    if (ImGui::TreeNode("counters")) {
        for (const auto& [name, value] : pane.counters())
            ImGui::Text("%s %.6g", name.c_str(), value);
        ImGui::TreePop();
    }
}

void paneSection(ViewerState& s, size_t i) {
    Pane& pane = *s.panes[i];
    ImGui::PushID(int(i));
    char title[64];
    std::snprintf(title, sizeof title, "pane %zu: %s", i + 1, pane.technique().c_str());
    if (ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen)) {
        std::string technique = pane.technique();
        if (combo("technique", technique, techniqueNames())) pane.setTechnique(technique);
        std::vector<std::string> shows = {"lit", "visibility", "error"};
        for (const std::string& d : pane.debugNames()) shows.push_back("debug:" + d);
        combo("show", pane.show, shows);
        if (!pane.error().empty()) ImGui::TextWrapped("error: %s", pane.error().c_str());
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
        if (pane.technique() != "none") {
            std::map<std::string, WidgetRect> rects;
            const std::vector<std::string> changed = drawParamPanel(pane.params(), &rects);
            for (const auto& [name, r] : rects)
                s.widgetRects["pane" + std::to_string(i) + "/" + name] = r;
            if (!changed.empty()) pane.changed();
        }
        timingTable(pane);
    }
    ImGui::PopID();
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
        std::snprintf(s.scenePath, sizeof s.scenePath, "%s", picked.c_str());
    ImGui::InputText("path", s.scenePath, sizeof s.scenePath);
    if (ImGui::Button("load")) {
        try {
            switchScene(s, s.scenePath);
            s.status = "loaded " + std::string(s.scenePath);
        } catch (const std::exception& e) {
            s.status = e.what();
        }
    }
}

}  // namespace

void switchScene(ViewerState& s, const std::string& path) {
    auto setup = std::make_unique<app::SceneSetup>(app::loadSceneSetup(
        path, float(std::max(1u, s.config.width)) / float(std::max(1u, s.config.height))));
    // Panes first (their runners and reference jobs use the scene), then the scene itself.
    std::vector<PaneConfig> panes = currentConfig(s).panes;
    s.panes.clear();
    s.gpuScene = std::make_unique<render::GpuScene>(*s.device, setup->scene);
    s.setup = std::move(setup);
    s.config.scene = path;
    s.config.camera.reset();
    s.lens = s.setup->camera;
    s.orbit = orbitFor(s.lens, s.setup->scene);
    s.light = s.setup->light;
    s.fly = false;
    s.animationTime = 0.0;
    s.baseScene =
        hasMovingObject(s.setup->scene) ? std::make_unique<scene::Scene>(s.setup->scene) : nullptr;
    makePanes(s, panes);
}

void makePanes(ViewerState& s, const std::vector<PaneConfig>& panes) {
    for (const PaneConfig& pc : panes) {
        s.panes.push_back(
            std::make_unique<Pane>(*s.device, *s.gpuScene, s.setup->scene, pc.technique));
        for (const auto& [name, value] : pc.sets) s.panes.back()->params().set(name, value);
        s.panes.back()->show = pc.show;
    }
}

bool hasMovingObject(const scene::Scene& scene) {
    return scene.animation && scene.animation->movingMesh >= 0;
}

void exportVisibility(const ViewerState& s, const std::filesystem::path& dir) {
    for (size_t i = 0; i < s.panes.size(); ++i) {
        const metrics::ImageF& v = s.panes[i]->visibility();
        if (v.empty()) continue;
        metrics::writeExr(dir / ("pane" + std::to_string(i + 1) + "_visibility.exr"), v,
                          {"visibility"});
    }
}

view::OrbitController orbitFor(const view::Camera& camera, const scene::Scene& scene) {
    const scene::Bounds b = scene.bounds();
    const glm::dvec3 centre = glm::dvec3(b.min + b.max) * 0.5 + scene.origin;
    const glm::dvec3 offset = camera.position - centre;
    const double distance = std::max(1e-3, glm::length(offset));
    const glm::dvec3 dir = -offset / distance;  // from the camera to the centre
    const float yaw = float(std::atan2(dir.x, -dir.z));
    const float pitch = float(std::asin(std::clamp(dir.y, -1.0, 1.0)));
    view::OrbitController orbit(centre, distance, yaw, pitch);
    orbit.maxDistance = std::max(orbit.maxDistance, distance * 100.0);
    return orbit;
}

void handleInput(ViewerState& s, int width) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool inPanes = io.MousePos.x < float(width - kPanelWidth);
    const float lastX = float(splitX(s.config.split, width));
    bool moved = false;
    if (s.config.layout == Layout::Two && ImGui::IsMouseClicked(0) && !io.WantCaptureMouse &&
        std::fabs(io.MousePos.x - lastX) <= float(kSplitGrab))
        s.draggingSplit = true;
    if (!ImGui::IsMouseDown(0)) s.draggingSplit = false;
    if (s.draggingSplit) {
        s.config.split =
            std::clamp(io.MousePos.x / float(std::max(1, width - kPanelWidth)), 0.05f, 0.95f);
        ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    } else if (!io.WantCaptureMouse && inPanes) {
        // Not on the press frame: its delta is how far the cursor moved before the press.
        if (ImGui::IsMouseDragging(0, 0.0f) && !ImGui::IsMouseClicked(0) &&
            (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
            if (s.fly)
                s.flyCam.look(io.MouseDelta.x, io.MouseDelta.y);
            else
                s.orbit.rotate(io.MouseDelta.x, io.MouseDelta.y);
            moved = true;
        }
        if (!s.fly && ImGui::IsMouseDragging(1, 0.0f) && !ImGui::IsMouseClicked(1) &&
            (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
            s.orbit.pan(io.MouseDelta.x, io.MouseDelta.y);
            moved = true;
        }
        if (!s.fly && io.MouseWheel != 0.0f) {
            s.orbit.zoom(io.MouseWheel);
            moved = true;
        }
    }
    if (s.fly && !io.WantCaptureKeyboard) {
        view::FlyInput in;
        in.forward = float(ImGui::IsKeyDown(GLFW_KEY_W)) - float(ImGui::IsKeyDown(GLFW_KEY_S));
        in.right = float(ImGui::IsKeyDown(GLFW_KEY_D)) - float(ImGui::IsKeyDown(GLFW_KEY_A));
        in.up = float(ImGui::IsKeyDown(GLFW_KEY_E)) - float(ImGui::IsKeyDown(GLFW_KEY_Q));
        in.speedScale = io.KeyShift ? 4.0f : 1.0f;
        if (in.forward != 0 || in.right != 0 || in.up != 0) {
            s.flyCam.move(in, io.DeltaTime);
            moved = true;
        }
    }
    if (!io.WantCaptureKeyboard) {
        // Arrow keys turn the sun (the panel's azimuth and elevation).
        const float degrees = 45.0f * io.DeltaTime;
        const float az =
            float(ImGui::IsKeyDown(GLFW_KEY_RIGHT)) - float(ImGui::IsKeyDown(GLFW_KEY_LEFT));
        const float el =
            float(ImGui::IsKeyDown(GLFW_KEY_UP)) - float(ImGui::IsKeyDown(GLFW_KEY_DOWN));
        if (az != 0 || el != 0) {
            s.config.lightFromScene = false;
            s.config.lightAzimuthDeg =
                std::remainder(s.config.lightAzimuthDeg + az * degrees, 360.0f);
            s.config.lightElevationDeg =
                std::clamp(s.config.lightElevationDeg + el * degrees, 0.5f, 90.0f);
            invalidateAll(s);
        }
    }
    if (!s.fly && !io.WantCaptureKeyboard) {
        const float step = 60.0f * io.DeltaTime;  // pixels of drag per frame, as if dragged
        if (ImGui::IsKeyDown(GLFW_KEY_W)) s.orbit.zoom(2.0f * io.DeltaTime), moved = true;
        if (ImGui::IsKeyDown(GLFW_KEY_S)) s.orbit.zoom(-2.0f * io.DeltaTime), moved = true;
        if (ImGui::IsKeyDown(GLFW_KEY_A)) s.orbit.rotate(-step, 0), moved = true;
        if (ImGui::IsKeyDown(GLFW_KEY_D)) s.orbit.rotate(step, 0), moved = true;
    }
    const bool wasDragging = s.dragging;
    s.dragging = moved && (ImGui::IsMouseDown(0) || ImGui::IsMouseDown(1));
    // Moving, or a drag that just ended (the panes refine to full size).
    if (moved || wasDragging != s.dragging) invalidateAll(s);
}

void drawPanel(ViewerState& s, int width, int height) {
    ImGui::SetNextWindowPos(ImVec2(float(width - kPanelWidth), 0));
    ImGui::SetNextWindowSize(ImVec2(float(kPanelWidth), float(height)));
    ImGui::Begin("shadowlab", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::Text("%s, %zu triangles", s.setup->scene.name.c_str(), s.setup->scene.triangleCount());
    const char* layouts[] = {"one pane", "two panes", "2x2 grid"};
    int layout = int(s.config.layout);
    if (ImGui::Combo("layout", &layout, layouts, 3)) {
        s.config.layout = Layout(layout);
        // New panes start as the first pane's technique, at its defaults.
        while (s.panes.size() < paneCount(s.config.layout))
            s.panes.push_back(std::make_unique<Pane>(*s.device, *s.gpuScene, s.setup->scene,
                                                     s.panes.front()->technique()));
        invalidateAll(s);
    }
    bool fly = s.fly;
    if (ImGui::Checkbox("fly (WASD, Q/E, drag to look)", &fly)) setFly(s, fly);
    bool light = false;
    light |= ImGui::Checkbox("scene light", &s.config.lightFromScene);
    if (s.config.lightFromScene && s.light.type == view::LightType::Spot) {
        float cone = glm::degrees(s.light.coneAngle);
        if (ImGui::SliderFloat("cone", &cone, 0.25f, 85.0f, "%.2f deg half-angle")) {
            s.light.coneAngle = glm::radians(cone);
            light = true;
        }
        glm::vec3 pos(s.light.position);
        if (ImGui::DragFloat3("spot position", &pos.x, 0.05f)) {
            s.light.position = glm::dvec3(pos);
            light = true;
        }
    }
    if (s.setup->scene.animation) {
        bool playing = s.playing;
        if (ImGui::Checkbox("play animation", &playing)) {
            setPlaying(s, playing);
            light = true;
        }
        ImGui::SameLine();
        ImGui::Text("t = %.1f s", s.animationTime);
    }
    if (!s.config.lightFromScene) {
        light |=
            ImGui::SliderFloat("azimuth", &s.config.lightAzimuthDeg, -180.0f, 180.0f, "%.1f deg");
        light |=
            ImGui::SliderFloat("elevation", &s.config.lightElevationDeg, 0.5f, 90.0f, "%.1f deg");
    }
    if (light) invalidateAll(s);
    if (ImGui::Button("save layout")) {
        try {
            writeViewerConfig(s.configPath, currentConfig(s));
            s.status = "saved " + s.configPath.string();
        } catch (const std::exception& e) {
            s.status = e.what();
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("screenshot")) s.screenshotRequest = s.exportDir / "viewer_screenshot.png";
    recordButton(s, "button/screenshot");
    ImGui::SameLine();
    const bool exportClicked = ImGui::Button("export EXR");
    recordButton(s, "button/export");
    if (exportClicked) {
        try {
            exportVisibility(s, s.exportDir);
            s.status = "wrote pane*_visibility.exr to " + s.exportDir.string();
        } catch (const std::exception& e) {
            s.status = e.what();
        }
    }
    if (!s.status.empty()) ImGui::TextWrapped("%s", s.status.c_str());
    sceneSection(s);
    for (size_t i = 0; i < paneCount(s.config.layout) && i < s.panes.size(); ++i) paneSection(s, i);
    ImGui::End();
}

void drawPaneLabels(const ViewerState& s, const std::vector<Rect>& rects) {
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    for (size_t i = 0; i < rects.size() && i < s.panes.size(); ++i) {
        char text[128];
        std::snprintf(text, sizeof text, "%s (%s) %.1f ms", s.panes[i]->technique().c_str(),
                      s.panes[i]->show.c_str(), s.panes[i]->techniqueMs());
        // Clipped to its pane: a long label must not run into the next one.
        const Rect& r = rects[i];
        draw->PushClipRect(ImVec2(float(r.x), float(r.y)),
                           ImVec2(float(r.x + r.width), float(r.y + r.height)), true);
        draw->AddText(ImVec2(float(r.x + 6), float(r.y + 4)), IM_COL32(255, 255, 0, 255), text);
        draw->PopClipRect();
    }
}

view::Camera currentCamera(const ViewerState& s) {
    const auto& anim = s.setup->scene.animation;
    if (s.playing && anim && !anim->cameraPath.empty())
        return scene::cameraAt(*anim, s.animationTime);
    return s.fly ? s.flyCam.camera(s.lens) : s.orbit.camera(s.lens);
}

view::Light currentLight(const ViewerState& s) {
    view::Light l = s.light;
    if (!s.config.lightFromScene) {
        l = view::Light{};
        const float az = glm::radians(s.config.lightAzimuthDeg);
        const float el = glm::radians(s.config.lightElevationDeg);
        l.direction = glm::normalize(
            glm::vec3(std::cos(az) * std::cos(el), -std::sin(el), std::sin(az) * std::cos(el)));
    }
    const auto& anim = s.setup->scene.animation;
    return anim ? scene::lightAt(*anim, l, s.animationTime) : l;
}

void setFly(ViewerState& s, bool fly) {
    if (fly == s.fly) return;
    const view::Camera c = currentCamera(s);
    s.fly = fly;
    if (fly) {
        s.flyCam = view::FlyController(c.position, std::atan2(c.forward.x, -c.forward.z),
                                       std::asin(std::clamp(c.forward.y, -1.0f, 1.0f)));
        // A quarter of the scene per second, whatever its units.
        s.flyCam.moveSpeed =
            0.25 * std::max(1e-6, double(glm::length(s.setup->scene.bounds().extent())));
    } else {
        s.orbit = orbitFor(c, s.setup->scene);
    }
    invalidateAll(s);
}

void setPlaying(ViewerState& s, bool playing) {
    const auto& anim = s.setup->scene.animation;
    // Paused, the camera stays where the path took it (and can be moved from there).
    if (s.playing && !playing && anim && !anim->cameraPath.empty()) {
        s.orbit = orbitFor(scene::cameraAt(*anim, s.animationTime), s.setup->scene);
        s.fly = false;
    }
    s.playing = playing;
    invalidateAll(s);
}

void advance(ViewerState& s, float dt) {
    if (!s.playing || !s.setup->scene.animation || !(dt > 0.0f)) return;
    s.animationTime += double(dt);
    invalidateAll(s);
    if (!s.baseScene) return;
    // The moving object: a displaced copy of the scene, uploaded again. Its caster clusters,
    // bounds and BVH all follow, so every technique and the reference see the same geometry.
    const std::vector<PaneConfig> panes = currentConfig(s).panes;
    s.panes.clear();
    s.setup->scene = scene::animatedScene(*s.baseScene, s.animationTime);
    s.gpuScene = std::make_unique<render::GpuScene>(*s.device, s.setup->scene);
    makePanes(s, panes);
}

ViewerConfig currentConfig(const ViewerState& s) {
    ViewerConfig c = s.config;
    c.camera = currentCamera(s);
    c.panes.clear();
    for (size_t i = 0; i < paneCount(s.config.layout) && i < s.panes.size(); ++i) {
        PaneConfig p;
        p.technique = s.panes[i]->technique();
        p.show = s.panes[i]->show;
        if (p.technique != "none") {
            const shadow::ParamSet& params = s.panes[i]->params();
            for (const shadow::ParamDecl& d : params.decls())
                p.sets.emplace_back(p.technique + "." + d.name, d.valueText(params.value(d.name)));
        }
        c.panes.push_back(std::move(p));
    }
    return c;
}

}  // namespace shadowlab::viewer
