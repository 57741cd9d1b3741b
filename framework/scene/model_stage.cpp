#include "framework/scene/model_stage.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace shadowlab::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;

double radians(double degrees) {
    return degrees * kPi / 180.0;
}

// frameCamera()'s raised diagonal: azimuth 45 degrees, about 30 degrees down.
const glm::dvec3 kViewDirection = glm::normalize(glm::dvec3(-1.0, -0.8, -1.0));

// Per axis of the image plane, the tightest placement: with p's coordinates x (along the axis)
// and z (along forward) about the reference point, a camera offset `a` along the axis and `d`
// back along forward sees p when |x - a| <= t (z + d), i.e. P <= a + t d and a - t d <= Q for
// P = max(x - t z), Q = min(x + t z); the least d is (P - Q) / 2t at a = (P + Q) / 2.
struct AxisFit {
    double high = -std::numeric_limits<double>::infinity();  // P
    double low = std::numeric_limits<double>::infinity();    // Q
    void add(double x, double z, double t) {
        high = std::max(high, x - t * z);
        low = std::min(low, x + t * z);
    }
    double offset() const { return 0.5 * (high + low); }
    double distance(double t) const { return (high - low) / (2.0 * t); }
};

}  // namespace

void fitClipPlanes(view::Camera& cam, const Scene& scene) {
    const Bounds bounds = scene.bounds();
    if (bounds.empty()) return;
    const glm::dvec3 eye = cam.position - scene.origin;
    const glm::dvec3 forward(cam.forward);
    double farthest = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 c((corner & 1) ? bounds.max.x : bounds.min.x,
                           (corner & 2) ? bounds.max.y : bounds.min.y,
                           (corner & 4) ? bounds.max.z : bounds.min.z);
        farthest = std::max(farthest, glm::dot(c - eye, forward));
    }
    const double extent = std::max(double(glm::length(bounds.extent())), 1e-6);
    cam.farPlane = float(farthest * 1.01 + 1e-3 * extent);
    // A visible point of the bounds' floor is at least ~0.76 of the eye's height over it deep
    // (cos of the half-diagonal field of view): half the height keeps the floor unclipped.
    const double height = std::max(eye.y - double(bounds.min.y), 1e-6 * extent);
    cam.nearPlane = float(std::max(std::min(double(cam.nearPlane), 0.5 * height), farthest * 1e-5));
}

std::optional<GroundChoice> parseGroundChoice(const std::string& text) {
    std::string lower = text;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    // The boolean spellings of framework/shadow/params.h's parseBoolText.
    if (lower == "on" || lower == "true" || lower == "yes" || lower == "1") return GroundChoice::On;
    if (lower == "off" || lower == "false" || lower == "no" || lower == "0")
        return GroundChoice::Off;
    return std::nullopt;
}

view::Camera frameModel(const Scene& scene, float aspect) {
    view::Camera cam;
    const Bounds bounds = scene.bounds();
    if (bounds.empty()) return cam;
    const glm::dvec3 forward = kViewDirection;
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double tanY = std::tan(0.5 * double(cam.fovY)) * double(kStageFill);
    const double tanX = tanY * double(std::max(aspect, 1e-3f));
    const glm::dvec3 center(bounds.center());
    AxisFit fitX, fitY;
    double nearest = std::numeric_limits<double>::infinity();  // least z about the centre
    for (const Mesh& m : scene.meshes)
        for (const glm::vec3& p : m.positions) {
            const glm::dvec3 v = glm::dvec3(p) - center;
            const double z = glm::dot(v, forward);
            fitX.add(glm::dot(v, right), z, tanX);
            fitY.add(glm::dot(v, up), z, tanY);
            nearest = std::min(nearest, z);
        }
    const double extent = std::max(double(glm::length(bounds.extent())), 1e-6);
    // Never inside the model: a flat one seen edge-on would otherwise give d <= -nearest.
    const double distance =
        std::max({fitX.distance(tanX), fitY.distance(tanY), 1e-3 * extent - nearest});
    const glm::dvec3 eye = center + right * fitX.offset() + up * fitY.offset() - forward * distance;
    cam.position = scene.origin + eye;
    cam.forward = glm::vec3(forward);
    cam.up = glm::vec3(up);
    cam.nearPlane = float(0.5 * (distance + nearest));  // half the nearest vertex's depth
    fitClipPlanes(cam, scene);
    return cam;
}

view::Light sideSun(const view::Camera& camera) {
    glm::dvec2 h(camera.forward.x, camera.forward.z);
    h = glm::length(h) > 1e-6 ? glm::normalize(h) : glm::dvec2(0.0, -1.0);
    const double az = radians(kStageSunAzimuthDeg), el = radians(kStageSunElevationDeg);
    // Counter-clockwise seen from above (+Y): (x, z) -> (x cos + z sin, -x sin + z cos).
    const glm::dvec2 travel(h.x * std::cos(az) + h.y * std::sin(az),
                            -h.x * std::sin(az) + h.y * std::cos(az));
    view::Light sun;
    sun.type = view::LightType::Directional;
    sun.direction = glm::vec3(glm::normalize(
        glm::dvec3(travel.x * std::cos(el), -std::sin(el), travel.y * std::cos(el))));
    sun.color = glm::vec3(1.0f, 0.96f, 0.9f);  // as defaultSun()
    sun.intensity = 3.0f;
    return sun;
}

Mesh groundPlane(const Bounds& model) {
    const glm::vec3 extent = model.extent();
    const float largest = std::max({extent.x, extent.y, extent.z, 1e-6f});
    const float drop = kGroundDrop * largest;
    const float y = model.min.y - drop;
    // From the top of the model down to the ground, which lies `drop` below it.
    const float reach = (extent.y + drop) / std::tan(float(radians(kStageSunElevationDeg)));
    // At least a margin of the largest extent: a flat model still gets a ground around it.
    const float grow = std::max(reach, 0.25f * largest);
    const glm::vec2 lo = glm::vec2(model.min.x, model.min.z) - grow;
    const glm::vec2 hi = glm::vec2(model.max.x, model.max.z) + grow;
    Mesh m;
    m.name = "ground";
    m.positions = {{lo.x, y, lo.y}, {lo.x, y, hi.y}, {hi.x, y, hi.y}, {hi.x, y, lo.y}};
    m.normals.assign(4, glm::vec3(0.0f, 1.0f, 0.0f));
    m.indices = {0, 1, 2, 0, 2, 3};  // counter-clockwise seen from above
    return m;
}

void addGround(Scene& scene) {
    const Bounds bounds = scene.bounds();
    if (bounds.empty()) return;
    if (scene.materials.empty()) scene.materials.assign(1, defaultMaterial());
    Material ground;
    ground.name = "ground";
    ground.baseColor = glm::vec3(kGroundAlbedo);
    Mesh plane = groundPlane(bounds);
    plane.material = uint32_t(scene.materials.size());
    scene.materials.push_back(std::move(ground));
    scene.meshes.push_back(std::move(plane));
}

void stageModel(Scene& scene, float aspect, GroundChoice ground) {
    view::Camera camera = frameModel(scene, aspect);
    if (ground != GroundChoice::Off) {
        addGround(scene);
        // The framing stays on the model; only the clip planes take the ground in.
        fitClipPlanes(camera, scene);
    }
    scene.camera = camera;
    scene.lights = {sideSun(camera)};
}

}  // namespace shadowlab::scene
