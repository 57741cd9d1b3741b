#pragma once
// Temporal stability of visibility along a camera path: how much the visibility changes from
// one frame to the next. A moving camera or light changes visibility legitimately, so a
// technique's change is judged against the reference's change over the same frames.

#include <vector>

#include "framework/metrics/image.h"
#include "framework/metrics/visibility_error.h"

namespace shadowlab::metrics {

// Mean over the consecutive pairs (t-1, t), t = 1..n-1, of the mean over included pixels of
// |v_t - v_{t-1}|, in visibility units (0 = static; 1 = every pixel flips 0 <-> 1 every frame).
// Every pair weighs the same. A pair where either value is not finite counts |.| = 1 (maximal,
// like compareVisibility). Fewer than 2 frames, or no included pixel, gives 0. Frames must be
// 1-channel, consistent, non-empty and all of one size; valid (optional, see PixelMask) must
// hold width * height entries; else std::invalid_argument.
double meanFrameChange(const std::vector<ImageF>& frames, const PixelMask* valid = nullptr);

// Flicker of a technique against the reference along the same path (frame i of both is the
// same camera and light): technique = meanFrameChange(techniqueFrames), reference =
// meanFrameChange(referenceFrames), excess = max(0, technique - reference): the frame-to-frame
// change the truth does not have (shimmering edges, swimming acne). It compares means, so it is
// a lower bound: a technique that is static where the truth changes can hide flicker elsewhere.
// Frame counts must match and every frame of both must have one size (else
// std::invalid_argument); fewer than 2 frames gives all zero.
struct FlickerStats {
    double technique = 0.0;
    double reference = 0.0;
    double excess = 0.0;
};
FlickerStats flicker(const std::vector<ImageF>& techniqueFrames,
                     const std::vector<ImageF>& referenceFrames, const PixelMask* valid = nullptr);

// Excess flicker per pixel: the technique's frame-to-frame change beyond the reference's own
// change at that pixel, sum over t = 1..n-1 of |(v_t - v_t-1) - (r_t - r_t-1)|, in visibility
// units. Unlike flicker(), nothing cancels between pixels: a technique equal to the reference
// in every frame, or off it by the same amount in every frame (a constant bias), scores 0 at
// every pixel, and any shimmer scores above 0 where it happens. A pair where a value is not
// finite counts 1. Edge pixels are those of edgeMask() of any reference frame (a moving
// shadow's edge sweeps across them); the rest are interior.
struct ExcessFlicker {
    ImageF perPixel;          // the sum over the sequence, 1 channel
    double all = 0.0;         // mean over the valid pixels of perPixel / (n - 1): per frame pair
    double edge = 0.0;        // the same over edge pixels (0 without any)
    double interior = 0.0;    // the same over interior pixels
    double flickering = 0.0;  // share of valid pixels whose perPixel > kWrongThreshold
    size_t edgePixels = 0, interiorPixels = 0;
};
// Frame counts and sizes as for flicker() (else std::invalid_argument); fewer than 2 frames
// gives zeros (perPixel of the frames' size, or empty without frames).
ExcessFlicker excessFlicker(const std::vector<ImageF>& techniqueFrames,
                            const std::vector<ImageF>& referenceFrames,
                            const PixelMask* valid = nullptr);

// ExcessFlicker::perPixel alone (no edge masks, no means), with the same checks. A sum over
// the consecutive pairs, so the map of frames 0..n is the map of 0..m plus the map of m..n: a
// viewer keeps the map of each new pair and sums the last ones (apps/viewer/flicker_window.h).
ImageF excessFlickerMap(const std::vector<ImageF>& techniqueFrames,
                        const std::vector<ImageF>& referenceFrames);

}  // namespace shadowlab::metrics
