#include "tests/reference/reference_scenes.h"

#include <cmath>
#include <limits>

#include "framework/shadow/sampling.h"

namespace shadowlab::test {

scene::Scene emptyScene(const char* name) {
    scene::Scene s;
    s.name = name;
    s.materials.push_back(scene::defaultMaterial());
    return s;
}

void addMesh(scene::Scene& s, scene::Mesh mesh) {
    s.meshes.push_back(std::move(mesh));
}

scene::Mesh groundMesh(float half) {
    scene::Mesh m;
    m.name = "ground";
    addQuad(m, {-half, 0, -half}, {-half, 0, half}, {half, 0, half}, {half, 0, -half});
    return m;
}

scene::Scene checkerCardScene(scene::AlphaWrap wrap, double uvScale, double uvOffset) {
    constexpr uint32_t kTexels = 64;
    scene::AlphaTexture t;
    t.width = t.height = kTexels;
    t.alpha.resize(kTexels * kTexels);
    const uint32_t side = kTexels / kCheckerSquares;
    for (uint32_t y = 0; y < kTexels; ++y)
        for (uint32_t x = 0; x < kTexels; ++x)
            t.alpha[y * kTexels + x] = (x / side + y / side) % 2 == 0 ? 255 : 0;
    scene::Scene s = emptyScene("checker-card");
    addMesh(s, groundMesh(10.0f));
    scene::Material m;
    m.name = "checker";
    m.alphaMode = scene::AlphaMode::Mask;
    m.alphaCutoff = 0.5f;
    m.alphaTexture = 0;
    m.wrapU = m.wrapV = wrap;
    s.materials.push_back(m);
    s.alphaTextures.push_back(std::move(t));
    scene::Mesh card;
    card.name = "card";
    const float h = float(kCheckerCardHeight);
    addQuad(card, {-0.5f, h, -0.5f}, {-0.5f, h, 0.5f}, {0.5f, h, 0.5f}, {0.5f, h, -0.5f});
    for (const glm::vec3& p : card.positions)
        card.uvs.push_back(glm::vec2(float(uvScale * (p.x + 0.5) + uvOffset),
                                     float(uvScale * (p.z + 0.5) + uvOffset)));
    card.material = uint32_t(s.materials.size() - 1);
    addMesh(s, std::move(card));
    return s;
}

view::Light sunFrom(float theta, float phi) {
    view::Light l;
    l.type = view::LightType::Directional;
    l.direction = -glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                             std::sin(theta) * std::sin(phi));
    return l;
}

reference::HostGBuffer planeGrid(const glm::dvec3& camera, double x0, double z0, double planeY,
                                 uint32_t cellsX, uint32_t cellsZ, double cell) {
    reference::HostGBuffer g;
    g.width = cellsX;
    g.height = cellsZ;
    g.position.resize(size_t(cellsX) * cellsZ);
    g.geoNormal.assign(g.position.size(), glm::vec3(0, 1, 0));
    for (uint32_t j = 0; j < cellsZ; ++j) {
        for (uint32_t i = 0; i < cellsX; ++i) {
            glm::dvec3 world(x0 + (i + 0.5) * cell, planeY, z0 + (j + 0.5) * cell);
            glm::vec3 rel(world - camera);
            g.position[size_t(j) * cellsX + i] = glm::vec4(rel, std::max(glm::length(rel), 1e-3f));
        }
    }
    return g;
}

render::FrameView lookAtView(const scene::Scene& s, const glm::dvec3& eye, const glm::dvec3& target,
                             const view::Light& light, uint32_t w, uint32_t h) {
    view::Camera cam;
    cam.position = eye;
    cam.forward = glm::normalize(glm::vec3(target - eye));
    cam.up = std::abs(cam.forward.y) > 0.99f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    cam.fovY = 0.9f;
    cam.nearPlane = 0.1f;
    cam.farPlane = 200.0f;
    return render::FrameView::make(cam, light, s.origin, w, h);
}

std::optional<PrimaryHit> primaryHit(const reference::EmbreeScene& scene,
                                     const render::FrameView& view, glm::vec2 pixel) {
    glm::mat4 inv = glm::inverse(view.viewProj);
    glm::vec3 d = shadow::pixelCornerDirection(inv, pixel, glm::vec2(view.width, view.height));
    float cosF = glm::dot(d, glm::normalize(view.camera.forward));
    RTCRayHit rh{};
    glm::vec3 eye = -view.sceneOffset;
    rh.ray.org_x = eye.x;
    rh.ray.org_y = eye.y;
    rh.ray.org_z = eye.z;
    rh.ray.dir_x = d.x;
    rh.ray.dir_y = d.y;
    rh.ray.dir_z = d.z;
    rh.ray.tnear = view.camera.nearPlane / cosF;
    rh.ray.tfar = view.camera.farPlane / cosF;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rtcIntersect1(scene.handle(), &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    PrimaryHit h;
    h.position = d * rh.ray.tfar;
    h.normal = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
    if (glm::dot(h.normal, h.position) > 0.0f) h.normal = -h.normal;
    return h;
}

}  // namespace shadowlab::test
