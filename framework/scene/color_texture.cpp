#include "framework/scene/color_texture.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "framework/scene/load.h"

namespace shadowlab::scene {

namespace {

const std::array<float, 256>& srgbToLinearTable() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) {
            const float c = float(i) / 255.0f;
            t[size_t(i)] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
        }
        return t;
    }();
    return table;
}

uint8_t linearToSrgbByte(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    const float e = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return uint8_t(std::lround(e * 255.0f));
}

size_t bytesOf(const ColorTexture& t) {
    return t.rgba.size();
}

}  // namespace

ColorTexture resizedColorTexture(const uint8_t* rgba, uint32_t width, uint32_t height,
                                 uint32_t maxSide) {
    ColorTexture out;
    const uint32_t longer = std::max(width, height);
    const double scale = longer > maxSide ? double(maxSide) / double(longer) : 1.0;
    out.width = std::max(1u, uint32_t(std::lround(width * scale)));
    out.height = std::max(1u, uint32_t(std::lround(height * scale)));
    if (out.width == width && out.height == height) {
        out.rgba.assign(rgba, rgba + size_t(width) * height * 4);
        return out;
    }
    const std::array<float, 256>& lin = srgbToLinearTable();
    out.rgba.resize(size_t(out.width) * out.height * 4);
    for (uint32_t y = 0; y < out.height; ++y) {
        // The source rows and columns this texel covers: [y0, y1) x [x0, x1), never empty.
        const uint32_t y0 = uint32_t(uint64_t(y) * height / out.height);
        const uint32_t y1 = std::max(y0 + 1, uint32_t(uint64_t(y + 1) * height / out.height));
        for (uint32_t x = 0; x < out.width; ++x) {
            const uint32_t x0 = uint32_t(uint64_t(x) * width / out.width);
            const uint32_t x1 = std::max(x0 + 1, uint32_t(uint64_t(x + 1) * width / out.width));
            double sum[4] = {0, 0, 0, 0};
            for (uint32_t sy = y0; sy < y1; ++sy)
                for (uint32_t sx = x0; sx < x1; ++sx) {
                    const uint8_t* p = rgba + (size_t(sy) * width + sx) * 4;
                    for (int c = 0; c < 3; ++c) sum[c] += lin[p[c]];
                    sum[3] += p[3];  // alpha is linear
                }
            const double n = double(y1 - y0) * double(x1 - x0);
            uint8_t* q = &out.rgba[(size_t(y) * out.width + x) * 4];
            for (int c = 0; c < 3; ++c) q[c] = linearToSrgbByte(float(sum[c] / n));
            q[3] = uint8_t(std::lround(sum[3] / n));
        }
    }
    return out;
}

void fitColorTextures(Scene& scene, size_t budget) {
    size_t total = 0;
    for (const ColorTexture& t : scene.colorTextures) total += bytesOf(t);
    while (total > budget) {
        auto largest = std::max_element(
            scene.colorTextures.begin(), scene.colorTextures.end(),
            [](const ColorTexture& a, const ColorTexture& b) { return bytesOf(a) < bytesOf(b); });
        if (largest == scene.colorTextures.end() || std::max(largest->width, largest->height) <= 1)
            break;
        total -= bytesOf(*largest);
        *largest = resizedColorTexture(largest->rgba.data(), largest->width, largest->height,
                                       std::max(largest->width, largest->height) / 2);
        total += bytesOf(*largest);
    }
}

}  // namespace shadowlab::scene
