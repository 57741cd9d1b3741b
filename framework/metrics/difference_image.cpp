#include "framework/metrics/difference_image.h"

#include <algorithm>
#include <cmath>

#include "framework/metrics/image_io.h"
#include "framework/metrics/visibility_error.h"

namespace shadowlab::metrics {

namespace {

void requirePair(const char* function, const ImageF& technique, const ImageF& reference) {
    detail::requireVisibilityImage(function, "technique", technique);
    detail::requireVisibilityImage(function, "reference", reference);
    detail::requireSameSize(function, "technique", technique, "reference", reference);
}

}  // namespace

ImageF signedDifference(const ImageF& technique, const ImageF& reference) {
    requirePair("signedDifference", technique, reference);
    ImageF out(reference.width, reference.height, 1);
    for (size_t i = 0; i < out.data.size(); ++i)
        out.data[i] = technique.data[i] - reference.data[i];
    return out;
}

ImageF differenceHeatMap(const ImageF& technique, const ImageF& reference) {
    requirePair("differenceHeatMap", technique, reference);
    ImageF out(reference.width, reference.height, 3);
    for (size_t i = 0; i < reference.pixelCount(); ++i) {
        float* rgb = out.data.data() + i * 3;
        const float t = technique.data[i];
        if (!std::isfinite(t)) {
            rgb[0] = 1.0f, rgb[1] = 0.0f, rgb[2] = 1.0f;
            continue;
        }
        // In double so that tiny differences keep their sign and magnitude.
        const double d = double(t) - double(reference.data[i]);
        const float m = float(std::sqrt(std::min(std::fabs(d), 1.0)));
        const float towardsZero = kHeatZero + m * (0.0f - kHeatZero);
        const float towardsOne = kHeatZero + m * (1.0f - kHeatZero);
        rgb[0] = d > 0 ? towardsOne : towardsZero;
        rgb[1] = towardsZero;
        rgb[2] = d < 0 ? towardsOne : towardsZero;
    }
    return out;
}

void writeDifference(const std::filesystem::path& stem, const ImageF& technique,
                     const ImageF& reference) {
    // Compute both before writing either, so a bad argument leaves no file behind.
    const ImageF diff = signedDifference(technique, reference);
    const ImageF heat = differenceHeatMap(technique, reference);
    std::filesystem::path exr = stem, png = stem;
    exr += ".exr";
    png += ".png";
    writeExr(exr, diff);
    writePng8(png, heat);
}

}  // namespace shadowlab::metrics
