// LDR-FLIP from the paper's description (flip.h). Images are handled as planes of doubles
// (one per channel, row-major), filtered separably with the border clamped.
#include "framework/metrics/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadowlab::metrics {

namespace {

using Plane = std::vector<double>;
using Kernel = std::vector<double>;  // odd length, centre at size() / 2

constexpr double kPi = std::numbers::pi;

// Linear sRGB (D65) to CIE XYZ, IEC 61966-2-1; its inverse is computed (invert3) so a round
// trip is exact to rounding.
using Matrix3 = std::array<std::array<double, 3>, 3>;
constexpr Matrix3 kRgbToXyz = {{{0.4124564, 0.3575761, 0.1804375},
                                {0.2126729, 0.7151522, 0.0721750},
                                {0.0193339, 0.1191920, 0.9503041}}};

Matrix3 invert3(const Matrix3& m) {
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    Matrix3 r{};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            // Cofactor of (j, i) over the determinant: the adjugate's entry (i, j).
            const int a = (j + 1) % 3, b = (j + 2) % 3, c = (i + 1) % 3, d = (i + 2) % 3;
            r[i][j] = (m[a][c] * m[b][d] - m[a][d] * m[b][c]) / det;
        }
    }
    return r;
}

const Matrix3& xyzToRgb() {
    static const Matrix3 kInverse = invert3(kRgbToXyz);
    return kInverse;
}

std::array<double, 3> apply(const Matrix3& m, double x, double y, double z) {
    return {m[0][0] * x + m[0][1] * y + m[0][2] * z, m[1][0] * x + m[1][1] * y + m[1][2] * z,
            m[2][0] * x + m[2][1] * y + m[2][2] * z};
}

// The reference white: XYZ of linear RGB (1, 1, 1), D65.
std::array<double, 3> white() {
    return apply(kRgbToXyz, 1.0, 1.0, 1.0);
}

