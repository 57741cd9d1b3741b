// The same-samples tracer against closed forms: receiver grids on a ground plane (hand-built
// G-buffers, no GPU) under analytic occluders, plus the epsilon, facing and spot-cone rules.

#include <cmath>

#include <gtest/gtest.h>

#include "framework/shadow/sampling.h"
#include "tests/reference/reference_scenes.h"

namespace shadowlab::test {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kDeg = float(kPi / 180.0);

struct ShadowStats {
    size_t count = 0;
    glm::dvec2 centroid{0.0};  // x, z of the shadowed cell centres
};

ShadowStats shadowStats(const reference::SameSamplesResult& r, double x0, double z0, double cell) {
    ShadowStats s;
    for (uint32_t j = 0; j < r.visibility.height; ++j) {
        for (uint32_t i = 0; i < r.visibility.width; ++i) {
            if (r.visibility.at(i, j) != 0.0f) continue;
            ++s.count;
            s.centroid += glm::dvec2(x0 + (i + 0.5) * cell, z0 + (j + 0.5) * cell);
        }
    }
    if (s.count) s.centroid /= double(s.count);
    return s;
}

// A unit square at height 1 (x, z in [-0.5, 0.5]) over a 20 x 20 ground plane.
scene::Scene squareOverPlane() {
    scene::Scene s = emptyScene("square-over-plane");
    addMesh(s, groundMesh(10.0f));
    scene::Mesh sq;
    sq.name = "square";
    addQuad(sq, {-0.5f, 1, -0.5f}, {-0.5f, 1, 0.5f}, {0.5f, 1, 0.5f}, {0.5f, 1, -0.5f});
    addMesh(s, std::move(sq));
    return s;
}

// Shadow of the square under sunFrom(theta, phi) on y = 0, checked sample by sample, by area
// and by centroid. `shift` translates the whole set-up (scene origin and camera) in world space.
void checkSquareShadow(float theta, float phi, const glm::dvec3& shift = glm::dvec3(0.0)) {
    scene::Scene s = squareOverPlane();
    s.origin = shift;
    reference::EmbreeScene es(s);
    const double cell = 0.02, x0 = -3.0, z0 = -3.0;
    const uint32_t n = 300;
    const glm::dvec3 camera = shift + glm::dvec3(0.3, 4.0, 5.0);
    reference::HostGBuffer g = planeGrid(camera, shift.x + x0, shift.z + z0, shift.y, n, n, cell);
    render::FrameView view = lookAtView(s, camera, shift, sunFrom(theta, phi), n, n);
    reference::SameSamplesResult r = reference::traceSameSamples(es, g, view, 1);

    // Closed form: the square translated by -h tan(theta) (cos phi, sin phi), h = 1.
    const glm::dvec2 offset = -std::tan(double(theta)) * glm::dvec2(std::cos(phi), std::sin(phi));
    size_t wrong = 0;
    for (uint32_t j = 0; j < n; ++j) {
        for (uint32_t i = 0; i < n; ++i) {
            glm::dvec2 q = glm::dvec2(x0 + (i + 0.5) * cell, z0 + (j + 0.5) * cell) - offset;
            double inside = 0.5 - std::max(std::abs(q.x), std::abs(q.y));  // > 0 inside
            bool shadowed = r.visibility.at(i, j) == 0.0f;
            // Samples within 1e-3 of the edge may go either way (epsilon, rounding).
            if (std::abs(inside) > 1e-3 && shadowed != (inside > 0)) ++wrong;
        }
    }
    EXPECT_EQ(wrong, 0u) << "theta " << theta / kDeg << " phi " << phi / kDeg;
    ShadowStats st = shadowStats(r, x0, z0, cell);
    // Area: a sample is wrong only where its cell straddles the edge: perimeter * cell.
    EXPECT_NEAR(double(st.count) * cell * cell, 1.0, 4.0 * cell);
    EXPECT_NEAR(st.centroid.x, offset.x, cell);
    EXPECT_NEAR(st.centroid.y, offset.y, cell);
}

}  // namespace

TEST(ReferenceAnalytic, SquareShadowMatchesClosedFormAtSeveralAngles) {
    checkSquareShadow(0.0f, 0.0f);
    for (float theta : {30.0f, 60.0f})
        for (float phi : {0.0f, 37.0f, 110.0f, 225.0f}) checkSquareShadow(theta * kDeg, phi * kDeg);
}

