#include "framework/metrics/visibility_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace shadowlab::metrics {

namespace detail {

namespace {
std::string shape(const ImageF& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
           std::to_string(image.channels);
}
}  // namespace

void requireVisibilityImage(const char* function, const char* name, const ImageF& image) {
    if (image.width == 0 || image.height == 0 || image.channels != 1 || !image.consistent()) {
        throw std::invalid_argument(std::string(function) + ": the " + name + " image must be a " +
                                    "non-empty, consistent 1-channel image, not " + shape(image) +
                                    " with " + std::to_string(image.data.size()) + " values.");
    }
}

void requireSameSize(const char* function, const char* nameA, const ImageF& a, const char* nameB,
                     const ImageF& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        throw std::invalid_argument(std::string(function) + ": the " + nameA + " image is " +
                                    shape(a) + " but the " + nameB + " image is " + shape(b) + ".");
    }
}

void requireMaskSize(const char* function, const PixelMask* valid, const ImageF& image) {
    if (valid && valid->size() != image.pixelCount()) {
        throw std::invalid_argument(
            std::string(function) + ": the valid mask has " + std::to_string(valid->size()) +
            " entries, not width*height = " + std::to_string(image.pixelCount()) + ".");
    }
}

}  // namespace detail

namespace {

bool differs(float a, float b) {
    return std::fabs(double(a) - double(b)) > kWrongThreshold;
}

// Running sums for one subset; finish() turns them into ErrorStats.
struct Accumulator {
    double m_sumAbs = 0.0;
    double m_sumSq = 0.0;
    double m_maxAbs = 0.0;
    size_t m_pixels = 0;
    size_t m_falseLit = 0;
    size_t m_falseShadowed = 0;

    // d = technique - reference, already mapped for non-finite techniques.
    void add(double d) {
        const double a = std::fabs(d);
        m_sumAbs += a;
        m_sumSq += d * d;
        m_maxAbs = std::max(m_maxAbs, a);
        ++m_pixels;
        if (d > kWrongThreshold) ++m_falseLit;
        if (-d > kWrongThreshold) ++m_falseShadowed;
    }

    ErrorStats finish() const {
        ErrorStats s;
        s.pixels = m_pixels;
        s.wrongPixels = m_falseLit + m_falseShadowed;
        if (m_pixels == 0) return s;
        const double n = double(m_pixels);
        s.mae = m_sumAbs / n;
        s.rmse = std::sqrt(m_sumSq / n);
        s.maxAbs = m_maxAbs;
        s.wrongFraction = double(s.wrongPixels) / n;
        s.falseLitFraction = double(m_falseLit) / n;
        s.falseShadowedFraction = double(m_falseShadowed) / n;
        return s;
    }
};

}  // namespace

PixelMask edgeMask(const ImageF& reference) {
    detail::requireVisibilityImage("edgeMask", "reference", reference);
    const uint32_t w = reference.width;
    const uint32_t h = reference.height;
    PixelMask mask(reference.pixelCount(), 0);
    // Marks every pixel whose 3x3 neighbourhood holds both pixels (x0, y0) <= (x1, y1) of a
    // pair: columns x1-1..x0+1 and rows y1-1..y0+1 (2x3 or 3x2), clipped to the image.
    auto markPair = [&](uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) {
        const uint32_t xa = x1 == 0 ? 0 : x1 - 1, xb = std::min(x0 + 1, w - 1);
        const uint32_t ya = y1 == 0 ? 0 : y1 - 1, yb = std::min(y0 + 1, h - 1);
        for (uint32_t y = ya; y <= yb; ++y)
            for (uint32_t x = xa; x <= xb; ++x) mask[size_t(y) * w + x] = 1;
    };
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const float v = reference.at(x, y);
            if (x + 1 < w && differs(v, reference.at(x + 1, y))) markPair(x, y, x + 1, y);
            if (y + 1 < h && differs(v, reference.at(x, y + 1))) markPair(x, y, x, y + 1);
        }
    }
    return mask;
}

VisibilityError compareVisibility(const ImageF& technique, const ImageF& reference,
                                  const PixelMask* valid) {
    constexpr const char* kFn = "compareVisibility";
    detail::requireVisibilityImage(kFn, "technique", technique);
    detail::requireVisibilityImage(kFn, "reference", reference);
    detail::requireSameSize(kFn, "technique", technique, "reference", reference);
    detail::requireMaskSize(kFn, valid, reference);

    const PixelMask edges = edgeMask(reference);
    Accumulator all, edge, interior;
    for (size_t i = 0; i < reference.pixelCount(); ++i) {
        if (valid && !(*valid)[i]) continue;
        const float r = reference.data[i];
        if (!std::isfinite(r)) {
            throw std::invalid_argument(std::string(kFn) + ": the reference is not finite at " +
                                        "pixel (" + std::to_string(i % reference.width) + ", " +
                                        std::to_string(i / reference.width) + ").");
        }
        const float t = technique.data[i];
        // A technique with no usable value is maximally wrong, on the side away from the truth.
        const double d = std::isfinite(t) ? double(t) - double(r) : (r < 0.5f ? 1.0 : -1.0);
        all.add(d);
        (edges[i] ? edge : interior).add(d);
    }
    return {all.finish(), edge.finish(), interior.finish()};
}

nlohmann::json toJson(const ErrorStats& s) {
    return nlohmann::json{{"mae", s.mae},
                          {"rmse", s.rmse},
                          {"max", s.maxAbs},
                          {"wrong_fraction", s.wrongFraction},
                          {"false_lit_fraction", s.falseLitFraction},
                          {"false_shadowed_fraction", s.falseShadowedFraction},
                          {"pixels", s.pixels},
                          {"wrong_pixels", s.wrongPixels}};
}

nlohmann::json toJson(const VisibilityError& e) {
    return nlohmann::json{
        {"all", toJson(e.all)}, {"edge", toJson(e.edge)}, {"interior", toJson(e.interior)}};
}

}  // namespace shadowlab::metrics