double srgbDecode(double v) {
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// CIELAB's f(t), with its linear part below (6/29)^3.
double labF(double t) {
    constexpr double kDelta = 6.0 / 29.0;
    return t > kDelta * kDelta * kDelta ? std::cbrt(t) : t / (3.0 * kDelta * kDelta) + 4.0 / 29.0;
}

// One contrast sensitivity function of the paper (its table of a_i, b_i per channel): the
// spatial filter sum_i a_i sqrt(pi / b_i) exp(-pi^2 x^2 / b_i), x in degrees.
struct CsfTerm {
    double a, b;
};
constexpr std::array<std::array<CsfTerm, 2>, 3> kCsf = {{
    {{{1.0, 0.0047}, {0.0, 1e-5}}},   // achromatic (Yy)
    {{{1.0, 0.0053}, {0.0, 1e-5}}},   // red-green (Cx)
    {{{34.1, 0.04}, {13.5, 0.025}}},  // blue-yellow (Cz)
}};
constexpr double kCsfWidestB = 0.04;  // the largest b_i: sets the filter radius

// out(x, y) = sum_k kernel[k] * in(x + k - r, y) (horizontal) or the same along y, with
// coordinates clamped into the image. Rows are walked contiguously in both directions (the
// vertical pass adds whole rows), so the inner loops vectorise.
Plane convolve(const Plane& in, uint32_t w, uint32_t h, const Kernel& kernel, bool horizontal) {
    Plane out(in.size(), 0.0);
    const int r = int(kernel.size() / 2);
    if (horizontal) {
        std::vector<double> padded(size_t(w) + 2 * size_t(r));
        for (uint32_t y = 0; y < h; ++y) {
            const double* row = in.data() + size_t(y) * w;
            for (int x = -r; x < int(w) + r; ++x)
                padded[size_t(x + r)] = row[std::clamp(x, 0, int(w) - 1)];
            double* dst = out.data() + size_t(y) * w;
            for (size_t k = 0; k < kernel.size(); ++k) {
                const double weight = kernel[k];
                const double* src = padded.data() + k;
                for (uint32_t x = 0; x < w; ++x) dst[x] += weight * src[x];
            }
        }
        return out;
    }
    for (uint32_t y = 0; y < h; ++y) {
        double* dst = out.data() + size_t(y) * w;
        for (int k = -r; k <= r; ++k) {
            const double weight = kernel[size_t(k + r)];
            const double* src = in.data() + size_t(std::clamp(int(y) + k, 0, int(h) - 1)) * w;
            for (uint32_t x = 0; x < w; ++x) dst[x] += weight * src[x];
        }
    }
    return out;
}

Plane separable(const Plane& in, uint32_t w, uint32_t h, const Kernel& kx, const Kernel& ky) {
    return convolve(convolve(in, w, h, kx, true), w, h, ky, false);
}

// Filters one YyCxCz channel by its CSF, normalised to a sum of 1 over the 2D kernel (so a
// uniform image is unchanged). Each Gaussian term is separable; the terms are summed.
Plane csfFilter(const Plane& channel, uint32_t w, uint32_t h, const std::array<CsfTerm, 2>& terms,
                double ppd) {
    const int r = int(std::ceil(3.0 * std::sqrt(kCsfWidestB / (2.0 * kPi * kPi)) * ppd));
    std::vector<Kernel> kernels;
    std::vector<double> weights;
    double total = 0.0;
    for (const CsfTerm& t : terms) {
        if (t.a == 0.0) continue;
        Kernel k(size_t(2 * r + 1));
        double sum = 0.0;
        for (int i = -r; i <= r; ++i) {
            const double x = double(i) / ppd;  // degrees
            k[size_t(i + r)] = std::exp(-kPi * kPi * x * x / t.b);
            sum += k[size_t(i + r)];
        }
        const double weight = t.a * std::sqrt(kPi / t.b);
        total += weight * sum * sum;
        kernels.push_back(std::move(k));
        weights.push_back(weight);
    }
    Plane out(channel.size(), 0.0);
    for (size_t t = 0; t < kernels.size(); ++t) {
        const Plane filtered = separable(channel, w, h, kernels[t], kernels[t]);
        const double scale = weights[t] / total;
        for (size_t i = 0; i < out.size(); ++i) out[i] += scale * filtered[i];
    }
    return out;
}

// The image as linear RGB planes, after checking it.
std::array<Plane, 3> linearPlanes(const ImageF& image) {
    std::array<Plane, 3> planes;
    const size_t n = image.pixelCount();
    for (Plane& p : planes) p.resize(n);
    for (size_t i = 0; i < n; ++i) {
        for (uint32_t c = 0; c < 3; ++c) {
            const uint32_t from = image.channels == 1 ? 0 : c;
            planes[c][i] = srgbDecode(double(image.data[i * image.channels + from]));
        }
    }
    return planes;
}

// Linear RGB to YyCxCz (Zhang and Wandell's linearised CIELAB, the white above).
std::array<Plane, 3> toYcc(const std::array<Plane, 3>& rgb) {
    const auto wt = white();
    std::array<Plane, 3> ycc;
    for (Plane& p : ycc) p.resize(rgb[0].size());
    for (size_t i = 0; i < rgb[0].size(); ++i) {
        const auto xyz = apply(kRgbToXyz, rgb[0][i], rgb[1][i], rgb[2][i]);
        const double x = xyz[0] / wt[0], y = xyz[1] / wt[1], z = xyz[2] / wt[2];
        ycc[0][i] = 116.0 * y - 16.0;
        ycc[1][i] = 500.0 * (x - y);
        ycc[2][i] = 200.0 * (y - z);
    }
    return ycc;
}

// YyCxCz back to linear RGB clamped to [0, 1], then CIELAB with the Hunt adjustment.
detail::Lab yccToHuntLab(double yy, double cx, double cz) {
    const auto wt = white();
    const double y = (yy + 16.0) / 116.0;
    const double x = cx / 500.0 + y;
    const double z = y - cz / 200.0;
    auto rgb = apply(xyzToRgb(), x * wt[0], y * wt[1], z * wt[2]);
    for (double& c : rgb) c = std::clamp(c, 0.0, 1.0);
    return detail::hunt(detail::linearRgbToLab(rgb[0], rgb[1], rgb[2]));
}

void requireFlipImage(const char* name, const ImageF& image) {
    if (image.empty() || !image.consistent() || (image.channels != 1 && image.channels < 3)) {
        throw std::invalid_argument(std::string("flipMap: the ") + name +
                                    " image must be non-empty with 1 channel or 3 or more.");
    }
}

void requireFlipPair(const ImageF& test, const ImageF& reference) {
    requireFlipImage("test", test);
    requireFlipImage("reference", reference);
    if (test.width != reference.width || test.height != reference.height) {
        throw std::invalid_argument("flipMap: the test and reference images differ in size.");
    }
}

// The feature filters of standard deviation 0.5 * w degrees: the Gaussian (sum 1), its first
// derivative (positive weights sum to 1, negative to -1) and its second derivative (the same,
// each sign normalised on its own, so the kernel sums to 0 exactly).
struct FeatureKernels {
    Kernel gauss, first, second;
};

FeatureKernels featureKernels(double ppd) {
    const double sigma = 0.5 * kFlipFeatureWidth * ppd;  // pixels
    const int r = int(std::ceil(3.0 * sigma));
    FeatureKernels k{Kernel(size_t(2 * r + 1)), Kernel(size_t(2 * r + 1)),
                     Kernel(size_t(2 * r + 1))};
    double gSum = 0.0, firstPos = 0.0, secondPos = 0.0, secondNeg = 0.0;
    for (int i = -r; i <= r; ++i) {
        const double x = double(i);
        const double g = std::exp(-x * x / (2.0 * sigma * sigma));
        const size_t at = size_t(i + r);
        k.gauss[at] = g;
        k.first[at] = -x * g;
        k.second[at] = (x * x / (sigma * sigma) - 1.0) * g;
        gSum += g;
        if (k.first[at] > 0.0) firstPos += k.first[at];
        (k.second[at] > 0.0 ? secondPos : secondNeg) += k.second[at];
    }
    for (size_t i = 0; i < k.gauss.size(); ++i) {
        k.gauss[i] /= gSum;
        k.first[i] /= firstPos;
        k.second[i] /= k.second[i] > 0.0 ? secondPos : -secondNeg;
    }
    return k;
}

// Edge and point magnitudes of the achromatic channel, normalised to [0, 1]: (Yy + 16) / 116,
// which is Y / Y_white.
void featureMagnitudes(const ImageF& image, uint32_t w, uint32_t h, const FeatureKernels& k,
                       Plane& edges, Plane& points) {
    Plane achromatic = toYcc(linearPlanes(image))[0];
    for (double& v : achromatic) v = (v + 16.0) / 116.0;
    const Plane ex = separable(achromatic, w, h, k.first, k.gauss);
    const Plane ey = separable(achromatic, w, h, k.gauss, k.first);
    const Plane px = separable(achromatic, w, h, k.second, k.gauss);
    const Plane py = separable(achromatic, w, h, k.gauss, k.second);
    edges.resize(achromatic.size());
    points.resize(achromatic.size());
    for (size_t i = 0; i < achromatic.size(); ++i) {
        edges[i] = std::hypot(ex[i], ey[i]);
        points[i] = std::hypot(px[i], py[i]);
    }
}

}  // namespace

