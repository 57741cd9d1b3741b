#pragma once
// Difference images of a technique's visibility against the reference: the signed data (EXR)
// and a diverging heat map for reports (PNG). Inputs are checked like compareVisibility's:
// 1 channel, same non-zero size, consistent, else std::invalid_argument.

#include <filesystem>

#include "framework/metrics/image.h"

namespace shadowlab::metrics {

// technique - reference per pixel, 1 channel, in visibility units: > 0 where the technique is
// too bright (false-lit), < 0 where too dark (false-shadowed). Plain float subtraction, so a
// non-finite technique value stays non-finite (EXR keeps it).
ImageF signedDifference(const ImageF& technique, const ImageF& reference);

// Colours of the heat map (3 channels, display values 0..1, for writePng8 without sRGB
// encoding). With d = technique - reference and m = sqrt(min(|d|, 1)):
//   d == 0           -> kHeatZero (very light grey, so that "no error" is not the page colour);
//   d > 0 (false-lit) -> from kHeatZero towards pure red (1, 0, 0) at |d| >= 1;
//   d < 0 (false-shadowed) -> from kHeatZero towards pure blue (0, 0, 1) at |d| >= 1;
//   technique not finite (NaN, +-Inf: no usable value) -> magenta (1, 0, 1).
// The square root makes an error of kWrongThreshold (1/64) already an eighth of the way to full
// colour, where a linear ramp would leave it indistinguishable from grey. Values are linear
// interpolations colour = kHeatZero + m * (end - kHeatZero) per channel.
inline constexpr float kHeatZero = 0.94f;
ImageF differenceHeatMap(const ImageF& technique, const ImageF& reference);

// Writes `<stem>.exr` (signedDifference, channel "Y") and `<stem>.png` (differenceHeatMap,
// 8-bit RGB, untagged) through writeExr / writePng8, each atomically. The suffixes are appended
// to the file name (a stem "frame.001" gives "frame.001.exr"), never replace an extension.
// I/O failures throw std::runtime_error (from the writers).
void writeDifference(const std::filesystem::path& stem, const ImageF& technique,
                     const ImageF& reference);

}  // namespace shadowlab::metrics
