#include "apps/viewer/pane.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/glm.hpp>

#include "apps/compare/run_images.h"
#include "framework/metrics/data_picture.h"
#include "framework/shadow/registry.h"

namespace shadowlab::viewer {

namespace {
constexpr size_t kHistory = 120;  // frames in the timing graph

}  // namespace

glm::vec3 heatColour(float v) {
    static const glm::vec3 kStops[] = {{0.0f, 0.0f, 0.0f},
                                       {0.23f, 0.05f, 0.45f},
                                       {0.85f, 0.2f, 0.3f},
                                       {0.99f, 0.65f, 0.1f},
                                       {1.0f, 1.0f, 0.75f}};
    const float x = std::clamp(v, 0.0f, 1.0f) * 4.0f;
    const int i = std::min(3, int(x));
    return glm::mix(kStops[i], kStops[i + 1], x - float(i));
}

namespace {

// src's first channel times `scale` through heatColour() into out (RGB, src's size); pixels outside
// `mask` (when given) keep out's background. A non-finite value shows as the top.
void paintHeat(metrics::ImageF& out, const metrics::ImageF& src, float scale,
               const metrics::PixelMask* mask) {
    for (size_t i = 0; i < out.pixelCount(); ++i) {
        if (mask && (i >= mask->size() || !(*mask)[i])) continue;
        const float v = src.data[i * src.channels] * scale;
        const glm::vec3 rgb = heatColour(std::isfinite(v) ? v : 1.0f);
        for (uint32_t c = 0; c < 3; ++c) out.data[i * 3 + c] = rgb[c];
    }
}

// src's channels (the first repeated when fewer than 3) clamped to 0..1 into out (RGB).
void paintDirect(metrics::ImageF& out, const metrics::ImageF& src) {
    for (size_t i = 0; i < out.pixelCount(); ++i) {
        for (uint32_t c = 0; c < 3; ++c) {
            const float v = src.data[i * src.channels + std::min(c, src.channels - 1)];
            out.data[i * 3 + c] = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 1.0f;
        }
    }
}
}  // namespace

Pane::Pane(gpu::Device& device, const render::GpuScene& gpuScene, const scene::Scene& scene,
           const std::string& technique)
    : m_device(device), m_gpuScene(gpuScene), m_scene(scene) {
    setTechnique(technique);
}

void Pane::setTechnique(const std::string& technique) {
    m_params = technique == shadow::kUnshadowed ? shadow::ParamSet{}
                                                : shadow::Registry::instance().defaults(technique);
    m_technique = technique;
    m_history.clear();
    changed();
}

void Pane::changed() {
    m_dirty = true;
    m_recreate = true;
    m_flicker.restart();
}

PaneRecord Pane::takeRecord() {
    PaneRecord r{std::move(m_history), std::move(m_flicker)};
    m_history.clear();
    m_flicker.restart();
    return r;
}

void Pane::restoreRecord(PaneRecord record) {
    m_history = std::move(record.history);
    m_flicker = std::move(record.flicker);
}

double Pane::techniqueMs() const {
    double ms = 0.0;
    for (const shadow::PassStat& p : m_last.passes)
        if (p.technique) ms += p.gpuMs;
    return ms;
}

std::vector<std::string> Pane::debugNames() const {
    std::vector<std::string> names;
    for (const auto& [name, image] : m_last.debugImages) names.push_back(name);
    return names;
}

const metrics::ImageF* Pane::reference() const {
    const bool fits = m_refVisibility.width == m_last.visibility.width &&
                      m_refVisibility.height == m_last.visibility.height;
    return m_refError && fits && !m_refVisibility.empty() ? &m_refVisibility : nullptr;
}

std::string Pane::missingView() const {
    if (show.rfind("debug:", 0) != 0 || !m_error.empty() || m_last.visibility.empty()) return "";
    const std::string name = show.substr(6);
    for (const auto& [produced, image] : m_last.debugImages) {
        if (produced != name) continue;
        if (image.width == m_width && image.height == m_height) return "";
        return name + " is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
               " (light-space texels), not per pixel: not shown";
    }
    const shadow::TechniqueInfo* info = shadow::Registry::instance().find(m_technique);
    static const std::vector<shadow::OutputDecl> kNone;
    for (const shadow::OutputDecl& d : info ? info->outputs : kNone) {
        if (d.kind != shadow::OutputDecl::Kind::DebugImage || !d.matches(name)) continue;
        std::string needs;
        for (const std::string& w : d.when) needs += (needs.empty() ? "" : " and ") + w;
        return name + (needs.empty() ? " is not drawn in this configuration" : " needs " + needs);
    }
    return m_technique + " has no debug image '" + name + "'";
}

bool Pane::render(const render::FrameView& view, bool interactive) {
    // The flicker view needs a first frame: on a still view it would wait for the next change.
    if (show == "flicker" && m_flicker.frames() == 0 && m_error.empty()) m_dirty = true;
    const bool rendered = renderFrame(view);
    if (rendered) updateFlicker(view);
    updateReference(view, interactive);
    return rendered;
}

shadow::ShadowTechnique& Pane::judge(int spp) {
    if (!m_judge || m_judgeSpp != spp) {
        const shadow::Registry& registry = shadow::Registry::instance();
        shadow::ParamSet p = registry.defaults(shadow::kJudgeTechnique);
        const std::string prefix = std::string(shadow::kJudgeTechnique) + ".";
        p.assign(prefix + "mode=same-samples");
        p.assign(prefix + "spp=" + std::to_string(spp));
        // A trace per frame of a moving view: cached, they would fill the disk cache with
        // frames nobody asks for again.
        p.assign(prefix + "cache=false");
        m_judge = registry.get(shadow::kJudgeTechnique).create(m_device, p);
        m_judgeSpp = spp;
    }
    return *m_judge;
}

void Pane::updateFlicker(const render::FrameView& view) {
    if (show != "flicker" || !m_error.empty() || m_last.visibility.empty()) {
        m_flicker.restart();  // a frame not judged: the window's frames would not be consecutive
        return;
    }
    try {
        shadow::FrameOutputs out;
        out.visibility = out.gbuffer = true;
        const shadow::FrameResult ref =
            m_runner->run(view, &judge(m_instance ? m_instance->samplesPerPixel() : 1), out);
        // The G-buffer's view depth (channel 3) is 0 where nothing was drawn.
        m_flickerValid.assign(ref.gbuffer.pixelCount(), 0);
        for (size_t i = 0; i < m_flickerValid.size(); ++i)
            m_flickerValid[i] = ref.gbuffer.data[i * ref.gbuffer.channels + 3] > 0.0f;
        m_flicker.add(m_last.visibility, ref.visibility);
    } catch (const std::exception& e) {
        m_error = std::string("flicker reference: ") + e.what();
        m_flicker.restart();
    }
    rebuildImage();
}

ReferenceKey referenceKeyOf(const render::FrameView& view, int spp) {
    return {view.camera, view.light, view.width, view.height, spp};
}

void Pane::updateReference(const render::FrameView& view, bool interactive) {
    if (auto traced = m_reference.take()) {
        m_refVisibility = std::move(*traced);
        m_refKey = m_jobKey;
        m_refError.reset();
        if (!m_last.visibility.empty() && m_last.visibility.width == m_refVisibility.width &&
            m_last.visibility.height == m_refVisibility.height)
            m_refError = metrics::compareVisibility(m_last.visibility, m_refVisibility, &m_valid);
        rebuildImage();
    }
    if (show != "error" || m_last.visibility.empty()) return;
    const int spp = m_instance ? m_instance->samplesPerPixel() : 1;
    const ReferenceKey key = referenceKeyOf(view, spp);
    if (key == m_refKey) return;
    if (interactive) {  // the view is moving: a trace now would be stale before it ended
        m_reference.cancel();
        m_jobKey.reset();
        return;
    }
    if (m_reference.running() && key == m_jobKey) return;
    const shadow::HostGBuffer gb = m_runner->readHostGBuffer(view);
    m_valid.assign(gb.position.pixelCount(), 0);
    for (size_t i = 0; i < m_valid.size(); ++i) m_valid[i] = gb.position.data[i * 4 + 3] > 0.0f;
    m_jobKey = key;
    m_reference.start(m_scene, gb, view, spp);
}

bool Pane::renderFrame(const render::FrameView& view) {
    if (view.width != m_width || view.height != m_height || !m_runner) {
        m_runner =
            std::make_unique<shadow::FrameRunner>(m_device, m_gpuScene, view.width, view.height);
        m_width = view.width;
        m_height = view.height;
        m_dirty = true;
    }
    if (!m_dirty) {
        if (m_shown != show) rebuildImage();
        return false;
    }
    try {
        if (m_recreate) {
            m_instance.reset();
            if (m_technique != shadow::kUnshadowed) {
                shadow::Registry::instance().check(m_params);  // refused before any GPU work
                m_instance =
                    shadow::Registry::instance().get(m_technique).create(m_device, m_params);
            }
        }
        shadow::FrameOutputs out;
        // The G-buffer too: its empty pixels keep the background in the heat maps, so that a
        // value of 0 (cascade 0, an empty list) is not the background's colour.
        out.lit = out.visibility = out.debug = out.gbuffer = true;
        m_last = m_runner->run(view, m_instance.get(), out);
        m_error.clear();
        m_history.push_back(float(techniqueMs()));
        if (m_history.size() > kHistory) m_history.pop_front();
    } catch (const std::exception& e) {
        m_error = e.what();
        m_last = {};
        m_instance.reset();  // a failed frame may leave the technique half-set-up: start over
        m_dirty = false;
        m_recreate = true;
        rebuildImage();
        return true;
    }
    m_dirty = m_recreate = false;
    rebuildImage();
    return true;
}

void Pane::rebuildImage() {
    m_shown = show;
    ++m_imageVersion;
    m_image = metrics::ImageF(m_width, m_height, 3, 0.15f);
    const auto fits = [&](const metrics::ImageF& im) {
        return !im.empty() && im.width == m_width && im.height == m_height;
    };
    if (show == "flicker") {
        // A fixed scale: the same colour is the same flicker in every pane and every frame.
        if (fits(m_flicker.map()))
            paintHeat(m_image, m_flicker.map(), 1.0f / kFlickerSaturation, &m_flickerValid);
        return;
    }
    if (show == "error" && m_refError && fits(m_refVisibility)) {
        m_image = compare::signedErrorImage(m_last.visibility, m_refVisibility, m_valid);
        return;
    }
    const metrics::ImageF* src = nullptr;
    if (show == "lit") {
        src = &m_last.lit;
    } else if (show == "visibility" || show == "error") {
        src = &m_last.visibility;  // the error view until the reference of this frame is known
    } else if (show.rfind("debug:", 0) == 0) {
        for (const auto& [name, image] : m_last.debugImages)
            if (name == show.substr(6)) src = &image;
        m_heatTop = 0.0f;  // no heat map shown (colourBarOf)
        if (!src || !fits(*src)) return;
        // Scaled to the image's maximum: list lengths and densities have no fixed top.
        float top = 0.0f;
        for (float v : src->data)
            if (std::isfinite(v)) top = std::max(top, v);
        m_heatTop = top > 0.0f ? top : 1.0f;
        const metrics::PixelMask covered =
            fits(m_last.gbuffer) ? metrics::coveredPixels(m_last.gbuffer) : metrics::PixelMask{};
        paintHeat(m_image, *src, 1.0f / m_heatTop, covered.empty() ? nullptr : &covered);
        return;
    }
    if (src && fits(*src)) paintDirect(m_image, *src);
}

}  // namespace shadowlab::viewer
