#include "apps/compare/run_images.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace shadowlab::compare {

using metrics::ImageF;

ImageF signedErrorImage(const ImageF& technique, const ImageF& truth,
                        const metrics::PixelMask& valid) {
    if (technique.width != truth.width || technique.height != truth.height ||
        technique.channels != 1 || truth.channels != 1 || valid.size() != truth.pixelCount())
        throw std::invalid_argument("signedErrorImage: images of different sizes");
    ImageF out(truth.width, truth.height, 3);
    for (size_t i = 0; i < truth.pixelCount(); ++i) {
        float* p = &out.data[i * 3];
        if (!valid[i]) {
            p[0] = p[1] = p[2] = 0.6f;
            continue;
        }
        float d = technique.data[i] - truth.data[i];
        if (!std::isfinite(d)) d = truth.data[i] < 0.5f ? 1.0f : -1.0f;  // as the metrics do
        const float m = std::min(1.0f, std::fabs(d));
        p[0] = d < 0.0f ? 1.0f - m : 1.0f;
        p[1] = 1.0f - m;
        p[2] = d > 0.0f ? 1.0f - m : 1.0f;
    }
    return out;
}

ImageF heatMap(const ImageF& values, float saturate) {
    if (values.channels != 1 || !(saturate > 0.0f))
        throw std::invalid_argument("heatMap: needs 1 channel and a saturation above 0");
    ImageF out(values.width, values.height, 3);
    for (size_t i = 0; i < values.pixelCount(); ++i) {
        const float v = values.data[i];
        // Red rises over the first third, green over the second, blue over the last.
        const float t = std::isfinite(v) ? std::clamp(v / saturate, 0.0f, 1.0f) * 3.0f : 3.0f;
        for (int c = 0; c < 3; ++c) out.data[i * 3 + c] = std::clamp(t - float(c), 0.0f, 1.0f);
    }
    return out;
}

Window worstEdgeWindow(const ImageF& technique, const ImageF& truth,
                       const metrics::PixelMask& valid, uint32_t size) {
    const uint32_t w = truth.width, h = truth.height;
    size = std::max(1u, std::min({size, w, h}));
    const metrics::PixelMask edges = metrics::edgeMask(truth);
    // Summed-area tables of the edge error and of the edge pixels: every window in O(1).
    std::vector<double> err((size_t(w) + 1) * (h + 1), 0.0), cnt(err.size(), 0.0);
    auto at = [&](std::vector<double>& t, uint32_t x, uint32_t y) -> double& {
        return t[size_t(y) * (w + 1) + x];
    };
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            const bool edge = edges[i] && valid[i];
            double d = edge ? std::fabs(double(technique.data[i]) - truth.data[i]) : 0.0;
            if (!std::isfinite(d)) d = 1.0;
            at(err, x + 1, y + 1) = d + at(err, x, y + 1) + at(err, x + 1, y) - at(err, x, y);
            at(cnt, x + 1, y + 1) =
                (edge ? 1.0 : 0.0) + at(cnt, x, y + 1) + at(cnt, x + 1, y) - at(cnt, x, y);
        }
    }
    auto sum = [&](std::vector<double>& t, uint32_t x, uint32_t y) {
        return at(t, x + size, y + size) - at(t, x, y + size) - at(t, x + size, y) + at(t, x, y);
    };
    Window best{(w - size) / 2, (h - size) / 2, size};
    double bestErr = 0.0, bestCnt = 0.0;
    for (uint32_t y = 0; y + size <= h; ++y) {
        for (uint32_t x = 0; x + size <= w; ++x) {
            const double e = sum(err, x, y), c = sum(cnt, x, y);
            if (e > bestErr || (bestErr == 0.0 && e == 0.0 && c > bestCnt)) {
                bestErr = e;
                bestCnt = c;
                best = {x, y, size};
            }
        }
    }
    return best;
}

ImageF enlargedCrop(const ImageF& image, Window win, uint32_t scale) {
    ImageF out(win.size * scale, win.size * scale, image.channels);
    for (uint32_t y = 0; y < out.height; ++y)
        for (uint32_t x = 0; x < out.width; ++x)
            for (uint32_t c = 0; c < image.channels; ++c)
                out.at(x, y, c) = image.at(win.x + x / scale, win.y + y / scale, c);
    return out;
}

ImageF normalised(const ImageF& image) {
    float top = 0.0f;
    for (float v : image.data)
        if (std::isfinite(v)) top = std::max(top, v);
    ImageF out(image.width, image.height, 1);
    for (size_t i = 0; i < image.pixelCount(); ++i) {
        const float v = image.data[i * image.channels];
        out.data[i] = top > 0.0f && std::isfinite(v) ? std::max(0.0f, v) / top : 0.0f;
    }
    return out;
}

}  // namespace shadowlab::compare
