#pragma once
// The pictures of a run, made on the host from its read-back images: the signed error against
// the truth, the inset window where that error along shadow edges is worst, and enlarged crops.

#include <cstdint>

#include "framework/metrics/image.h"
#include "framework/metrics/visibility_error.h"

namespace shadowlab::compare {

// RGB: white where the technique equals the truth, red where it is brighter (light leaks),
// blue where darker (acne, over-shadowing), saturating at |d| = 1; grey outside `valid`
// (background). Both images 1 channel, one size.
metrics::ImageF signedErrorImage(const metrics::ImageF& technique, const metrics::ImageF& truth,
                                 const metrics::PixelMask& valid);

struct Window {
    uint32_t x = 0, y = 0, size = 0;
};

// The square window (side `size`, clamped to the image) with the largest sum of |technique -
// truth| over the truth's edge pixels; with no edge error at all, the one with the most edge
// pixels (where errors would show); the image's centre when there are no edges either.
Window worstEdgeWindow(const metrics::ImageF& technique, const metrics::ImageF& truth,
                       const metrics::PixelMask& valid, uint32_t size);

// The window's pixels, each repeated `scale` times in x and y (nearest: pixels stay visible).
metrics::ImageF enlargedCrop(const metrics::ImageF& image, Window window, uint32_t scale);

// A 1-channel image of values >= 0 as RGB: black at 0, then red, orange and yellow to white at
// `saturate` and above (non-finite values white). For per-pixel sums such as excess flicker.
metrics::ImageF heatMap(const metrics::ImageF& values, float saturate);

// A debug image (1 channel, raw values) as grey 0..1, divided by its largest finite value.
metrics::ImageF normalised(const metrics::ImageF& image);

}  // namespace shadowlab::compare
