#include "framework/shadow/measure.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "framework/shadow/registry.h"

namespace shadowlab::shadow {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const double at = std::clamp(p, 0.0, 100.0) / 100.0 * double(values.size() - 1);
    const size_t lo = size_t(std::floor(at));
    const size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (at - double(lo));
}

Measurement measureFrames(FrameRunner& runner, const render::FrameView& view,
                          ShadowTechnique* technique, int warmup, int frames,
                          const FrameOutputs& lastFrameOutputs) {
    if (frames < 1 || warmup < 0) throw std::invalid_argument("frames must be >= 1, warmup >= 0");
    std::map<std::string, std::vector<double>> times;
    std::vector<PassStat> order;  // first-seen order (a pass may appear in later frames only)
    Measurement m;
    const int total = warmup + frames;
    for (int frame = 0; frame < total; ++frame) {
        const bool isLast = frame == total - 1;
        FrameResult r = runner.run(view, technique, isLast ? lastFrameOutputs : FrameOutputs{});
        if (frame < warmup) continue;
        double techniqueSum = 0.0, frameSum = 0.0;
        for (const PassStat& p : r.passes) {
            if (!times.count(p.name)) order.push_back(p);
            times[p.name].push_back(p.gpuMs);
            frameSum += p.gpuMs;
            if (p.technique) techniqueSum += p.gpuMs;
        }
        m.techniqueFrameMs.push_back(techniqueSum);
        m.frameMs.push_back(frameSum);
        if (isLast) m.last = std::move(r);
    }
    for (const PassStat& p : order) {
        const std::vector<double>& t = times[p.name];
        MeasuredPass mp{p.name, median(t), *std::min_element(t.begin(), t.end()),
                        *std::max_element(t.begin(), t.end()), p.technique};
        m.totalMs += mp.medianMs;
        if (mp.technique) m.techniqueMs += mp.medianMs;
        m.passes.push_back(std::move(mp));
    }
    return m;
}

std::map<std::string, double> measureWorkCounters(gpu::Device& device, FrameRunner& runner,
                                                  const render::FrameView& view,
                                                  const std::string& technique, ParamSet params) {
    const TechniqueInfo& info = Registry::instance().get(technique);
    const bool declared = std::any_of(info.params.begin(), info.params.end(),
                                      [](const ParamDecl& d) { return d.name == "work"; });
    if (!declared || params.getBool("work")) return {};
    params.assign(technique + ".work=true");
    auto counting = info.create(device, params);
    std::map<std::string, double> counters;
    for (int frame = 0; frame < 4; ++frame) {
        counters = runner.run(view, counting.get(), FrameOutputs{}).counters;
        const auto incomplete = counters.find("work_incomplete");
        if (incomplete == counters.end() || incomplete->second == 0.0) break;
    }
    return counters;
}

}  // namespace shadowlab::shadow
