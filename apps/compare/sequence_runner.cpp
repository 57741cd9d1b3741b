#include "apps/compare/sequence_runner.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "framework/metrics/temporal.h"
#include "framework/scene/animation.h"
#include "framework/shadow/measure.h"
#include "framework/shadow/registry.h"

namespace shadowlab::compare {

namespace {

using nlohmann::json;

bool moves(const scene::Scene& s) {
    return s.animation && s.animation->movingMesh >= 0 && s.animation->movingMeshCount > 0;
}

json timeStats(const std::vector<double>& ms) {
    const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
    double var = 0.0;
    for (double x : ms) var += (x - mean) * (x - mean);
    const double sd = std::sqrt(var / double(ms.size()));
    return {
        {"median", shadow::percentile(ms, 50.0)}, {"p95", shadow::percentile(ms, 95.0)},
        {"p99", shadow::percentile(ms, 99.0)},    {"max", *std::max_element(ms.begin(), ms.end())},
        {"cv", mean > 0.0 ? sd / mean : 0.0},     {"per_frame", ms}};
}

}  // namespace

SequenceContext::SequenceContext(gpu::Device& device, const app::SceneSetup& setup,
                                 shadow::FrameRunner& stillRunner, const ViewSpec& spec)
    : m_device(device), m_stillRunner(stillRunner), m_spec(spec.sequence) {
    scene::Animation animation = setup.scene.animation.value_or(scene::Animation{});
    animation.lightRotationSpeed += float(m_spec.sunDegreesPerSecond * M_PI / 180.0);
    for (int i = 0; i < m_spec.frames; ++i) {
        const double t = double(i) / m_spec.fps;
        const view::Camera camera =
            animation.cameraPath.empty() ? setup.camera : scene::cameraAt(animation, t);
        const view::Light light = scene::lightAt(animation, setup.light, t);
        m_views.push_back(
            render::FrameView::make(camera, light, setup.scene.origin, spec.width, spec.height));
        if (moves(setup.scene)) {
            // The GPU scene and the host techniques keep referring to the scene: it lives here.
            m_hostScenes.push_back(
                std::make_unique<scene::Scene>(scene::animatedScene(setup.scene, t)));
            m_scenes.push_back(std::make_unique<render::GpuScene>(device, *m_hostScenes.back()));
            m_runners.push_back(std::make_unique<shadow::FrameRunner>(device, *m_scenes.back(),
                                                                      spec.width, spec.height));
        }
    }
}

shadow::FrameRunner& SequenceContext::runner(size_t frame) {
    return m_runners.empty() ? m_stillRunner : *m_runners[frame];
}

const std::vector<metrics::ImageF>& SequenceContext::same(int spp) {
    auto it = m_same.find(spp);
    if (it != m_same.end()) return it->second;
    shadow::ParamSet p = shadow::Registry::instance().defaults(shadow::kJudgeTechnique);
    p.assign("reference.mode=same-samples");
    p.assign("reference.spp=" + std::to_string(spp));
    auto reference = shadow::Registry::instance().get(shadow::kJudgeTechnique).create(m_device, p);
    std::vector<metrics::ImageF> frames;
    const bool first = m_valid.empty();
    for (size_t i = 0; i < m_views.size(); ++i) {
        shadow::FrameOutputs out;
        out.visibility = true;
        out.gbuffer = first;
        shadow::FrameResult r = runner(i).run(m_views[i], reference.get(), out);
        if (first) {
            // Background pixels (view depth 0) are trivially lit: left out, as in still views.
            metrics::PixelMask valid(r.visibility.pixelCount(), 0);
            for (size_t k = 0; k < valid.size(); ++k) valid[k] = r.gbuffer.data[k * 8 + 3] > 0.0f;
            m_valid.push_back(std::move(valid));
        }
        frames.push_back(std::move(r.visibility));
    }
    return m_same[spp] = std::move(frames);
}

json SequenceContext::measure(shadow::ShadowTechnique* technique, int spp, int warmup) {
    const std::vector<metrics::ImageF>& reference = same(spp);
    std::vector<double> ms, wrong;
    std::vector<metrics::ImageF> visibility;
    shadow::FrameOutputs out;
    out.visibility = true;
    for (size_t i = 0; i < m_views.size(); ++i) {
        shadow::Measurement m =
            shadow::measureFrames(runner(i), m_views[i], technique, i == 0 ? warmup : 0, 1, out);
        ms.push_back(m.techniqueMs);
        wrong.push_back(metrics::compareVisibility(m.last.visibility, reference[i], &m_valid[i])
                            .all.wrongFraction);
        visibility.push_back(std::move(m.last.visibility));
    }
    // Pixels with geometry in every frame: a pixel the background crosses is left out.
    metrics::PixelMask valid = m_valid.front();
    for (const metrics::PixelMask& v : m_valid)
        for (size_t k = 0; k < valid.size(); ++k) valid[k] &= v[k];
    const metrics::ExcessFlicker f = metrics::excessFlicker(visibility, reference, &valid);
    const size_t worst = size_t(std::max_element(wrong.begin(), wrong.end()) - wrong.begin());
    return {{"frames", m_spec.frames},
            {"fps", m_spec.fps},
            {"time_ms", timeStats(ms)},
            {"error_same",
             {{"mean_wrong_fraction",
               std::accumulate(wrong.begin(), wrong.end(), 0.0) / double(wrong.size())},
              {"worst_wrong_fraction", wrong[worst]},
              {"worst_frame", worst},
              {"per_frame", wrong}}},
            {"flicker",
             {{"excess", f.all},
              {"edge", f.edge},
              {"interior", f.interior},
              {"flickering", f.flickering}}}};
}

}  // namespace shadowlab::compare