TEST(ReferenceAnalytic, SquareShadowFarFromTheOrigin) {
    // Scene origin 1e5 away: local coordinates stay small, camera-relative samples stay small.
    checkSquareShadow(30.0f * kDeg, 37.0f * kDeg, glm::dvec3(1e5, -3e4, 1e5));
}

TEST(ReferenceAnalytic, SphereShadowAreaIsPiRSquaredOverCosTheta) {
    scene::Scene s = emptyScene("sphere-over-plane");
    addMesh(s, groundMesh(10.0f));
    const float r = 0.5f, h = 1.5f;
    const int segments = 96, rings = 48;
    scene::Mesh sphere;
    addSphere(sphere, {0, h, 0}, r, segments, rings);
    addMesh(s, std::move(sphere));
    reference::EmbreeScene es(s);
    // Tessellation deficit: every face's vertices are on the sphere and its circumcircle has an
    // angular radius of at most a = hypot(pi / segments, pi / (2 rings)) (half the quad's
    // diagonal), so the polytope contains the sphere of radius r cos(a): the shadow area lies in
    // [cos^2(a), 1] * pi r^2 / cos(theta) (a relative deficit of at most 0.21 % here).
    const double a = std::hypot(kPi / segments, kPi / (2.0 * rings));
    const double deficit = 1.0 - std::cos(a) * std::cos(a);
    const double cell = 0.01, x0 = -4.0, z0 = -4.0;
    const uint32_t n = 800;
    const glm::dvec3 camera(0.0, 6.0, 4.0);
    reference::HostGBuffer g = planeGrid(camera, x0, z0, 0.0, n, n, cell);
    for (float thetaDeg : {0.0f, 30.0f, 60.0f}) {
        const float theta = thetaDeg * kDeg, phi = 45.0f * kDeg;
        render::FrameView view = lookAtView(s, camera, glm::dvec3(0.0), sunFrom(theta, phi), n, n);
        ShadowStats st = shadowStats(reference::traceSameSamples(es, g, view, 1), x0, z0, cell);
        const double exact = kPi * r * r / std::cos(theta);
        // Ellipse with semi-axes r / cos(theta), r: perimeter < 2 pi * (larger semi-axis).
        const double perimeter = 2.0 * kPi * r / std::cos(theta);
        const double area = double(st.count) * cell * cell;
        EXPECT_LE(area, exact * (1.0 + 1e-9) + perimeter * cell) << thetaDeg;
        EXPECT_GE(area, exact * (1.0 - deficit) - perimeter * cell) << thetaDeg;
        const glm::dvec2 centre =
            -double(h) * std::tan(double(theta)) * glm::dvec2(std::cos(phi), std::sin(phi));
        EXPECT_NEAR(st.centroid.x, centre.x, cell) << thetaDeg;
        EXPECT_NEAR(st.centroid.y, centre.y, cell) << thetaDeg;
    }
}

namespace {

// One sample at world position `world` with normal `ng`; returns its visibility (1 spp).
float visibilityAt(const scene::Scene& s, const view::Light& light, const glm::dvec3& world,
                   const glm::vec3& ng, const glm::dvec3& camera) {
    reference::EmbreeScene es(s);
    reference::HostGBuffer g;
    g.width = g.height = 1;
    glm::vec3 rel(world - camera);
    g.position = {glm::vec4(rel, 1.0f)};
    g.geoNormal = {ng};
    render::FrameView view = lookAtView(s, camera, world, light, 1, 1);
    return reference::traceSameSamples(es, g, view, 1).visibility.at(0, 0);
}

}  // namespace

