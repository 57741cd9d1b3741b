#include "tests/shadow/closed_form.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "framework/shadow/sampling.h"

namespace shadowlab::test {

namespace {

using glm::dvec3;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kUlp = 1.0 / 16777216.0;  // 2^-24, fp32's relative rounding
// The fp32 slack of delta and of the crease ties: 16 ulps of the operands' magnitude.
constexpr double kSlackUlps = 16.0;

// Merges one sample's verdicts under the candidate crease levels.
Verdict merge(Verdict a, Verdict b) {
    if (isExcluded(a)) return a;
    if (isExcluded(b)) return b;
    return isShadowed(a) == isShadowed(b) ? a : Verdict::CreaseTie;
}

}  // namespace

std::vector<int> creaseLevelCandidates(const glm::vec3& p, const glm::vec3& n,
                                       const glm::vec3& halfAxis, bool has, const glm::vec3& q,
                                       const glm::vec3& nq) {
    const int primary = shadow::creaseLevel(p, n, halfAxis, has, q, nq);
    if (!has) return {primary};
    const double slack = kSlackUlps * kUlp;
    const double len = glm::length(dvec3(halfAxis));
    const double off = std::abs(glm::dot(dvec3(q) - dvec3(p), dvec3(n)));
    const double lim = shadow::kCoplanarTolerance * len;
    const dvec3 m = glm::normalize(dvec3(nq));
    const double camSide = -glm::dot(dvec3(q), m), atP = glm::dot(dvec3(p) - dvec3(q), m);
    const double slope = glm::dot(dvec3(halfAxis), m);
    const double errAtP = slack * std::max(glm::length(dvec3(p)), glm::length(dvec3(q)));
    const double errSlope = slack * len;
    auto both = [](bool value, bool tie) {
        return tie ? std::vector<bool>{false, true} : std::vector<bool>{value};
    };
    const std::vector<bool> onPlane = both(off <= lim, std::abs(off - lim) <= errAtP);
    const std::vector<bool> steep =
        both(std::abs(slope) > 1e-3 * len, std::abs(std::abs(slope) - 1e-3 * len) <= errSlope);
    const std::vector<bool> concave =
        both(camSide * atP > 0.0, std::abs(atP) <= errAtP || std::abs(camSide) <= errAtP);
    const double t = slope != 0.0 ? -atP / slope : kInf;
    const double errT =
        std::abs(slope) > 0.0 ? (errAtP + std::abs(t) * errSlope) / std::abs(slope) : kInf;
    const std::vector<bool> inside =
        both(t > 0.0 && t < 1.0, std::abs(t) <= errT || std::abs(t - 1.0) <= errT);
    std::vector<int> floors;
    if (std::isfinite(t)) {
        const double steps = t * double(shadow::kCreaseSteps),
                     errSteps = errT * shadow::kCreaseSteps;
        for (double s : {steps - errSteps, steps, steps + errSteps})
            floors.push_back(int(std::clamp(std::floor(s), 1.0, double(shadow::kCreaseSteps))));
    }
    std::vector<int> out = {primary};
    auto add = [&](int level) {
        if (std::find(out.begin(), out.end(), level) == out.end()) out.push_back(level);
    };
    for (bool a : onPlane)
        for (bool b : steep)
            for (bool c : concave)
                for (bool d : inside) {
                    if (a || !b || !c || !d) {
                        add(shadow::kCreaseSteps);
                        continue;
                    }
                    for (int f : floors) add(f);
                }
    return out;
}

size_t ClosedFormFrame::count(Verdict v) const {
    return size_t(std::count(verdicts.begin(), verdicts.end(), v));
}

size_t ClosedFormFrame::excluded() const {
    return size_t(std::count_if(verdicts.begin(), verdicts.end(), isExcluded));
}

ClosedFormOracle::ClosedFormOracle(const scene::Scene& scene, const render::FrameView& view)
    : m_view(view) {
    // The GPU adds the fp32 sceneOffset to every vertex; the oracle adds the same value in double.
    const dvec3 offset(view.sceneOffset);
    for (const scene::Mesh& mesh : scene.meshes) m_solids.emplace_back(mesh, offset);
    m_spot = view.light.type == view::LightType::Spot;
    m_toLight = -glm::normalize(dvec3(view.light.direction));
    m_axis = glm::normalize(dvec3(view.light.direction));
    m_lightRel = view.light.position - view.camera.position;
    m_cosCone = std::cos(double(view.light.coneAngle));
    for (ConvexSolid& s : m_solids) s.setLight(m_spot, m_spot ? m_lightRel : m_toLight);
    const scene::Bounds b = scene.bounds();
    m_sceneRadius = b.empty() ? 0.0 : glm::length(glm::max(glm::abs(b.min), glm::abs(b.max)));
}

double ClosedFormOracle::delta(const glm::dvec3& p) const {
    const double eps = shadow::selfShadowEpsilon(glm::vec3(p), float(m_sceneRadius));
    return eps + kSlackUlps * kUlp * std::max(glm::length(p), m_sceneRadius);
}

double ClosedFormOracle::surfacePixel(const glm::dvec3& p, const glm::dvec3& n) const {
    const double atDistance =
        glm::length(p) * 2.0 * std::tan(0.5 * double(m_view.camera.fovY)) / m_view.height;
    const double nv = std::abs(glm::dot(glm::normalize(n), glm::normalize(p)));
    return atDistance / std::max(nv, 1.0 / double(shadow::kMaxFootprintStretch));
}

double ClosedFormOracle::onSurfaceTolerance(const glm::dvec3& p, const glm::dvec3& n) const {
    return kOnSurface * glm::length(p) + kSubPixel * surfacePixel(p, n);
}

ClosedFormOracle::Surface ClosedFormOracle::surfaceOf(const glm::dvec3& p,
                                                      const glm::dvec3& n) const {
    const double tol = onSurfaceTolerance(p, n);
    Surface best;
    int onSurface = 0;
    for (size_t i = 0; i < m_solids.size(); ++i) {
        if (m_solids[i].boundDistance(p) > tol || m_solids[i].distance(p) > tol) continue;
        // The triangles the sample may have been drawn from: near it, and with the normal the
        // G-buffer stored (facing the viewer, the camera at the origin; fp16: kGrazingCosine).
        std::vector<ConvexSolid::Near> drawn;
        for (ConvexSolid::Near t : m_solids[i].trianglesNear(p, tol)) {
            if (glm::dot(t.normal, p) > 0.0) t.normal = -t.normal;
            if (glm::length(t.normal - n) <= kGrazingCosine) drawn.push_back(t);
        }
        if (drawn.empty()) continue;
        ++onSurface;
        best = {int(i), std::move(drawn)};
    }
    if (onSurface != 1) best.solid = onSurface == 0 ? -1 : -2;
    return best;
}

Verdict ClosedFormOracle::sample(const glm::dvec3& q, const Surface& s, double start, bool skipOwn,
                                 double delta) const {
    const dvec3 toLight = m_spot ? glm::normalize(m_lightRel - q) : m_toLight;
    // N.L over the triangles the sample may lie on: shadowed by the rule if it faces away on
    // every one, traced if it faces the light on every one, else excluded.
    double lo = kInf, hi = -kInf;
    bool grazing = false;
    for (const ConvexSolid::Near& t : s.triangles) {
        const double c = glm::dot(t.normal, toLight);
        lo = std::min(lo, c);
        hi = std::max(hi, c);
        grazing = grazing || std::abs(c) <= kGrazingCosine;
    }
    if (hi < -kGrazingCosine) return Verdict::RuleShadowed;
    bool tie = !(lo > kGrazingCosine);
    Verdict tieKind = grazing ? Verdict::Grazing : Verdict::FacetEdge;
    const double dist = m_spot ? glm::length(m_lightRel - q) : kInf;
    if (m_spot) {
        // The sample's distance from the cone's surface, along the sphere about the light.
        const double angle = std::acos(std::clamp(glm::dot(-toLight, m_axis), -1.0, 1.0));
        const double cone = std::acos(m_cosCone);
        if (dist * std::abs(angle - cone) <= delta) {
            if (!tie) tieKind = Verdict::ConeEdge;
            tie = true;
        } else if (angle > cone) {
            return Verdict::RuleShadowed;
        }
    }
    if (tie) return tieKind;
    ShadowRay ray{q, toLight, m_spot ? start * dist : start, dist};
    bool ambiguous = false;
    for (size_t i = 0; i < m_solids.size(); ++i) {
        if (skipOwn && int(i) == s.solid) continue;
        const RayAnswer a = m_solids[i].trace(ray, delta);
        if (a == RayAnswer::Hit) return Verdict::Occluded;
        ambiguous = ambiguous || a == RayAnswer::Ambiguous;
    }
    return ambiguous ? Verdict::NearBoundary : Verdict::Lit;
}

void ClosedFormOracle::pixel32(const shadow::HostGBuffer& g, uint32_t x, uint32_t y,
                               const Surface& s, Verdict* out, size_t& clipped,
                               size_t& tied) const {
    // The footprint exactly as the reference builds it (techniques/reference/reference_tracer.cpp)
    // from the same fp32 G-buffer values: the sample positions are the technique's definition.
    const uint32_t w = g.position.width, h = g.position.height;
    const glm::vec3 p(g.position.at(x, y, 0), g.position.at(x, y, 1), g.position.at(x, y, 2));
    const glm::vec3 ng = glm::normalize(
        glm::vec3(g.geoNormal.at(x, y, 0), g.geoNormal.at(x, y, 1), g.geoNormal.at(x, y, 2)));
    const glm::mat4 inv = glm::inverse(m_view.viewProj);
    const glm::vec2 size{float(w), float(h)}, px{float(x), float(y)};
    const glm::vec3 d00 = shadow::pixelCornerDirection(inv, px, size);
    const glm::vec3 d10 = shadow::pixelCornerDirection(inv, px + glm::vec2(1, 0), size);
    const glm::vec3 d01 = shadow::pixelCornerDirection(inv, px + glm::vec2(0, 1), size);
    glm::vec3 origin, axisU, axisV;
    shadow::pixelFootprint(p, ng, d00, d10, d01, origin, axisU, axisV);
    float start = shadow::footprintRayStart(p, d00, d10, d01);
    const glm::vec3 lightRel(m_view.light.position - m_view.camera.position);
    if (m_spot) start = shadow::spotRayStartFraction(p, lightRel, start);
    std::array<std::vector<int>, 4> levels;
    const int dx[4] = {-1, 1, 0, 0}, dy[4] = {0, 0, -1, 1};
    const glm::vec3 halves[4] = {-0.5f * axisU, 0.5f * axisU, -0.5f * axisV, 0.5f * axisV};
    for (int k = 0; k < 4; ++k) {
        const int nx = int(x) + dx[k], ny = int(y) + dy[k];
        const bool inside = nx >= 0 && ny >= 0 && nx < int(w) && ny < int(h);
        const bool has = inside && g.position.at(uint32_t(nx), uint32_t(ny), 3) > 0.0f;
        glm::vec3 q = p, nq(0, 0, 1);
        if (has) {
            for (int c = 0; c < 3; ++c) {
                q[c] = g.position.at(uint32_t(nx), uint32_t(ny), uint32_t(c));
                nq[c] = g.geoNormal.at(uint32_t(nx), uint32_t(ny), uint32_t(c));
            }
        }
        levels[size_t(k)] = creaseLevelCandidates(p, ng, halves[k], has, q, nq);
    }
    const double d = delta(dvec3(p));
    for (const std::vector<int>& l : levels) {
        clipped += l.front() < shadow::kCreaseSteps;
        tied += l.size() > 1;
    }
    bool first = true;
    for (int l0 : levels[0])
        for (int l1 : levels[1])
            for (int l2 : levels[2])
                for (int l3 : levels[3]) {
                    glm::vec3 o, u = axisU, v = axisV;
                    shadow::clipFootprint(p, glm::ivec4(l0, l1, l2, l3), o, u, v);
                    for (int k = 0; k < shadow::kSampleCount; ++k) {
                        const glm::vec3 q = shadow::footprintSample(o, u, v, k);
                        const Verdict verdict = sample(dvec3(q), s, double(start), false, d);
                        out[k] = first ? verdict : merge(out[k], verdict);
                    }
                    first = false;
                }
}

ClosedFormFrame ClosedFormOracle::evaluate(const shadow::HostGBuffer& g, int spp) const {
    if (spp != 1 && spp != shadow::kSampleCount)
        throw std::invalid_argument("the oracle takes 1 or 32 samples per pixel");
    const uint32_t w = g.position.width, h = g.position.height;
    if (w != m_view.width || h != m_view.height)
        throw std::invalid_argument("the G-buffer does not match the view");
    ClosedFormFrame f;
    f.width = w;
    f.height = h;
    f.spp = spp;
    f.verdicts.assign(size_t(w) * h * size_t(spp), Verdict::Lit);
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            Verdict* out = &f.verdicts[(size_t(y) * w + x) * size_t(spp)];
            if (!(g.position.at(x, y, 3) > 0.0f)) continue;  // empty: lit, as every technique
            const dvec3 p(g.position.at(x, y, 0), g.position.at(x, y, 1), g.position.at(x, y, 2));
            const dvec3 ng = glm::normalize(
                dvec3(g.geoNormal.at(x, y, 0), g.geoNormal.at(x, y, 1), g.geoNormal.at(x, y, 2)));
            const Surface s = surfaceOf(p, ng);
            if (s.solid < 0) {
                std::fill(out, out + spp, s.solid == -1 ? Verdict::OffSurface : Verdict::Contact);
                continue;
            }
            double error = kInf, distance = kInf;
            for (const ConvexSolid::Near& t : s.triangles) {
                error = std::min(error, glm::length(ng - t.normal));
                distance = std::min(distance, t.distance);
            }
            f.maxNormalError = std::max(f.maxNormalError, error);
            f.maxOnSurfaceDistance =
                std::max(f.maxOnSurfaceDistance, distance / surfacePixel(p, ng));
            if (spp == 1)
                out[0] = sample(p, s, 0.0, true, delta(p));
            else
                pixel32(g, x, y, s, out, f.clippedHalves, f.tiedHalves);
        }
    }
    return f;
}