double FlipViewing::pixelsPerDegree() const {
    return distanceMetres * (monitorWidthPixels / monitorWidthMetres) * kPi / 180.0;
}

namespace detail {

Lab linearRgbToLab(double r, double g, double b) {
    const auto wt = white();
    const auto xyz = apply(kRgbToXyz, r, g, b);
    const double fx = labF(xyz[0] / wt[0]), fy = labF(xyz[1] / wt[1]), fz = labF(xyz[2] / wt[2]);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Lab hunt(const Lab& lab) {
    return {lab.l, 0.01 * lab.l * lab.a, 0.01 * lab.l * lab.b};
}

double hyab(const Lab& x, const Lab& y) {
    return std::abs(x.l - y.l) + std::hypot(x.a - y.a, x.b - y.b);
}

double flipColourMax() {
    static const double kMax =
        std::pow(hyab(hunt(linearRgbToLab(0.0, 1.0, 0.0)), hunt(linearRgbToLab(0.0, 0.0, 1.0))),
                 kFlipColourPower);
    return kMax;
}

double flipColourError(double hyabDistance) {
    const double e = std::pow(hyabDistance, kFlipColourPower);
    const double cMax = flipColourMax();
    const double knee = kFlipCompressAt * cMax;
    if (e < knee) return kFlipCompressTo / knee * e;
    return kFlipCompressTo + (e - knee) / (cMax - knee) * (1.0 - kFlipCompressTo);
}

ImageF flipColourMap(const ImageF& test, const ImageF& reference, const FlipViewing& viewing) {
    requireFlipPair(test, reference);
    return FlipReference(reference, viewing).colourMap(test);
}

ImageF flipFeatureMap(const ImageF& test, const ImageF& reference, const FlipViewing& viewing) {
    requireFlipPair(test, reference);
    return FlipReference(reference, viewing).featureMap(test);
}

}  // namespace detail

std::vector<detail::Lab> FlipReference::filteredLab(const ImageF& image) const {
    const double ppd = m_viewing.pixelsPerDegree();
    std::array<Plane, 3> ycc = toYcc(linearPlanes(image));
    for (size_t c = 0; c < 3; ++c) ycc[c] = csfFilter(ycc[c], m_width, m_height, kCsf[c], ppd);
    std::vector<detail::Lab> lab(image.pixelCount());
    for (size_t i = 0; i < lab.size(); ++i) lab[i] = yccToHuntLab(ycc[0][i], ycc[1][i], ycc[2][i]);
    return lab;
}

FlipReference::FlipReference(const ImageF& reference, const FlipViewing& viewing)
    : m_width(reference.width), m_height(reference.height), m_viewing(viewing) {
    requireFlipImage("reference", reference);
    m_lab = filteredLab(reference);
    featureMagnitudes(reference, m_width, m_height, featureKernels(viewing.pixelsPerDegree()),
                      m_edges, m_points);
}

void FlipReference::requireTest(const ImageF& test) const {
    requireFlipImage("test", test);
    if (test.width != m_width || test.height != m_height) {
        throw std::invalid_argument("flipMap: the test and reference images differ in size.");
    }
}

ImageF FlipReference::colourMap(const ImageF& test) const {
    requireTest(test);
    const std::vector<detail::Lab> lab = filteredLab(test);
    ImageF out(m_width, m_height, 1);
    for (size_t i = 0; i < out.data.size(); ++i)
        out.data[i] = float(detail::flipColourError(detail::hyab(lab[i], m_lab[i])));
    return out;
}

ImageF FlipReference::featureMap(const ImageF& test) const {
    requireTest(test);
    Plane edges, points;
    featureMagnitudes(test, m_width, m_height, featureKernels(m_viewing.pixelsPerDegree()), edges,
                      points);
    ImageF out(m_width, m_height, 1);
    for (size_t i = 0; i < out.data.size(); ++i) {
        const double d =
            std::max(std::abs(m_edges[i] - edges[i]), std::abs(m_points[i] - points[i]));
        out.data[i] = float(std::pow(d / std::numbers::sqrt2, kFlipFeaturePower));
    }
    return out;
}

ImageF FlipReference::map(const ImageF& test) const {
    ImageF colour = colourMap(test);
    const ImageF feature = featureMap(test);
    for (size_t i = 0; i < colour.data.size(); ++i) {
        // dc = 0 gives 0 even where df = 1 (pow(0, 0) would be 1): no colour change, no error.
        const double dc = colour.data[i];
        colour.data[i] = dc > 0.0 ? float(std::pow(dc, 1.0 - double(feature.data[i]))) : 0.0f;
    }
    return colour;
}

ImageF flipMap(const ImageF& test, const ImageF& reference, const FlipViewing& viewing) {
    requireFlipPair(test, reference);
    return FlipReference(reference, viewing).map(test);
}

FlipMeans flipMeans(const ImageF& map, const PixelMask& edge, const PixelMask* valid) {
    if (map.channels != 1 || !map.consistent() || edge.size() != map.pixelCount() ||
        (valid && valid->size() != map.pixelCount())) {
        throw std::invalid_argument(
            "flipMeans: the map must have 1 channel and the masks one entry per pixel.");
    }
    FlipMeans m;
    double sumEdge = 0.0, sumInterior = 0.0;
    for (size_t i = 0; i < map.data.size(); ++i) {
        if (valid && !(*valid)[i]) continue;
        if (edge[i]) {
            sumEdge += map.data[i];
            ++m.edgePixels;
        } else {
            sumInterior += map.data[i];
            ++m.interiorPixels;
        }
    }
    m.pixels = m.edgePixels + m.interiorPixels;
    if (m.pixels) m.all = (sumEdge + sumInterior) / double(m.pixels);
    if (m.edgePixels) m.edge = sumEdge / double(m.edgePixels);
    if (m.interiorPixels) m.interior = sumInterior / double(m.interiorPixels);
    return m;
}

}  // namespace shadowlab::metrics
