#pragma once
// LDR-FLIP (Andersson, Nilsson, Akenine-Moeller, Oskarsson, Astroem, Fairchild: "FLIP: A
// Difference Evaluator for Alternating Images", Proc. ACM Comput. Graph. Interact. Tech. 3(2),
// HPG 2020), written from the paper's description: the perceived difference, per pixel in
// [0, 1], between a test image and a reference image shown one after the other on a monitor.
//
// Per pixel: a colour difference dc in [0, 1] from images filtered by the eye's contrast
// sensitivity (in the opponent space YyCxCz), made perceptually uniform (CIELAB with the Hunt
// adjustment, the HyAB distance, a power 0.7 and a two-segment compression), and a feature
// difference df in [0, 1] from edges and points found on the achromatic channel (first and
// second derivatives of a Gaussian, power 0.5); FLIP = dc ^ (1 - df). Identical images give 0
// everywhere. Filters sample the image clamped at its border (edge pixels repeat).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "framework/metrics/image.h"
#include "framework/metrics/visibility_error.h"

namespace shadowlab::metrics {

// The observer: pixels per degree of visual angle. The paper's default is a 0.7 m wide
// 3840-pixel monitor seen from 0.7 m: 0.7 * (3840 / 0.7) * pi / 180 = 67.02 pixels per degree.
struct FlipViewing {
    double distanceMetres = 0.7;
    double monitorWidthMetres = 0.7;
    double monitorWidthPixels = 3840.0;
    double pixelsPerDegree() const;
};

// The paper's constants (section 4: colour pipeline; section 5: feature pipeline).
inline constexpr double kFlipColourPower = 0.7;     // q_c
inline constexpr double kFlipFeaturePower = 0.5;    // q_f
inline constexpr double kFlipCompressAt = 0.4;      // p_c: the knee, as a fraction of c_max
inline constexpr double kFlipCompressTo = 0.95;     // p_t: the error at the knee
inline constexpr double kFlipFeatureWidth = 0.082;  // w: degrees, the feature filters' scale

// The per-pixel FLIP map (1 channel, the images' size) of `test` against `reference`. Both are
// display-encoded sRGB in [0, 1] (values outside are clamped), of one non-zero size, with 1
// channel (grey) or 3 or more (the first three are R, G, B); else std::invalid_argument.
ImageF flipMap(const ImageF& test, const ImageF& reference, const FlipViewing& viewing = {});

namespace detail {
struct Lab {
    double l = 0.0, a = 0.0, b = 0.0;
};
}  // namespace detail

// The reference's half of FLIP, computed once for many test images (a report compares every run
// of a view with one truth): its CSF-filtered, Hunt-adjusted CIELAB colours and its edge and
// point magnitudes. map(test) equals flipMap(test, reference).
class FlipReference {
  public:
    explicit FlipReference(const ImageF& reference, const FlipViewing& viewing = {});
    ImageF map(const ImageF& test) const;
    ImageF colourMap(const ImageF& test) const;   // dc per pixel
    ImageF featureMap(const ImageF& test) const;  // df per pixel

  private:
    std::vector<detail::Lab> filteredLab(const ImageF& image) const;
    void requireTest(const ImageF& test) const;
    uint32_t m_width = 0, m_height = 0;
    FlipViewing m_viewing;
    std::vector<detail::Lab> m_lab;
    std::vector<double> m_edges, m_points;
};

// Mean of a FLIP map over all pixels, over edge and over interior pixels, as ErrorStats in
// visibility_error.h splits them: pixels in `valid` (null: all), edge = edgeMask != 0.
struct FlipMeans {
    double all = 0.0, edge = 0.0, interior = 0.0;
    size_t pixels = 0, edgePixels = 0, interiorPixels = 0;
};
FlipMeans flipMeans(const ImageF& map, const PixelMask& edge, const PixelMask* valid = nullptr);

namespace detail {
// The colour pipeline's pieces, exposed for the tests. Linear RGB (sRGB primaries, D65) to
// CIELAB with the white of linear (1, 1, 1); the Hunt adjustment (a, b scaled by L / 100); the
// HyAB distance |dL| + |(da, db)|; and the compressed colour error of a HyAB distance.
Lab linearRgbToLab(double r, double g, double b);
Lab hunt(const Lab& lab);
double hyab(const Lab& x, const Lab& y);
// c_max: the HyAB distance between Hunt-adjusted pure green and pure blue, to the power q_c.
double flipColourMax();
double flipColourError(double hyabDistance);
// The two halves of flipMap, per pixel: dc (colour) and df (feature); flipMap = dc^(1 - df).
ImageF flipColourMap(const ImageF& test, const ImageF& reference, const FlipViewing& viewing);
ImageF flipFeatureMap(const ImageF& test, const ImageF& reference, const FlipViewing& viewing);
}  // namespace detail

}  // namespace shadowlab::metrics