const char* verdictName(Verdict v) {
    switch (v) {
        case Verdict::Lit:
            return "lit";
        case Verdict::Occluded:
            return "occluded";
        case Verdict::RuleShadowed:
            return "shadowed by the facing or cone rule";
        case Verdict::NearBoundary:
            return "near a boundary";
        case Verdict::Grazing:
            return "grazing";
        case Verdict::FacetEdge:
            return "on an edge between faces";
        case Verdict::ConeEdge:
            return "on the cone's edge";
        case Verdict::OffSurface:
            return "off every surface";
        case Verdict::Contact:
            return "on two surfaces";
        case Verdict::CreaseTie:
            return "crease tie";
    }
    return "?";
}

Agreement agreement(const ClosedFormFrame& oracle, const std::vector<uint32_t>& bits) {
    Agreement a;
    const size_t pixels = size_t(oracle.width) * oracle.height;
    if (bits.size() != pixels) throw std::invalid_argument("bits do not match the oracle's frame");
    int listed = 0;
    for (size_t i = 0; i < pixels; ++i) {
        for (int k = 0; k < oracle.spp; ++k) {
            const Verdict v = oracle.verdicts[i * size_t(oracle.spp) + size_t(k)];
            if (isExcluded(v)) {
                ++a.excluded;
                continue;
            }
            ++a.compared;
            a.occluded += v == Verdict::Occluded;
            a.ruleShadowed += v == Verdict::RuleShadowed;
            const bool technique = (bits[i] >> k) & 1u;
            if (technique == isShadowed(v)) continue;
            ++a.mismatched;
            (technique ? a.falseShadowed : a.falseLit) += 1;
            if (listed++ < 10) {
                a.firstMismatches += std::to_string(i % oracle.width) + "," +
                                     std::to_string(i / oracle.width) + " bit " +
                                     std::to_string(k) + ": oracle " + verdictName(v) +
                                     ", technique " + (technique ? "shadowed" : "lit") + "; ";
            }
        }
    }
    return a;
}

}  // namespace shadowlab::test
