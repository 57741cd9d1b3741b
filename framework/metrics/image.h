#pragma once
// A plain CPU float image: what readbacks, the reference tracer and image files exchange.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadowlab::metrics {

// Row-major (row 0 = top), channel-interleaved: value (x, y, c) is at
// data[(y * width + x) * channels + c]. Invariant: data.size() == width * height * channels.
// Values are unconstrained floats (NaN/Inf allowed; the writers document what they do with them).
struct ImageF {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t channels = 0;
    std::vector<float> data;

    ImageF() = default;
    ImageF(uint32_t w, uint32_t h, uint32_t c, float fill = 0.0f)
        : width(w), height(h), channels(c), data(size_t(w) * h * c, fill) {}

    bool empty() const { return data.empty(); }
    size_t pixelCount() const { return size_t(width) * height; }
    // True when the invariant holds (e.g. after filling the fields by hand).
    bool consistent() const { return data.size() == pixelCount() * channels; }

    size_t index(uint32_t x, uint32_t y, uint32_t c = 0) const {
        return (size_t(y) * width + x) * channels + c;
    }
    // Unchecked, like std::vector::operator[].
    float& at(uint32_t x, uint32_t y, uint32_t c = 0) { return data[index(x, y, c)]; }
    float at(uint32_t x, uint32_t y, uint32_t c = 0) const { return data[index(x, y, c)]; }
    // Pointer to the first channel of pixel (x, y).
    float* pixel(uint32_t x, uint32_t y) { return data.data() + index(x, y); }
    const float* pixel(uint32_t x, uint32_t y) const { return data.data() + index(x, y); }
};

}  // namespace shadowlab::metrics