TEST(ReferenceAnalytic, SpotConeAndFacingRulesShadowSamples) {
    scene::Scene s = emptyScene("ground");
    addMesh(s, groundMesh(10.0f));
    view::Light spot;
    spot.type = view::LightType::Spot;
    spot.position = {0.0, 5.0, 0.0};
    spot.direction = {0.0f, -1.0f, 0.0f};
    spot.coneAngle = 0.3f;
    const glm::dvec3 cam(0.0, 3.0, 6.0);
    // atan(0.5 / 5) = 0.0997 < 0.3 inside; atan(3 / 5) = 0.54 > 0.3 outside.
    EXPECT_EQ(visibilityAt(s, spot, {0.5, 0.0, 0.0}, {0, 1, 0}, cam), 1.0f);
    EXPECT_EQ(visibilityAt(s, spot, {3.0, 0.0, 0.0}, {0, 1, 0}, cam), 0.0f);
    // Facing away from the light: shadowed without a ray (nothing else could shadow it).
    EXPECT_EQ(visibilityAt(s, spot, {0.5, 0.0, 0.0}, {0, -1, 0}, cam), 0.0f);
    view::Light sun = sunFrom(20.0f * kDeg, 0.0f);
    EXPECT_EQ(visibilityAt(s, sun, {1.0, 0.0, 1.0}, {0, 1, 0}, cam), 1.0f);
    EXPECT_EQ(visibilityAt(s, sun, {1.0, 0.0, 1.0}, {0, -1, 0}, cam), 0.0f);
    // Exactly perpendicular to the light (N.L = 0) counts as not facing.
    view::Light grazing = sun;
    grazing.direction = {-1.0f, 0.0f, 0.0f};
    EXPECT_EQ(visibilityAt(s, grazing, {1.0, 0.0, 1.0}, {0, 1, 0}, cam), 0.0f);
}

TEST(ReferenceAnalytic, SampleOnTheOccluderSurfaceIsLit) {
    // The epsilon must lift a sample lying exactly on a surface off it: the top of a box (a
    // closed mesh) and of a single-sided square, at several light angles, near and far from
    // the origin, both as a shifted Scene::origin and as large local coordinates.
    for (int variant = 0; variant < 3; ++variant) {
        const glm::dvec3 shift = variant == 0 ? glm::dvec3(0.0) : glm::dvec3(1e5, 1e5, -1e5);
        scene::Scene s = squareOverPlane();
        scene::Mesh box;
        addBox(box, {2, 0, 2}, {3, 1.25f, 3});
        addMesh(s, std::move(box));
        if (variant == 1) s.origin = shift;
        if (variant == 2)
            for (auto& m : s.meshes)
                for (auto& p : m.positions) p += glm::vec3(shift);
        const glm::dvec3 cam = shift + glm::dvec3(1.0, 4.0, 6.0);
        for (float theta : {0.0f, 45.0f, 80.0f}) {
            view::Light sun = sunFrom(theta * kDeg, 200.0f * kDeg);
            EXPECT_EQ(visibilityAt(s, sun, shift + glm::dvec3(0.1, 1.0, 0.2), {0, 1, 0}, cam), 1.0f)
                << "square, variant " << variant << " theta " << theta;
            EXPECT_EQ(visibilityAt(s, sun, shift + glm::dvec3(2.3, 1.25, 2.6), {0, 1, 0}, cam),
                      1.0f)
                << "box, variant " << variant << " theta " << theta;
            // Below the square: its own shadow (the ground under it, away from the edges).
            if (theta == 0.0f) {
                EXPECT_EQ(visibilityAt(s, sun, shift + glm::dvec3(0.1, 0.0, 0.2), {0, 1, 0}, cam),
                          0.0f)
                    << "variant " << variant;
            }
        }
    }
}

TEST(ReferenceAnalytic, EmptyPixelsAreLitAndBadInputsAreRefused) {
    scene::Scene s = squareOverPlane();
    reference::EmbreeScene es(s);
    reference::HostGBuffer g;
    g.width = 2;
    g.height = 1;
    g.position = {glm::vec4(0.0f), glm::vec4(1.0f, 2.0f, 3.0f, -1.0f)};
    g.geoNormal = {glm::vec3(0, 1, 0), glm::vec3(0, 1, 0)};
    render::FrameView view = lookAtView(s, {0, 4, 4}, {0, 0, 0}, sunFrom(0.0f, 0.0f), 2, 1);
    auto r = reference::traceSameSamples(es, g, view, 32);
    EXPECT_EQ(r.visibility.at(0, 0), 1.0f);
    EXPECT_EQ(r.visibility.at(1, 0), 1.0f);
    EXPECT_EQ(r.masks, (std::vector<uint32_t>{0u, 0u}));
    EXPECT_THROW(reference::traceSameSamples(es, g, view, 4), std::invalid_argument);
    render::FrameView wrong = lookAtView(s, {0, 4, 4}, {0, 0, 0}, sunFrom(0.0f, 0.0f), 3, 1);
    EXPECT_THROW(reference::traceSameSamples(es, g, wrong, 1), std::invalid_argument);
    EXPECT_THROW(reference::traceTruth(es, view, 0), std::invalid_argument);
    EXPECT_THROW(reference::traceTruth(es, view, 257), std::invalid_argument);
}

}  // namespace shadowlab::test
