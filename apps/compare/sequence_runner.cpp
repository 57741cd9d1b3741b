#include "apps/compare/sequence_runner.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "apps/compare/run_images.h"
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

// {"mean_<what>", "worst_<what>", "worst_frame", "per_frame"} of one error per frame.
json worstOf(const std::vector<double>& perFrame, const std::string& what) {
    const size_t worst =
        size_t(std::max_element(perFrame.begin(), perFrame.end()) - perFrame.begin());
    return {{"mean_" + what,
             std::accumulate(perFrame.begin(), perFrame.end(), 0.0) / double(perFrame.size())},
            {"worst_" + what, perFrame[worst]},
            {"worst_frame", worst},
            {"per_frame", perFrame}};
}

// result["counters"]: the counters whose value changes between frames (what a frame's work
// depends on: list lengths, fragments, inserted samples), per frame; result["time_drivers"]:
// each one's correlation with the frame time.
void changingCounters(const std::vector<std::map<std::string, double>>& frames,
                      const std::vector<double>& ms, json& result) {
    std::map<std::string, std::vector<double>> series;
    for (const auto& [name, value] : frames.front()) {
        std::vector<double> values;
        for (const auto& frame : frames) {
            const auto it = frame.find(name);
            if (it == frame.end()) break;
            values.push_back(it->second);
        }
        const bool changes = values.size() == frames.size() &&
                             std::any_of(values.begin(), values.end(),
                                         [&](double v) { return v != values.front(); });
        if (changes) series.emplace(name, std::move(values));
    }
    json counters = json::object(), drivers = json::object();
    for (const auto& [name, values] : series) {
        drivers[name] = correlation(values, ms);
        counters[name] = values;
    }
    result["counters"] = counters;
    result["time_drivers"] = drivers;
}

}  // namespace

double correlation(const std::vector<double>& x, const std::vector<double>& y) {
    const size_t n = std::min(x.size(), y.size());
    if (n < 2) return 0.0;
    const double mx = std::accumulate(x.begin(), x.begin() + long(n), 0.0) / double(n);
    const double my = std::accumulate(y.begin(), y.begin() + long(n), 0.0) / double(n);
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (size_t i = 0; i < n; ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    return sxx > 0.0 && syy > 0.0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

SequenceContext::SequenceContext(gpu::Device& device, const app::SceneSetup& setup,
                                 shadow::FrameRunner& stillRunner, const ViewSpec& spec,
                                 int truthRays)
    : m_device(device), m_stillRunner(stillRunner), m_spec(spec.sequence), m_truthRays(truthRays) {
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
        }
    }
    if (!m_scenes.empty())
        m_movingRunner = std::make_unique<shadow::FrameRunner>(device, *m_scenes.front(),
                                                               spec.width, spec.height);
}

shadow::FrameRunner& SequenceContext::runner(size_t frame) {
    if (!m_movingRunner) return m_stillRunner;
    m_movingRunner->setScene(*m_scenes[frame]);
    return *m_movingRunner;
}

const std::vector<metrics::ImageF>& SequenceContext::same(int spp) {
    auto it = m_same.find(spp);
    if (it != m_same.end()) return it->second;
    shadow::ParamSet p = shadow::Registry::instance().defaults(shadow::kJudgeTechnique);
    p.assign("reference.mode=same-samples");
    p.assign("reference.spp=" + std::to_string(spp));
    auto reference = shadow::Registry::instance().get(shadow::kJudgeTechnique).create(m_device, p);
    std::vector<metrics::ImageF> frames;
    shadow::FrameOutputs out;
    out.visibility = true;
    for (size_t i = 0; i < m_views.size(); ++i)
        frames.push_back(runner(i).run(m_views[i], reference.get(), out).visibility);
    return m_same[spp] = std::move(frames);
}

void SequenceContext::traceTruth() {
    if (!m_truth.empty()) return;
    shadow::ParamSet p = shadow::Registry::instance().defaults(shadow::kJudgeTechnique);
    p.assign("reference.mode=truth");
    p.assign("reference.rays=" + std::to_string(m_truthRays));
    auto reference = shadow::Registry::instance().get(shadow::kJudgeTechnique).create(m_device, p);
    shadow::FrameOutputs out;
    out.lit = out.visibility = out.gbuffer = true;
    for (size_t i = 0; i < m_views.size(); ++i) {
        shadow::FrameResult r = runner(i).run(m_views[i], reference.get(), out);
        // Background pixels (view depth 0) are trivially lit: left out, as in still views.
        metrics::PixelMask valid(r.visibility.pixelCount(), 0);
        for (size_t k = 0; k < valid.size(); ++k) valid[k] = r.gbuffer.data[k * 8 + 3] > 0.0f;
        m_valid.push_back(std::move(valid));
        m_truth.push_back(std::move(r.visibility));
        m_truthLit.push_back(std::move(r.lit));
    }
}

VideoFrames SequenceContext::truthVideo() {
    traceTruth();
    VideoFrames video(m_truthLit.front().width, m_truthLit.front().height, m_spec.fps);
    for (const metrics::ImageF& lit : m_truthLit) video.add(lit);
    return video;
}

json SequenceContext::measure(shadow::ShadowTechnique* technique, int spp, int warmup,
                              SequencePictures* pictures) {
    traceTruth();
    const std::vector<metrics::ImageF>& reference = same(spp);
    std::vector<double> ms, wrong, mae;
    std::vector<std::map<std::string, double>> counters;
    std::vector<metrics::ImageF> visibility;
    shadow::FrameOutputs out;
    out.visibility = true;
    out.lit = pictures != nullptr;
    for (size_t i = 0; i < m_views.size(); ++i) {
        shadow::Measurement m =
            shadow::measureFrames(runner(i), m_views[i], technique, i == 0 ? warmup : 0, 1, out);
        ms.push_back(m.techniqueMs);
        wrong.push_back(metrics::compareVisibility(m.last.visibility, reference[i], &m_valid[i])
                            .all.wrongFraction);
        mae.push_back(
            metrics::compareVisibility(m.last.visibility, m_truth[i], &m_valid[i]).all.mae);
        counters.push_back(m.last.counters);
        if (pictures) {
            // Collected after the timed frame, as 8-bit RGB: encoding waits for the sequence.
            pictures->lit.add(m.last.lit);
            pictures->error.add(signedErrorImage(m.last.visibility, m_truth[i], m_valid[i]));
        }
        visibility.push_back(std::move(m.last.visibility));
    }
    // Pixels with geometry in every frame: a pixel the background crosses is left out.
    metrics::PixelMask valid = m_valid.front();
    for (const metrics::PixelMask& v : m_valid)
        for (size_t k = 0; k < valid.size(); ++k) valid[k] &= v[k];
    metrics::ExcessFlicker f = metrics::excessFlicker(visibility, reference, &valid);
    json result = {{"frames", m_spec.frames},
                   {"fps", m_spec.fps},
                   {"time_ms", timeStats(ms)},
                   {"error_same", worstOf(wrong, "wrong_fraction")},
                   {"error_truth", worstOf(mae, "mae")},
                   {"flicker",
                    {{"excess", f.all},
                     {"edge", f.edge},
                     {"interior", f.interior},
                     {"flickering", f.flickering}}}};
    changingCounters(counters, ms, result);
    if (pictures) pictures->flicker = std::move(f.perPixel);
    return result;
}

}  // namespace shadowlab::compare
