// The closed-form oracle (closed_form.h) against formulas that owe nothing to it: a square's
// shadow is the square moved along the light, a box's the convex hull of its projected corners,
// a tessellated sphere's lies between its inscribed and circumscribed spheres' shadows, and a spot
// light's is a central projection. On hand-built G-buffers, no GPU. Each check also bounds where
// the oracle excludes samples: only within a few deltas of the shadow's boundary.

#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "framework/shadow/sampling.h"
#include "tests/render/test_scenes.h"
#include "tests/shadow/closed_form.h"

namespace shadowlab::test {

namespace {

constexpr double kPi = 3.14159265358979323846;

scene::Scene groundAnd(scene::Mesh occluder) {
    scene::Scene s;
    s.name = "closed-form";
    s.materials.push_back(scene::defaultMaterial());
    scene::Mesh ground;
    ground.name = "ground";
    addQuad(ground, {-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10});
    s.meshes.push_back(std::move(ground));
    occluder.name = "occluder";
    s.meshes.push_back(std::move(occluder));
    return s;
}

scene::Mesh unitSquareAtHeightOne() {
    scene::Mesh m;
    addQuad(m, {-0.5f, 1, -0.5f}, {-0.5f, 1, 0.5f}, {0.5f, 1, 0.5f}, {0.5f, 1, -0.5f});
    return m;
}

render::FrameView viewFrom(const glm::dvec3& eye, const view::Light& light, uint32_t w, uint32_t h,
                           float fovY = 0.8f) {
    view::Camera cam;
    cam.position = eye;
    cam.fovY = fovY;
    cam.forward = glm::normalize(glm::vec3(-eye));
    return render::FrameView::make(cam, light, glm::dvec3(0.0), w, h);
}

view::Light sun(glm::dvec3 toLight) {
    view::Light l;
    l.direction = -glm::normalize(glm::vec3(toLight));
    return l;
}

// An n x n grid of ground samples (normal +Y) over [lo, hi]^2, camera-relative to eye, and the
// world positions the oracle sees (the fp32 values converted back). The tests pick grids whose
// sample rows do not line up with the shadows' edges, so that samples fall at every distance
// from them (a grid aligned with an edge keeps every sample half a cell away, and a shadow
// moved by less than that would pass).
struct Grid {
    shadow::HostGBuffer gbuffer;
    std::vector<glm::dvec3> world;
};

Grid groundGrid(const glm::dvec3& eye, double lo, double hi, uint32_t n) {
    Grid g;
    g.gbuffer.position = metrics::ImageF(n, n, 4);
    g.gbuffer.geoNormal = metrics::ImageF(n, n, 3);
    for (uint32_t j = 0; j < n; ++j) {
        for (uint32_t i = 0; i < n; ++i) {
            const glm::dvec3 w(lo + (hi - lo) * (i + 0.5) / n, 0.0, lo + (hi - lo) * (j + 0.5) / n);
            const glm::vec3 rel(w - eye);
            float* p = g.gbuffer.position.pixel(i, j);
            p[0] = rel.x, p[1] = rel.y, p[2] = rel.z, p[3] = glm::length(rel);
            g.gbuffer.geoNormal.at(i, j, 1) = 1.0f;
            g.world.push_back(eye + glm::dvec3(rel));
        }
    }
    return g;
}

// Checks every ground sample: the oracle agrees with `inside` (> 0 shadowed, < 0 lit; its
// magnitude is the distance from the shadow's boundary in the ground plane) wherever it does
// not exclude, and excludes only within `band` of the boundary.
void expectAgreement(const ClosedFormFrame& f, const Grid& g,
                     const std::function<double(const glm::dvec3&)>& inside,
                     const std::function<double(const glm::dvec3&)>& band, size_t minShadowed) {
    size_t wrong = 0, strayExclusions = 0, shadowed = 0;
    for (uint32_t j = 0; j < f.height; ++j) {
        for (uint32_t i = 0; i < f.width; ++i) {
            const glm::dvec3& w = g.world[size_t(j) * f.width + i];
            const double m = inside(w);
            const Verdict v = f.at(i, j);
            if (isExcluded(v)) {
                strayExclusions += std::abs(m) > band(w);
                continue;
            }
            shadowed += isShadowed(v);
            wrong += isShadowed(v) != (m > 0.0);
        }
    }
    EXPECT_EQ(wrong, 0u);
    EXPECT_EQ(strayExclusions, 0u);
    EXPECT_GE(shadowed, minShadowed);
}

}  // namespace

TEST(ClosedFormGeometry, DistancesAndIntersections) {
    using glm::dvec3;
    EXPECT_DOUBLE_EQ(segmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {0.5, -1, 1}, {0.5, 1, 1}), 1.0);
    EXPECT_DOUBLE_EQ(segmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {0.2, 0, 2}, {0.8, 0, 2}), 2.0);
    EXPECT_DOUBLE_EQ(segmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 1, 0}),
                     std::sqrt(2.0));
    const dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 0, 1);
    EXPECT_DOUBLE_EQ(pointTriangleDistance({0.2, 0.5, 0.2}, a, b, c), 0.5);
    EXPECT_DOUBLE_EQ(pointTriangleDistance({-1, 0, 0}, a, b, c), 1.0);
    EXPECT_NEAR(pointTriangleDistance({1, 0, 1}, a, b, c), std::sqrt(0.5), 1e-15);
    EXPECT_TRUE(rayHitsTriangle({0.2, -1, 0.2}, {0, 1, 0}, 0.0, 10.0, a, b, c));
    EXPECT_FALSE(rayHitsTriangle({0.8, -1, 0.8}, {0, 1, 0}, 0.0, 10.0, a, b, c));
    EXPECT_FALSE(rayHitsTriangle({0.2, -1, 0.2}, {0, 1, 0}, 1.5, 10.0, a, b, c));
    EXPECT_FALSE(rayHitsTriangle({0.2, -1, 0.2}, {0, 1, 0}, 0.0, 0.5, a, b, c));
}

