#include "apps/viewer/pane.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/glm.hpp>

#include "apps/compare/run_images.h"
#include "framework/shadow/registry.h"

namespace shadowlab::viewer {

namespace {
constexpr size_t kHistory = 120;  // frames in the timing graph

// Debug images (list lengths, texel density, cascade index) as a heat map: black at 0, then
// purple, red, orange to pale yellow at the image's maximum, so long lists stand out.
glm::vec3 heat(float v) {
    static const glm::vec3 kStops[] = {{0.0f, 0.0f, 0.0f},
                                       {0.23f, 0.05f, 0.45f},
                                       {0.85f, 0.2f, 0.3f},
                                       {0.99f, 0.65f, 0.1f},
                                       {1.0f, 1.0f, 0.75f}};
    const float x = std::clamp(v, 0.0f, 1.0f) * 4.0f;
    const int i = std::min(3, int(x));
    return glm::mix(kStops[i], kStops[i + 1], x - float(i));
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

bool Pane::render(const render::FrameView& view, bool interactive) {
    const bool rendered = renderFrame(view);
    updateReference(view, interactive);
    return rendered;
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
        out.lit = out.visibility = out.debug = true;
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
    const metrics::ImageF* src = nullptr;
    bool normalise = false;
    if (show == "lit") {
        src = &m_last.lit;
    } else if (show == "visibility") {
        src = &m_last.visibility;
    } else if (show == "error") {
        // The signed error once the reference of this frame is known; the visibility until.
        if (m_refError && m_refVisibility.width == m_width && m_refVisibility.height == m_height) {
            m_image = compare::signedErrorImage(m_last.visibility, m_refVisibility, m_valid);
            return;
        }
        src = &m_last.visibility;
    } else if (show.rfind("debug:", 0) == 0) {
        for (const auto& [name, image] : m_last.debugImages)
            if (name == show.substr(6)) src = &image;
        normalise = true;
    }
    if (!src || src->empty() || src->width != m_width || src->height != m_height) return;
    float scale = 1.0f;
    if (normalise) {
        float top = 0.0f;
        for (float v : src->data)
            if (std::isfinite(v)) top = std::max(top, v);
        scale = top > 0.0f ? 1.0f / top : 1.0f;
    }
    for (size_t i = 0; i < m_image.pixelCount(); ++i) {
        if (normalise) {
            const float v = src->data[i * src->channels] * scale;
            const glm::vec3 rgb = heat(std::isfinite(v) ? v : 1.0f);
            for (uint32_t c = 0; c < 3; ++c) m_image.data[i * 3 + c] = rgb[c];
            continue;
        }
        for (uint32_t c = 0; c < 3; ++c) {
            const float v = src->data[i * src->channels + std::min(c, src->channels - 1)] * scale;
            m_image.data[i * 3 + c] = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 1.0f;
        }
    }
}

}  // namespace shadowlab::viewer
