#include "framework/metrics/data_picture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shadowlab::metrics {

std::array<float, 3> viridis(float t) {
    // Degree-6 polynomial per channel (Horner), fitted to matplotlib's viridis table.
    static constexpr float kC[7][3] = {
        {0.27772733f, 0.00540734f, 0.33409981f},   {0.10509304f, 1.40461353f, 1.38459016f},
        {-0.33086183f, 0.21484756f, 0.09509516f},  {-4.63423050f, -5.79910097f, -19.33244096f},
        {6.22826994f, 14.17993337f, 56.69055260f}, {4.77638500f, -13.74514538f, -65.35303263f},
        {-5.43545586f, 4.64585261f, 26.31243525f}};
    const float x = std::isfinite(t) ? std::clamp(t, 0.0f, 1.0f) : 1.0f;
    std::array<float, 3> rgb{};
    for (int c = 0; c < 3; ++c) {
        float v = kC[6][c];
        for (int k = 5; k >= 0; --k) v = kC[k][c] + x * v;
        rgb[size_t(c)] = std::clamp(v, 0.0f, 1.0f);
    }
    return rgb;
}

PixelMask coveredPixels(const ImageF& gbuffer) {
    if (gbuffer.channels < 4 || !gbuffer.consistent())
        throw std::invalid_argument("coveredPixels: needs the G-buffer dump's view depth");
    PixelMask covered(gbuffer.pixelCount());
    for (size_t i = 0; i < covered.size(); ++i)
        covered[i] = gbuffer.data[i * gbuffer.channels + 3] > 0.0f;
    return covered;
}

ImageF visibilityWithAlpha(const ImageF& visibility, const PixelMask& covered) {
    if (visibility.channels != 1 || covered.size() != visibility.pixelCount())
        throw std::invalid_argument("visibilityWithAlpha: a 1-channel image and its mask");
    ImageF out(visibility.width, visibility.height, 2);
    for (size_t i = 0; i < covered.size(); ++i) {
        out.data[2 * i] = visibility.data[i];
        out.data[2 * i + 1] = covered[i] ? 1.0f : 0.0f;
    }
    return out;
}

ImageF colourMapped(const ImageF& values, const PixelMask& covered) {
    if (values.channels < 1 || covered.size() != values.pixelCount())
        throw std::invalid_argument("colourMapped: an image and its mask of one size");
    const uint32_t ch = values.channels;
    float top = 0.0f;
    for (size_t i = 0; i < covered.size(); ++i)
        if (covered[i] && std::isfinite(values.data[i * ch]))
            top = std::max(top, values.data[i * ch]);
    ImageF out(values.width, values.height, 4);
    for (size_t i = 0; i < covered.size(); ++i) {
        float* p = &out.data[4 * i];
        if (!covered[i]) {
            p[0] = p[1] = p[2] = 1.0f;
            p[3] = 0.0f;
            continue;
        }
        const float v = values.data[i * ch];
        const float t = !std::isfinite(v) ? 1.0f : top > 0.0f ? std::max(0.0f, v) / top : 0.0f;
        const std::array<float, 3> rgb = viridis(t);
        p[0] = rgb[0], p[1] = rgb[1], p[2] = rgb[2], p[3] = 1.0f;
    }
    return out;
}

}  // namespace shadowlab::metrics
