#include "techniques/vsm/vsm_layout.h"

#include <algorithm>
#include <cmath>

#include "framework/view/light_space.h"

namespace shadowlab::vsm {

namespace {

// World bounds corner i (bit 0: max x, bit 1: max y, bit 2: max z).
glm::dvec3 corner(const glm::dvec3& lo, const glm::dvec3& hi, int i) {
    return {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
}

// Light distances (along the travel direction) of the bounds' corners.
void depthRange(const glm::dmat3& r, const glm::dvec3& lo, const glm::dvec3& hi, double& nearD,
                double& farD) {
    nearD = 1e300;
    farD = -1e300;
    for (int i = 0; i < 8; ++i) {
        const double d = -(r * corner(lo, hi, i)).z;
        nearD = std::min(nearD, d);
        farD = std::max(farD, d);
    }
}

}  // namespace

LayoutEpoch makeEpoch(const view::Light& light, const glm::dvec3& worldMin,
                      const glm::dvec3& worldMax, const LayoutSettings& s, double pixelAngle) {
    LayoutEpoch e;
    e.light = light;
    e.pixelAngle = pixelAngle;
    if (light.type != view::LightType::Directional) return e;
    e.rotation = glm::dmat3(glm::mat3(view::lightView(light, glm::dvec3(0.0))));
    double nearD, farD;
    depthRange(e.rotation, worldMin, worldMax, nearD, farD);
    // A tenth of the range (at least a tiny absolute one) each side: casters may move a little
    // within the epoch, and the scene's own extremes never sit on the far plane.
    const double margin = std::max(0.1 * (farD - nearD), 1e-3 * std::max(1.0, std::abs(farD)));
    e.nearDepth = nearD - margin;
    e.farDepth = farD + margin;
    const double diameter = std::max(glm::length(worldMax - worldMin), 1e-3);
    // Auto: the samples' footprints, from near the camera to twice the scene's diameter away,
    // find a level of about their size (vsm_common.glsl's vsmLevelFor).
    const double coarsestTexel =
        std::max(2.0 * diameter / double(s.virtualTexels), 2.0 * diameter * pixelAngle);
    const double coarsest = coarsestTexel * double(s.virtualTexels);
    e.extent0 = s.extent > 0.0 ? s.extent : coarsest / std::ldexp(1.0, int(s.levels) - 1);
    return e;
}

bool epochHolds(const LayoutEpoch& e, const glm::dvec3& worldMin, const glm::dvec3& worldMax) {
    if (e.light.type != view::LightType::Directional) return true;
    double nearD, farD;
    depthRange(e.rotation, worldMin, worldMax, nearD, farD);
    return nearD >= e.nearDepth && farD <= e.farDepth;
}

std::vector<VsmLevel> makeLevels(const LayoutEpoch& e, const glm::dvec3& camera,
                                 const LayoutSettings& s, const view::Box& cameraBounds) {
    std::vector<VsmLevel> levels;
    if (e.light.type != view::LightType::Directional) {
        // A spot: mips of one virtual map over its cone, level k at 1 / 2^k of the resolution,
        // held in the first virtual / 2^k texels of the (fixed) window.
        const view::LightSpace ls = view::fitLight(e.light, camera, cameraBounds);
        for (uint32_t k = 0; k < s.levels; ++k) {
            const float f = std::ldexp(1.0f, -int(k));
            glm::mat4 m = ls.viewProj;
            for (int col = 0; col < 4; ++col) {
                m[col][0] = m[col][0] * f + m[col][3] * (f - 1.0f);
                m[col][1] = m[col][1] * f + m[col][3] * (f - 1.0f);
            }
            VsmLevel l{};
            l.viewProj = m;
            l.window = glm::ivec4(0);
            l.texel = glm::vec4(0.0f);  // a spot's texel size depends on the depth
            levels.push_back(l);
        }
        return levels;
    }
    const uint32_t p = s.pagesPerSide();
    const glm::dvec3 c = e.rotation * camera;  // the camera in world light space
    const double depthScale = 1.0 / (e.farDepth - e.nearDepth);
    for (uint32_t k = 0; k < s.levels; ++k) {
        const double extent = e.extent0 * std::ldexp(1.0, int(k));
        const double pageWorld = extent / double(p);
        // The window: P pages around the camera's page, on the world-fixed page grid.
        const glm::dvec2 first = glm::floor(glm::dvec2(c) / pageWorld) - double(p / 2);
        const glm::dvec2 cornerWorld = first * pageWorld;
        // clip = A * (R * q + c) + b for camera-relative q (q + camera = world).
        glm::dmat4 m(0.0);
        for (int col = 0; col < 3; ++col) {
            m[col][0] = 2.0 / extent * e.rotation[col][0];
            m[col][1] = 2.0 / extent * e.rotation[col][1];
            m[col][2] = -e.rotation[col][2] * depthScale;
        }
        m[3][0] = 2.0 / extent * (c.x - cornerWorld.x) - 1.0;
        m[3][1] = 2.0 / extent * (c.y - cornerWorld.y) - 1.0;
        m[3][2] = (-c.z - e.nearDepth) * depthScale;
        m[3][3] = 1.0;
        VsmLevel l{};
        l.viewProj = glm::mat4(m);
        l.window = glm::ivec4(int32_t(first.x), int32_t(first.y), 0, 0);
        l.texel = glm::vec4(float(extent / double(s.virtualTexels)), 0.0f, 0.0f, 0.0f);
        levels.push_back(l);
    }
    return levels;
}

glm::vec4 lightBox(const LayoutEpoch& e, const glm::dvec3& lo, const glm::dvec3& hi) {
    glm::dvec2 a(1e300), b(-1e300);
    for (int i = 0; i < 8; ++i) {
        const glm::dvec2 q(e.rotation * corner(lo, hi, i));
        a = glm::min(a, q);
        b = glm::max(b, q);
    }
    return glm::vec4(float(a.x), float(a.y), float(b.x), float(b.y));
}

std::vector<MeshPrint> meshPrints(const scene::Scene& scene) {
    std::vector<MeshPrint> prints;
    for (const scene::Mesh& m : scene.meshes) {
        MeshPrint p;
        p.min = glm::dvec3(1e300);
        p.max = glm::dvec3(-1e300);
        for (const glm::vec3& v : m.positions) {
            const glm::dvec3 w = glm::dvec3(v) + scene.origin;
            p.min = glm::min(p.min, w);
            p.max = glm::max(p.max, w);
            p.sum += glm::dvec3(v);
        }
        p.vertices = m.positions.size();
        prints.push_back(p);
    }
    return prints;
}

std::optional<std::vector<glm::vec4>> movedBoxes(const LayoutEpoch& e,
                                                 const std::vector<MeshPrint>& before,
                                                 const std::vector<MeshPrint>& after,
                                                 size_t maxBoxes) {
    if (before.size() != after.size()) return std::nullopt;
    std::vector<glm::vec4> boxes;
    for (size_t i = 0; i < after.size(); ++i) {
        if (before[i] == after[i]) continue;
        if (boxes.size() == maxBoxes || after[i].vertices == 0) return std::nullopt;
        boxes.push_back(lightBox(e, glm::min(before[i].min, after[i].min),
                                 glm::max(before[i].max, after[i].max)));
    }
    return boxes;
}

}  // namespace shadowlab::vsm
