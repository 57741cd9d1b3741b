#include "tests/shadow/closed_form_scenes.h"

#include "tests/render/test_scenes.h"

namespace shadowlab::test {

namespace {

// Big enough that the ground fills every view below (no empty pixel: the tests check).
constexpr float kGroundHalf = 60.0f;

ClosedFormScene base(const char* name, glm::dvec3 eye, glm::dvec3 target) {
    ClosedFormScene c;
    c.name = name;
    c.scene.name = name;
    c.scene.materials.push_back(scene::defaultMaterial());
    scene::Mesh ground;
    ground.name = "ground";
    const float g = kGroundHalf;
    addQuad(ground, {-g, 0, -g}, {-g, 0, g}, {g, 0, g}, {g, 0, -g});
    c.scene.meshes.push_back(std::move(ground));
    c.camera.position = eye;
    c.camera.forward = glm::normalize(glm::vec3(target - eye));
    c.camera.nearPlane = 0.1f;
    c.camera.farPlane = 100.0f;
    return c;
}

view::Light sunAlong(glm::dvec3 travel) {
    view::Light l;
    l.type = view::LightType::Directional;
    l.direction = glm::normalize(glm::vec3(travel));
    return l;
}

view::Light spotAt(glm::dvec3 position, glm::dvec3 target, float cone) {
    view::Light l;
    l.type = view::LightType::Spot;
    l.position = position;
    l.direction = glm::normalize(glm::vec3(target - position));
    l.coneAngle = cone;
    return l;
}

// A bar from a to b of square cross-section `thickness`, one mesh.
scene::Mesh bar(const char* name, glm::dvec3 a, glm::dvec3 b, double thickness) {
    scene::Mesh m;
    m.name = name;
    const glm::dvec3 along = 0.5 * (b - a);
    const glm::dvec3 side =
        0.5 * thickness * glm::normalize(glm::cross(glm::dvec3(0.0, 1.0, 0.0), along));
    const glm::dvec3 third = 0.5 * thickness * glm::normalize(glm::cross(along, side));
    addOrientedBox(m, 0.5 * (a + b), along, side, third);
    return m;
}

}  // namespace

ClosedFormScene squareAndBoxScene() {
    ClosedFormScene c = base("square-and-box", {3.5, 4.75, 5.5}, {0.0, 0.25, 0.0});
    scene::Mesh square;
    square.name = "square";
    const glm::dvec3 centre(-1.0, 1.2, 0.5);
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.25, 1.0, -0.35));
    const glm::dvec3 u = 0.55 * glm::normalize(glm::cross(n, glm::dvec3(0.3, 0.0, 1.0)));
    const glm::dvec3 v = glm::cross(n, u);  // |v| = |u|, and u x v along n: the normal faces up
    addQuad(square, glm::vec3(centre - u - v), glm::vec3(centre + u - v), glm::vec3(centre + u + v),
            glm::vec3(centre - u + v));
    c.scene.meshes.push_back(std::move(square));
    scene::Mesh box;
    box.name = "box";
    const double turn = 0.52;  // about the vertical, radians
    const glm::dvec3 a = 0.4 * glm::dvec3(std::cos(turn), 0.0, -std::sin(turn));
    const glm::dvec3 b(0.0, 0.45, 0.0);
    const glm::dvec3 z = 0.3 * glm::dvec3(std::sin(turn), 0.0, std::cos(turn));  // a x b along z
    addOrientedBox(box, {1.0, 0.45, -0.4}, a, b, z);  // its bottom at y = 0: on the ground
    c.scene.meshes.push_back(std::move(box));
    c.sun = sunAlong({0.6, -0.7, -0.1});
    c.spot = spotAt({-2.5, 6.0, -1.5}, {0.5, 0.0, 0.25}, 0.42f);
    return c;
}

ClosedFormScene thinBarsScene() {
    ClosedFormScene c = base("thin-bars", {3.0, 5.0, 5.25}, {0.0, 0.3, 0.0});
    // A pixel spans about 0.06 at the bars' distance at 160x90.
    c.scene.meshes.push_back(bar("bar", {-2.25, 0.5, 0.75}, {2.0, 0.875, -1.25}, 0.06));
    c.scene.meshes.push_back(bar("thin-bar", {-1.75, 0.3, -1.5}, {2.25, 0.45, 1.0}, 0.02));
    c.sun = sunAlong({0.35, -0.8, 0.5});
    c.spot = spotAt({-1.5, 5.0, -2.0}, {0.25, 0.0, 0.0}, 0.5f);
    return c;
}

ClosedFormScene sphereScene() {
    ClosedFormScene c = base("sphere", {3.0, 4.5, 5.0}, {0.25, 0.5, 0.0});
    scene::Mesh sphere;
    sphere.name = "sphere";
    addSphere(sphere, {0.0f, 1.0f, 0.0f}, 0.7f, 48, 24);
    c.scene.meshes.push_back(std::move(sphere));
    c.sun = sunAlong({0.3, -0.75, 0.55});
    c.spot = spotAt({-2.0, 5.5, -1.75}, {0.5, 0.0, 0.5}, 0.4f);
    return c;
}

}  // namespace shadowlab::test
