#pragma once
// Visibility error metrics: how far a technique's per-pixel visibility image (1 channel, fraction
// of the pixel's samples that see the light: 1 = lit, 0 = shadowed) is from a reference
// visibility image of the same size, overall and split into shadow-edge and interior pixels.
// Hard-shadow techniques differ mostly at edges (aliasing, filtering) and in interiors (acne,
// light leaks, peter-panning), so the split says which kind of error a technique makes.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "framework/metrics/image.h"

namespace shadowlab::metrics {

// The one tolerance of these metrics, in visibility units: two visibility values "differ" when
// |a - b| > kWrongThreshold (strictly). 1/64 is well above R16F quantisation (2^-11 near 1) and
// the noise of a converged reference, and equals one sample in 64: being strict, a pixel that is
// off by a single sample of 64 still counts as right.
inline constexpr double kWrongThreshold = 1.0 / 64.0;

// Pixels to include, row-major like ImageF (index y * width + x), nonzero = include;
// size must be width * height. A null pointer means every pixel (e.g. pass a non-background
// mask so that sky pixels, which are trivially lit, do not dilute the fractions).
using PixelMask = std::vector<uint8_t>;

// The shadow-edge region of a reference visibility image (1 channel), as a PixelMask
// (1 = edge, 0 = interior). A *discontinuity* is a pair of 4-adjacent pixels whose reference
// values differ by more than kWrongThreshold. Pixel P is an *edge* pixel when some discontinuity
// has both of its pixels inside P's 3x3 neighbourhood (P itself and its 8 neighbours);
// geometrically: P's closed pixel square touches, at least at a corner, the crack between the
// two pixels of a discontinuity. Hence a pixel-sized dot gives exactly the 3x3 block around it,
// and a straight edge between columns k-1 and k marks columns k-1 and k (one pixel either side
// of the crack). At image borders the neighbourhood is clipped: pixels outside the image form
// no pair (a dot in a corner gives a 2x2 block). NaN compares as no discontinuity. Depends on
// the reference only, never on a technique, so every technique is split the same way.
PixelMask edgeMask(const ImageF& reference);

// Error statistics over one subset of pixels. d = technique - reference per pixel (double).
struct ErrorStats {
    double mae = 0.0;     // mean |d|
    double rmse = 0.0;    // sqrt(mean d^2)
    double maxAbs = 0.0;  // max |d|
    // Fractions of `pixels`: |d| > kWrongThreshold; d > kWrongThreshold (technique brighter than
    // the truth: light leaks); -d > kWrongThreshold (technique darker: over-shadowing, acne).
    // wrongFraction == falseLitFraction + falseShadowedFraction.
    double wrongFraction = 0.0;
    double falseLitFraction = 0.0;
    double falseShadowedFraction = 0.0;
    size_t pixels = 0;       // pixels in the subset; every value above is 0 when this is 0
    size_t wrongPixels = 0;  // pixels with |d| > kWrongThreshold
};

// all = edge + interior (as pixel sets, restricted to the valid mask).
struct VisibilityError {
    ErrorStats all, edge, interior;
};

// Compares a technique's visibility with the reference's. Both images must be 1 channel, of the
// same non-zero size and consistent; valid (optional) must hold width * height entries; else
// std::invalid_argument. The reference must be finite at every included pixel (it is the
// truth; else std::invalid_argument). A non-finite technique value (NaN, +-Inf: a technique
// that produced no usable answer) counts as maximally wrong: |d| = 1, false-lit if the
// reference is < 0.5 else false-shadowed. Finite technique values are used as they are (not
// clamped to [0,1]). Edge and interior come from edgeMask(reference).
VisibilityError compareVisibility(const ImageF& technique, const ImageF& reference,
                                  const PixelMask* valid = nullptr);

// Stable keys, for reports: {"all": S, "edge": S, "interior": S} with
// S = {"mae", "rmse", "max", "wrong_fraction", "false_lit_fraction", "false_shadowed_fraction",
//      "pixels", "wrong_pixels"} (the last two are integers).
nlohmann::json toJson(const ErrorStats& stats);
nlohmann::json toJson(const VisibilityError& error);

namespace detail {
// Shared argument checks of the metrics (throw std::invalid_argument with one sentence that
// starts with `function`): a 1-channel, non-empty, consistent image; two images of one size;
// a mask of width * height entries (null passes).
void requireVisibilityImage(const char* function, const char* name, const ImageF& image);
void requireSameSize(const char* function, const char* nameA, const ImageF& a, const char* nameB,
                     const ImageF& b);
void requireMaskSize(const char* function, const PixelMask* valid, const ImageF& image);
}  // namespace detail

}  // namespace shadowlab::metrics
