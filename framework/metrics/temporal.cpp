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

namespace {

void requirePair(const char* fn, const std::vector<ImageF>& techniqueFrames,
                 const std::vector<ImageF>& referenceFrames, const PixelMask* valid) {
    if (techniqueFrames.size() != referenceFrames.size()) {
        throw std::invalid_argument(std::string(fn) + ": " +
                                    std::to_string(techniqueFrames.size()) +
                                    " technique frames but " +
                                    std::to_string(referenceFrames.size()) + " reference frames.");
    }
    requireFrames(fn, techniqueFrames, valid);
    requireFrames(fn, referenceFrames, valid);
    if (!techniqueFrames.empty()) {
        detail::requireSameSize(fn, "technique", techniqueFrames.front(), "reference",
                                referenceFrames.front());
    }
}

// |x| for finite x, else 1 (as compareVisibility counts a non-finite value).
double changeBeyond(float a0, float a1, float r0, float r1) {
    const double d = (double(a1) - double(a0)) - (double(r1) - double(r0));
    return std::isfinite(d) ? std::fabs(d) : 1.0;
}

// The per-pixel sum of changeBeyond over the consecutive pairs; the frames are checked.
ImageF uncheckedMap(const std::vector<ImageF>& techniqueFrames,
                    const std::vector<ImageF>& referenceFrames) {
    if (techniqueFrames.empty()) return {};
    const ImageF& first = techniqueFrames.front();
    ImageF map(first.width, first.height, 1, 0.0f);
    const size_t n = first.pixelCount();
    for (size_t t = 1; t < techniqueFrames.size(); ++t) {
        const std::vector<float>& a0 = techniqueFrames[t - 1].data;
        const std::vector<float>& a1 = techniqueFrames[t].data;
        const std::vector<float>& r0 = referenceFrames[t - 1].data;
        const std::vector<float>& r1 = referenceFrames[t].data;
        for (size_t i = 0; i < n; ++i)
            map.data[i] += float(changeBeyond(a0[i], a1[i], r0[i], r1[i]));
    }
    return map;
}

}  // namespace

ImageF excessFlickerMap(const std::vector<ImageF>& techniqueFrames,
                        const std::vector<ImageF>& referenceFrames) {
    requirePair("excessFlickerMap", techniqueFrames, referenceFrames, nullptr);
    return uncheckedMap(techniqueFrames, referenceFrames);
}

ExcessFlicker excessFlicker(const std::vector<ImageF>& techniqueFrames,
                            const std::vector<ImageF>& referenceFrames, const PixelMask* valid) {
    requirePair("excessFlicker", techniqueFrames, referenceFrames, valid);
    ExcessFlicker out;
    out.perPixel = uncheckedMap(techniqueFrames, referenceFrames);
    if (techniqueFrames.size() < 2) return out;
    const size_t n = out.perPixel.pixelCount();
    PixelMask edge(n, 0);
    for (const ImageF& r : referenceFrames) {
        const PixelMask e = edgeMask(r);
        for (size_t i = 0; i < n; ++i) edge[i] |= e[i];
    }
    const double pairs = double(techniqueFrames.size() - 1);
    double sumEdge = 0.0, sumInterior = 0.0;
    size_t flickering = 0;
    for (size_t i = 0; i < n; ++i) {
        if (valid && !(*valid)[i]) continue;
        const double v = out.perPixel.data[i];
        (edge[i] ? sumEdge : sumInterior) += v;
        (edge[i] ? out.edgePixels : out.interiorPixels) += 1;
        flickering += v > kWrongThreshold ? 1 : 0;
    }
    const size_t included = out.edgePixels + out.interiorPixels;
    const auto mean = [&](double sum, size_t count) {
        return count ? sum / double(count) / pairs : 0.0;
    };
    out.all = mean(sumEdge + sumInterior, included);
    out.edge = mean(sumEdge, out.edgePixels);
    out.interior = mean(sumInterior, out.interiorPixels);
    out.flickering = included ? double(flickering) / double(included) : 0.0;
    return out;
}

FlickerStats flicker(const std::vector<ImageF>& techniqueFrames,
                     const std::vector<ImageF>& referenceFrames, const PixelMask* valid) {
    requirePair("flicker", techniqueFrames, referenceFrames, valid);
    FlickerStats s;
    s.technique = unchecked(techniqueFrames, valid);
    s.reference = unchecked(referenceFrames, valid);
    s.excess = std::max(0.0, s.technique - s.reference);
    return s;
}

}  // namespace shadowlab::metrics
