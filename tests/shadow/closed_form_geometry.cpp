#include "tests/shadow/closed_form_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace shadowlab::test {

namespace {

using glm::dvec3;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Flatness and convexity tolerance, relative to the solid's bounding radius: the vertices are
// fp32 (2^-24 = 6e-8 relative), so a planar face's four rounded corners leave its plane by about
// that much; 1e-6 is 16 such roundings and far below anything a test resolves.
constexpr double kShapeTolerance = 1e-6;

// A triangle whose plane holds the light (a spot light) or the light's direction within this
// (cosine of the angle to its normal) is edge-on: its edges count as silhouette edges.
constexpr double kEdgeOn = 1e-9;

}  // namespace

double pointSegmentDistance(const dvec3& p, const dvec3& a, const dvec3& b) {
    const dvec3 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double s = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + s * ab));
}

double segmentSegmentDistance(const dvec3& a0, const dvec3& a1, const dvec3& b0, const dvec3& b1) {
    const dvec3 d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
    const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
    if (a == 0.0 && e == 0.0) return glm::length(r);
    if (a == 0.0) return pointSegmentDistance(a0, b0, b1);
    if (e == 0.0) return pointSegmentDistance(b0, a0, a1);
    const double c = glm::dot(d1, r), b = glm::dot(d1, d2);
    const double denom = a * e - b * b;
    // Nearly parallel segments (the relative test keeps the quotient below meaningful): any s
    // is as good as another up to the clamping that follows.
    double s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
    double t = (b * s + f) / e;
    if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
    } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
    }
    const double closest = glm::length((a0 + s * d1) - (b0 + t * d2));
    // The endpoints' distances bound the answer too; taking the least guards the parallel case.
    return std::min({closest, pointSegmentDistance(a0, b0, b1), pointSegmentDistance(a1, b0, b1),
                     pointSegmentDistance(b0, a0, a1), pointSegmentDistance(b1, a0, a1)});
}

double pointTriangleDistance(const dvec3& p, const dvec3& a, const dvec3& b, const dvec3& c) {
    const dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return glm::length(ap);
    const dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return glm::length(bp);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
    const dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return glm::length(cp);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
    const double denom = 1.0 / (va + vb + vc);
    return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

bool rayHitsTriangle(const dvec3& o, const dvec3& d, double t0, double t1, const dvec3& a,
                     const dvec3& b, const dvec3& c) {
    const dvec3 e1 = b - a, e2 = c - a;
    const dvec3 pv = glm::cross(d, e2);
    const double det = glm::dot(e1, pv);
    if (det == 0.0) return false;
    const double inv = 1.0 / det;
    const dvec3 tv = o - a;
    const double u = glm::dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) return false;
    const dvec3 qv = glm::cross(tv, e1);
    const double v = glm::dot(d, qv) * inv;
    if (v < 0.0 || u + v > 1.0) return false;
    const double t = glm::dot(e2, qv) * inv;
    return t > t0 && t < t1;
}

ConvexSolid::ConvexSolid(const scene::Mesh& mesh, const glm::dvec3& offset) : m_name(mesh.name) {
    std::vector<std::array<glm::vec3, 3>> kept;
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        std::array<glm::vec3, 3> v = {mesh.positions[mesh.indices[i]],
                                      mesh.positions[mesh.indices[i + 1]],
                                      mesh.positions[mesh.indices[i + 2]]};
        // Differences of fp32 values are exact in double: the normal owes nothing to `offset`.
        const dvec3 n = glm::cross(dvec3(v[1]) - dvec3(v[0]), dvec3(v[2]) - dvec3(v[0]));
        if (glm::dot(n, n) == 0.0) continue;  // zero area: the rasteriser covers nothing either
        kept.push_back(v);
        m_triangles.push_back(
            {dvec3(v[0]) + offset, dvec3(v[1]) + offset, dvec3(v[2]) + offset, glm::normalize(n)});
    }
    if (m_triangles.empty()) throw std::invalid_argument("mesh '" + m_name + "' has no area");
    dvec3 lo(kInf), hi(-kInf);
    for (const Triangle& t : m_triangles) {
        for (const dvec3& p : {t.a, t.b, t.c}) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    m_centre = 0.5 * (lo + hi);
    for (const Triangle& t : m_triangles)
        for (const dvec3& p : {t.a, t.b, t.c})
            m_radius = std::max(m_radius, glm::length(p - m_centre));
    orientAndCheck();
    buildEdges(kept);
}

