#include "framework/metrics/temporal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shadowlab::metrics {

namespace {

// Checks every frame against the first and the mask; an empty sequence passes.
void requireFrames(const char* function, const std::vector<ImageF>& frames,
                   const PixelMask* valid) {
    if (frames.empty()) return;
    for (const ImageF& f : frames) {
        detail::requireVisibilityImage(function, "frame", f);
        detail::requireSameSize(function, "first frame", frames.front(), "next frame", f);
    }
    detail::requireMaskSize(function, valid, frames.front());
}

double unchecked(const std::vector<ImageF>& frames, const PixelMask* valid) {
    if (frames.size() < 2) return 0.0;
    const size_t n = frames.front().pixelCount();
    const size_t included =
        valid ? size_t(std::count_if(valid->begin(), valid->end(), [](uint8_t v) { return v; }))
              : n;
    if (included == 0) return 0.0;
    double sumOfMeans = 0.0;
    for (size_t t = 1; t < frames.size(); ++t) {
        const std::vector<float>& a = frames[t - 1].data;
        const std::vector<float>& b = frames[t].data;
        double sum = 0.0;
        for (size_t i = 0; i < n; ++i) {
            if (valid && !(*valid)[i]) continue;
            const bool finite = std::isfinite(a[i]) && std::isfinite(b[i]);
            sum += finite ? std::fabs(double(b[i]) - double(a[i])) : 1.0;
        }
        sumOfMeans += sum / double(included);
    }
    return sumOfMeans / double(frames.size() - 1);
}

}  // namespace

double meanFrameChange(const std::vector<ImageF>& frames, const PixelMask* valid) {
    requireFrames("meanFrameChange", frames, valid);
    return unchecked(frames, valid);
}

FlickerStats flicker(const std::vector<ImageF>& techniqueFrames,
                     const std::vector<ImageF>& referenceFrames, const PixelMask* valid) {
    constexpr const char* kFn = "flicker";
    if (techniqueFrames.size() != referenceFrames.size()) {
        throw std::invalid_argument(std::string(kFn) + ": " +
                                    std::to_string(techniqueFrames.size()) +
                                    " technique frames but " +
                                    std::to_string(referenceFrames.size()) + " reference frames.");
    }
    requireFrames(kFn, techniqueFrames, valid);
    requireFrames(kFn, referenceFrames, valid);
    if (!techniqueFrames.empty()) {
        detail::requireSameSize(kFn, "technique", techniqueFrames.front(), "reference",
                                referenceFrames.front());
    }
    FlickerStats s;
    s.technique = unchecked(techniqueFrames, valid);
    s.reference = unchecked(referenceFrames, valid);
    s.excess = std::max(0.0, s.technique - s.reference);
    return s;
}

}  // namespace shadowlab::metrics