TEST(ClosedFormGeometry, SolidsAreConvexAndKnowTheirSilhouettes) {
    scene::Mesh box;
    addBox(box, {0, 0, 0}, {1, 2, 3});
    ConvexSolid solid(box, glm::dvec3(0.0));
    EXPECT_EQ(solid.triangleCount(), 12u);
    solid.setLight(false, glm::normalize(glm::dvec3(0.3, 0.8, 0.5)));
    EXPECT_EQ(solid.silhouetteEdgeCount(), 6u) << "a box seen obliquely has a hexagonal outline";
    solid.setLight(true, glm::dvec3(0.5, 10.0, 1.5));  // above the top face's middle
    EXPECT_EQ(solid.silhouetteEdgeCount(), 4u);
    ConvexSolid square(unitSquareAtHeightOne(), glm::dvec3(0.0));
    square.setLight(false, glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_EQ(square.silhouetteEdgeCount(), 4u) << "its border, not its diagonal";
    scene::Mesh sphere;
    addSphere(sphere, {0, 1, 0}, 0.5f, 48, 24);
    ConvexSolid ball(sphere, glm::dvec3(0.0));
    EXPECT_EQ(ball.triangleCount(), size_t(48 * 24 * 2 - 2 * 48)) << "pole triangles dropped";
    ball.setLight(false, glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_EQ(ball.silhouetteEdgeCount(), 48u) << "the equator";
    scene::Mesh two;
    addBox(two, {0, 0, 0}, {1, 1, 1});
    addBox(two, {2, 0, 0}, {3, 1, 1});
    EXPECT_THROW(ConvexSolid(two, glm::dvec3(0.0)), std::invalid_argument);
}

TEST(ClosedForm, SquareShadowIsTheSquareMovedAlongTheLight) {
    const scene::Scene s = groundAnd(unitSquareAtHeightOne());
    const glm::dvec3 eye(0.3, 4.0, 5.0);
    const Grid g = groundGrid(eye, -3.0123, 2.9871, 241);
    for (glm::dvec3 toLight : {glm::dvec3(0, 1, 0), glm::dvec3(0.4, 1, 0.25),
                               glm::dvec3(-1.2, 1, 0.5), glm::dvec3(0.3, 1, -1.6)}) {
        SCOPED_TRACE(toLight.x);
        const render::FrameView view = viewFrom(eye, sun(toLight), 241, 241);
        ClosedFormOracle oracle(s, view);
        const glm::dvec3 l = glm::normalize(toLight);
        auto inside = [&](const glm::dvec3& w) {
            const glm::dvec3 q = w + l / l.y;  // where the ray crosses y = 1
            return 0.5 - std::max(std::abs(q.x), std::abs(q.z));
        };
        auto band = [&](const glm::dvec3& w) { return 2.0 * oracle.delta(w - eye) / l.y; };
        expectAgreement(oracle.evaluate(g.gbuffer, 1), g, inside, band, 300);
    }
}

TEST(ClosedForm, BoxShadowIsTheHullOfItsProjectedCorners) {
    scene::Mesh box;
    const double turn = 0.7;
    const glm::dvec3 a = 0.6 * glm::normalize(glm::dvec3(std::cos(turn), 0.3, -std::sin(turn)));
    const glm::dvec3 b = 0.35 * glm::normalize(glm::cross(glm::dvec3(0.2, 0.1, 1.0), a));
    const glm::dvec3 c = 0.25 * glm::normalize(glm::cross(a, b));
    addOrientedBox(box, {0.2, 1.0, -0.1}, a, b, c);
    const std::vector<glm::vec3> corners = box.positions;
    const scene::Scene s = groundAnd(box);
    const glm::dvec3 eye(0.5, 4.5, 4.0);
    const Grid g = groundGrid(eye, -3.0123, 2.9871, 241);
    for (glm::dvec3 toLight : {glm::dvec3(0.2, 1, 0.1), glm::dvec3(-0.9, 1, 0.6)}) {
        SCOPED_TRACE(toLight.x);
        const glm::dvec3 l = glm::normalize(toLight);
        // The hull of the corners moved along the light onto y = 0 (monotone chain).
        std::vector<glm::dvec2> pts;
        for (const glm::vec3& p : corners) {
            const glm::dvec3 q = glm::dvec3(p) - l * (double(p.y) / l.y);
            pts.emplace_back(q.x, q.z);
        }
        std::sort(pts.begin(), pts.end(), [](const auto& u, const auto& v) {
            return u.x < v.x || (u.x == v.x && u.y < v.y);
        });
        auto cross = [](glm::dvec2 o, glm::dvec2 u, glm::dvec2 v) {
            return (u.x - o.x) * (v.y - o.y) - (u.y - o.y) * (v.x - o.x);
        };
        std::vector<glm::dvec2> hull;
        for (int pass = 0; pass < 2; ++pass) {
            const size_t base = hull.size();
            for (const glm::dvec2& p : pts) {
                while (hull.size() >= base + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0)
                    hull.pop_back();
                hull.push_back(p);
            }
            hull.pop_back();
            std::reverse(pts.begin(), pts.end());
        }
        auto inside = [&](const glm::dvec3& w) {  // counter-clockwise hull: signed distance
            double m = 1e30;
            for (size_t i = 0; i < hull.size(); ++i) {
                const glm::dvec2 u = hull[i], v = hull[(i + 1) % hull.size()];
                m = std::min(m, cross(u, v, {w.x, w.z}) / glm::length(v - u));
            }
            return m;
        };
        const render::FrameView view = viewFrom(eye, sun(toLight), 241, 241);
        ClosedFormOracle oracle(s, view);
        auto band = [&](const glm::dvec3& w) { return 2.0 * oracle.delta(w - eye) / l.y; };
        expectAgreement(oracle.evaluate(g.gbuffer, 1), g, inside, band, 300);
    }
}

TEST(ClosedForm, TessellatedSphereShadowLiesBetweenItsInscribedAndCircumscribedSpheres) {
    const int segments = 48, rings = 24;
    const float r = 0.6f;
    const glm::dvec3 centre(0.0, 1.4, 0.0);
    scene::Mesh sphere;
    addSphere(sphere, glm::vec3(centre), r, segments, rings);
    const scene::Scene s = groundAnd(sphere);
    // Every face's circumcircle has an angular radius of at most a (analytic_test.cpp): the
    // polyhedron holds the sphere of radius r cos(a).
    const double inner = r * std::cos(std::hypot(kPi / segments, kPi / (2.0 * rings)));
    const glm::dvec3 eye(0.0, 5.0, 3.0);
    const Grid g = groundGrid(eye, -2.5123, 2.4871, 201);
    for (glm::dvec3 toLight : {glm::dvec3(0, 1, 0), glm::dvec3(0.7, 1, -0.3)}) {
        const glm::dvec3 l = glm::normalize(toLight);
        const render::FrameView view = viewFrom(eye, sun(toLight), 201, 201);
        ClosedFormOracle oracle(s, view);
        const ClosedFormFrame f = oracle.evaluate(g.gbuffer, 1);
        size_t wrong = 0, stray = 0, shadowed = 0;
        for (size_t i = 0; i < g.world.size(); ++i) {
            const double d = glm::length(glm::cross(centre - g.world[i], l));
            const double delta = oracle.delta(g.world[i] - eye);
            const Verdict v = f.verdicts[i];
            shadowed += isShadowed(v);
            if (isExcluded(v)) stray += d < inner - delta || d > r + delta;
            if (d < inner - delta) wrong += v != Verdict::Occluded;
            if (d > r + delta) wrong += v != Verdict::Lit;
        }
        EXPECT_EQ(wrong, 0u) << toLight.x;
        EXPECT_EQ(stray, 0u) << toLight.x;
        EXPECT_GT(shadowed, 1000u) << toLight.x;
    }
}

TEST(ClosedForm, SpotShadowIsTheCentralProjectionAndTheConeShadows) {
    const scene::Scene s = groundAnd(unitSquareAtHeightOne());
    view::Light spot;
    spot.type = view::LightType::Spot;
    spot.position = {0.75, 5.0, -0.5};
    spot.direction = {0.0f, -1.0f, 0.0f};
    spot.coneAngle = 0.55f;
    const glm::dvec3 eye(0.3, 6.0, 5.0);
    const Grid g = groundGrid(eye, -4.0123, 3.9871, 241);
    const render::FrameView view = viewFrom(eye, spot, 241, 241);
    ClosedFormOracle oracle(s, view);
    const ClosedFormFrame f = oracle.evaluate(g.gbuffer, 1);
    auto toLight = [&](const glm::dvec3& w) { return glm::normalize(spot.position - w); };
    auto inside = [&](const glm::dvec3& w) {
        const glm::dvec3 q = w + (spot.position - w) / spot.position.y;  // the crossing of y = 1
        const double square = 0.5 - std::max(std::abs(q.x), std::abs(q.z));
        // Outside the cone (angle to the axis above 0.55): shadowed, by the distance to it.
        const double angle = std::acos(toLight(w).y);
        const double cone = glm::length(spot.position - w) * (angle - spot.coneAngle);
        return std::max(square, cone);
    };
    auto band = [&](const glm::dvec3& w) { return 2.0 * oracle.delta(w - eye) / toLight(w).y; };
    expectAgreement(f, g, inside, band, 1000);
    EXPECT_GT(f.count(Verdict::RuleShadowed), 1000u) << "the grid reaches beyond the cone";
    EXPECT_GT(f.count(Verdict::Occluded), 500u);
}

TEST(ClosedForm, RulesAndExclusionsOfSingleSamples) {
    scene::Mesh box;
    addBox(box, {1, 0, 1}, {2, 1, 2});  // standing on the ground
    scene::Scene s = groundAnd(unitSquareAtHeightOne());
    s.meshes.push_back(box);
    const glm::dvec3 eye(0.5, 5.0, 6.0);
    const glm::dvec3 toLight = glm::normalize(glm::dvec3(0.5, 1.0, 0.0));
    auto one = [&](glm::dvec3 world, glm::vec3 normal) {
        shadow::HostGBuffer g;
        g.position = metrics::ImageF(1, 1, 4);
        g.geoNormal = metrics::ImageF(1, 1, 3);
        const glm::vec3 rel(world - eye);
        for (int c = 0; c < 3; ++c) {
            g.position.at(0, 0, uint32_t(c)) = rel[c];
            g.geoNormal.at(0, 0, uint32_t(c)) = normal[c];
        }
        g.position.at(0, 0, 3) = glm::length(rel);
        // A one-pixel view as narrow as a pixel of a 1000-pixel-high image.
        const render::FrameView view = viewFrom(eye, sun(toLight), 1, 1, 0.8f / 1000.0f);
        return ClosedFormOracle(s, view).evaluate(g, 1).at(0, 0);
    };
    EXPECT_EQ(one({-2.0, 0.0, 0.0}, {0, 1, 0}), Verdict::Lit);
    EXPECT_EQ(one({0.1, 1.0, 0.2}, {0, 1, 0}), Verdict::Lit) << "its own square is ignored";
    EXPECT_EQ(one({-0.5, 0.0, 0.0}, {0, 1, 0}), Verdict::Occluded) << "under the square";
    EXPECT_EQ(one({1.5, 0.5, 1.0}, {0, 0, 1}), Verdict::Grazing) << "the box's side, N.L = 0";
    EXPECT_EQ(one({1.0, 0.5, 1.5}, {-1, 0, 0}), Verdict::RuleShadowed) << "facing away";
    EXPECT_EQ(one({1.5, 1.0, 1.5}, {0, 1, 0}), Verdict::Lit) << "the box's top";
    // On the shadow's boundary: the ray from (x, 0, 0) crosses y = 1 at x + 0.5.
    EXPECT_EQ(one({-1.0, 0.0, 0.0}, {0, 1, 0}), Verdict::NearBoundary);
    EXPECT_EQ(one({-1.0 + 1e-5, 0.0, 0.0}, {0, 1, 0}), Verdict::NearBoundary) << "within delta";
    EXPECT_EQ(one({-1.0 + 1e-2, 0.0, 0.0}, {0, 1, 0}), Verdict::Occluded) << "beyond delta";
    // Touching the box's side from outside: the contact is within delta of the box.
    EXPECT_EQ(one({0.9995, 0.0, 1.5}, {0, 1, 0}), Verdict::NearBoundary);
    // Closer still, within onSurfaceTolerance of the box's bottom, which lies on the ground with
    // the same normal: which solid the sample is on is not known.
    EXPECT_EQ(one({0.99999, 0.0, 1.5}, {0, 1, 0}), Verdict::Contact);
    EXPECT_EQ(one({-2.0, 0.0, 0.0}, {0.6f, 0.8f, 0}), Verdict::OffSurface) << "another normal";
    EXPECT_EQ(one({-2.0, 0.01, 0.0}, {0, 1, 0}), Verdict::OffSurface) << "above the ground";
}

// The crease levels the GPU's rounding may give: creaseLevel's own, and a second one only where a
// cut lies on a 1/64 step. Camera at the origin, the ground y = -2 below it, a wall z = -5.1
// facing it; a ground sample at z = -5 whose half-axis of length L points at the wall crosses
// its plane at t = 0.1 / L of the half.
TEST(ClosedForm, CreaseLevelCandidatesTieOnlyOnAStep) {
    const glm::vec3 p(0.0f, -2.0f, -5.0f), n(0, 1, 0), q(0.0f, -1.9f, -5.1f), nq(0, 0, 1);
    auto candidates = [&](float len) {
        return creaseLevelCandidates(p, n, {0.0f, 0.0f, -len}, true, q, nq);
    };
    const float between = 0.1f * 64.0f / 20.5f;  // t * 64 = 20.5: level 20, no tie
    EXPECT_EQ(candidates(between), std::vector<int>{20});
    EXPECT_EQ(candidates(between).front(),
              shadow::creaseLevel(p, n, {0, 0, -between}, true, q, nq));
    std::vector<int> tie = candidates(0.1f * 64.0f / 20.0f);  // t * 64 = 20 up to rounding
    std::sort(tie.begin(), tie.end());
    EXPECT_EQ(tie, (std::vector<int>{19, 20}));
    EXPECT_EQ(creaseLevelCandidates(p, n, {0, 0, -0.3f}, false, p, n),
              std::vector<int>{shadow::kCreaseSteps})
        << "no neighbour: nothing cut";
    EXPECT_EQ(creaseLevelCandidates(p, n, {0, 0, -0.3f}, true, {0.0f, -2.0f, -5.3f}, n),
              std::vector<int>{shadow::kCreaseSteps})
        << "a neighbour on the plane continues it";
}

// 32 spp: sampling.h's footprint samples of a camera looking down at the square over the ground
// (the G-buffer is the exact ray-plane intersection at each pixel centre), each against the
// square moved along the light.
TEST(ClosedForm, FootprintSamplesMatchTheMovedSquare) {
    const scene::Scene s = groundAnd(unitSquareAtHeightOne());
    const glm::dvec3 l = glm::normalize(glm::dvec3(0.4, 1.0, -0.3));
    const uint32_t w = 64, h = 48;
    view::Camera cam;
    cam.position = {0.25, 5.0, 1.0};
    cam.forward = glm::normalize(glm::vec3(-0.5f, -5.0f, -1.0f));
    const render::FrameView view = render::FrameView::make(cam, sun(l), glm::dvec3(0.0), w, h);
    const glm::mat4 inv = glm::inverse(view.viewProj);
    shadow::HostGBuffer g;
    g.position = metrics::ImageF(w, h, 4);
    g.geoNormal = metrics::ImageF(w, h, 3);
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const glm::vec3 d =
                shadow::pixelCornerDirection(inv, glm::vec2(x + 0.5f, y + 0.5f), glm::vec2(w, h));
            const glm::vec3 p(glm::dvec3(d) * (-cam.position.y / double(d.y)));
            for (int c = 0; c < 3; ++c) g.position.at(x, y, uint32_t(c)) = p[c];
            g.position.at(x, y, 3) = glm::dot(p, cam.forward);
            g.geoNormal.at(x, y, 1) = 1.0f;
        }
    }
    ClosedFormOracle oracle(s, view);
    const ClosedFormFrame f = oracle.evaluate(g, 32);
    size_t wrong = 0, stray = 0, shadowed = 0, partial = 0;
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const glm::vec3 p(g.position.at(x, y, 0), g.position.at(x, y, 1),
                              g.position.at(x, y, 2));
            const glm::vec2 px(x, y), size(w, h);
            glm::vec3 o, u, v;
            shadow::pixelFootprint(p, {0, 1, 0}, shadow::pixelCornerDirection(inv, px, size),
                                   shadow::pixelCornerDirection(inv, px + glm::vec2(1, 0), size),
                                   shadow::pixelCornerDirection(inv, px + glm::vec2(0, 1), size), o,
                                   u, v);
            const double band = 2.0 * oracle.delta(glm::dvec3(p)) / l.y;
            int bits = 0;
            for (int k = 0; k < 32; ++k) {
                const glm::dvec3 q = cam.position + glm::dvec3(shadow::footprintSample(o, u, v, k));
                const glm::dvec3 c = q + l * ((1.0 - q.y) / l.y);  // the crossing of y = 1
                const double m = 0.5 - std::max(std::abs(c.x), std::abs(c.z));
                const Verdict verdict = f.at(x, y, k);
                if (isExcluded(verdict)) {
                    stray += std::abs(m) > band;
                    continue;
                }
                wrong += isShadowed(verdict) != (m > 0.0);
                bits += isShadowed(verdict);
            }
            shadowed += size_t(bits);
            partial += bits > 0 && bits < 32;
        }
    }
    EXPECT_EQ(wrong, 0u);
    EXPECT_EQ(stray, 0u);
    EXPECT_GT(shadowed, 32u * 50u);
    EXPECT_GT(partial, 20u) << "the shadow's edges cross pixels";
}

}  // namespace shadowlab::test