void ConvexSolid::orientAndCheck() {
    const double tol = kShapeTolerance * m_radius;
    const Triangle& first = m_triangles.front();
    bool flat = true;
    dvec3 centroid(0.0);
    for (const Triangle& t : m_triangles) {
        for (const dvec3& p : {t.a, t.b, t.c}) {
            flat = flat && std::abs(glm::dot(first.n, p - first.a)) <= tol;
            centroid += p / double(3 * m_triangles.size());
        }
    }
    for (Triangle& t : m_triangles) {
        const bool inward = flat ? glm::dot(t.n, first.n) < 0.0
                                 : glm::dot(t.n, (t.a + t.b + t.c) / 3.0 - centroid) < 0.0;
        if (inward) t.n = -t.n;
    }
    if (flat) return;
    for (const Triangle& f : m_triangles) {
        for (const Triangle& t : m_triangles) {
            for (const dvec3& p : {t.a, t.b, t.c}) {
                if (glm::dot(f.n, p - f.a) > tol)
                    throw std::invalid_argument("mesh '" + m_name + "' is not convex");
            }
        }
    }
}

void ConvexSolid::buildEdges(const std::vector<std::array<glm::vec3, 3>>& source) {
    // An edge's key: its endpoints' exact fp32 coordinates, the smaller endpoint first.
    using Key = std::array<float, 6>;
    std::map<Key, int> index;
    std::vector<int> uses;
    for (size_t ti = 0; ti < source.size(); ++ti) {
        const Triangle& t = m_triangles[ti];
        const dvec3 world[3] = {t.a, t.b, t.c};
        for (int k = 0; k < 3; ++k) {
            glm::vec3 p = source[ti][k], q = source[ti][(k + 1) % 3];
            dvec3 wp = world[k], wq = world[(k + 1) % 3];
            Key kp = {p.x, p.y, p.z, q.x, q.y, q.z}, kq = {q.x, q.y, q.z, p.x, p.y, p.z};
            const Key key = std::min(kp, kq);
            auto [it, fresh] = index.emplace(key, int(m_edges.size()));
            if (fresh) {
                m_edges.push_back({wp, wq, int(ti), -1});
                uses.push_back(1);
                continue;
            }
            Edge& e = m_edges[size_t(it->second)];
            // A third triangle on an edge (not a closed surface there): keep it a border edge,
            // which is always a silhouette edge, the conservative choice.
            if (++uses[size_t(it->second)] == 2)
                e.right = int(ti);
            else
                e.right = -1;
        }
    }
}

void ConvexSolid::setLight(bool spot, const glm::dvec3& toLightOrPosition) {
    std::vector<double> facing(m_triangles.size());
    for (size_t i = 0; i < m_triangles.size(); ++i) {
        const Triangle& t = m_triangles[i];
        const dvec3 l = spot ? glm::normalize(toLightOrPosition - t.a) : toLightOrPosition;
        facing[i] = glm::dot(t.n, l);
    }
    m_silhouette.clear();
    for (size_t i = 0; i < m_edges.size(); ++i) {
        const Edge& e = m_edges[i];
        const bool border = e.right < 0;
        const double fl = facing[size_t(e.left)], fr = border ? 0.0 : facing[size_t(e.right)];
        if (border || std::abs(fl) < kEdgeOn || std::abs(fr) < kEdgeOn || (fl > 0.0) != (fr > 0.0))
            m_silhouette.push_back(int(i));
    }
}

RayAnswer ConvexSolid::trace(const ShadowRay& ray, double delta) const {
    // Nothing of the solid lies beyond its bounding sphere along the ray, nor within delta of a
    // segment that stays farther than radius + delta from its centre.
    const double tc = glm::dot(m_centre - ray.o, ray.d);
    const double t1 = std::min(ray.t1, tc + m_radius + delta);
    if (t1 < ray.t0) return RayAnswer::Miss;
    const dvec3 start = ray.o + ray.t0 * ray.d, end = ray.o + t1 * ray.d;
    if (pointSegmentDistance(m_centre, start, end) > m_radius + delta) return RayAnswer::Miss;
    for (int i : m_silhouette) {
        const Edge& e = m_edges[size_t(i)];
        if (segmentSegmentDistance(start, end, e.a, e.b) <= delta) return RayAnswer::Ambiguous;
    }
    if (distance(start) <= delta) return RayAnswer::Ambiguous;
    if (std::isfinite(ray.t1) && t1 == ray.t1 && distance(end) <= delta)
        return RayAnswer::Ambiguous;
    for (const Triangle& t : m_triangles)
        if (rayHitsTriangle(ray.o, ray.d, ray.t0, t1, t.a, t.b, t.c)) return RayAnswer::Hit;
    return RayAnswer::Miss;
}

double ConvexSolid::distance(const glm::dvec3& p) const {
    if (glm::length(p - m_centre) > 2.0 * m_radius) return glm::length(p - m_centre) - m_radius;
    double best = kInf;
    for (const Triangle& t : m_triangles)
        best = std::min(best, pointTriangleDistance(p, t.a, t.b, t.c));
    return best;
}

std::vector<ConvexSolid::Near> ConvexSolid::trianglesNear(const glm::dvec3& p, double tol) const {
    std::vector<Near> out;
    for (const Triangle& t : m_triangles) {
        const double d = pointTriangleDistance(p, t.a, t.b, t.c);
        if (d <= tol) out.push_back({t.n, d});
    }
    return out;
}

}  // namespace shadowlab::test
