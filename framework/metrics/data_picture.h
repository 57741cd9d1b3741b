#pragma once
// Pictures of data images (visibility, a technique's debug images) that keep the background
// (pixels where nothing was drawn: view depth 0 in the G-buffer) apart from every value:
//   - the background is transparent (alpha 0) in both kinds of picture, and white in a
//     colour-mapped one (a colour the map never takes), for viewers that ignore alpha;
//   - colour maps start at dark violet (viridis), never black, so a value of 0 (cascade 0, an
//     empty list) reads differently from the background.

#include <array>

#include "framework/metrics/image.h"
#include "framework/metrics/visibility_error.h"

namespace shadowlab::metrics {

// Display-encoded RGB of the viridis map at t (clamped to [0,1]); a polynomial fit within about
// 0.01 of the published table.
std::array<float, 3> viridis(float t);

// From the G-buffer dump (8 channels, P.X P.Y P.Z viewDepth ...): 1 where something was drawn.
PixelMask coveredPixels(const ImageF& gbuffer);

// A 1-channel visibility image as grey + alpha (2 channels): the value where covered, alpha 0
// and the value kept where not (for writePng16Grey).
ImageF visibilityWithAlpha(const ImageF& visibility, const PixelMask& covered);

// A 1-channel image of values >= 0 (channel 0 of a wider one) as RGBA: viridis of value / the
// largest finite covered value (0 when there is none; non-finite values at the top), alpha 1;
// background white with alpha 0.
ImageF colourMapped(const ImageF& values, const PixelMask& covered);

}  // namespace shadowlab::metrics
