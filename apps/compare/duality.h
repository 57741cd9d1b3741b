#pragma once
// The duality measurement (the paper's observation): an IZB list is the set of eye samples that
// fall into one light texel, so a pixel's list length should equal the shadow-map texel density
// at that pixel (eye samples per texel) under the same light fitting. Per view, every run with
// a per-pixel list length image is paired with every run with a texel density image, and the
// two are compared pixel by pixel.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "framework/metrics/image.h"

namespace shadowlab::compare {

// Debug image names (the techniques' own) and the run record key that points at their EXRs.
inline constexpr const char* kListLengthImage = "pixel_list_length";
inline constexpr const char* kDensityImage = "texel_density";

// {"correlation", "pixels", "max_list_length", "max_density",
//  "bins": [{"density", "mean_list_length", "pixels"}],
//  "list_histogram" / "density_histogram": [{"from", "pixels"}]} over the pixels where both are
// positive. Bins are powers of two ([1,2), [2,4), ...): of the density for "bins" ("density" is
// a bin's geometric centre), of each value for its histogram ("from": the bin's lower end).
// Correlation is Pearson's r (0 when undefined: < 2 pixels or a constant image). Images must be 1
// channel and of one size (else std::invalid_argument).
nlohmann::json compareDuality(const metrics::ImageF& listLength, const metrics::ImageF& density);

// Sets every view's "duality" in a results document, reading the runs' EXRs ("data") from the
// report directory; a view without both kinds of run gets none. An unreadable EXR throws.
void addDuality(nlohmann::json& results, const std::filesystem::path& dir);

}  // namespace shadowlab::compare
