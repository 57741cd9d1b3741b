#include "framework/scene/procedural.h"

#include <algorithm>
#include <cmath>

#include "framework/scene/procedural_geometry.h"
#include "framework/scene/scene_error.h"

namespace shadowlab::scene {

namespace {

constexpr float kPi = 3.14159265358979f;

}  // namespace

Scene groundWithBoxes(const ProceduralParams& params) {
    Rng rng(params.seed);
    const float size = params.size > 0 ? params.size : 40.0f;
    const int boxes = params.count > 0 ? params.count : 20;
    constexpr int kPoles = 3;
    const long fixed = 12L * (boxes + kPoles);
    const long budget = params.triangleBudget ? long(params.triangleBudget) : fixed + 2;

    Scene s;
    s.materials = {defaultMaterial(), proceduralMaterial("ground", {0.62f, 0.6f, 0.56f}),
                   proceduralMaterial("boxes", {0.75f, 0.45f, 0.3f}),
                   proceduralMaterial("poles", {0.25f, 0.27f, 0.3f})};
    Mesh ground = proceduralMesh("ground", 1);
    addGroundGrid(ground, size, std::max(2L, budget - fixed));

    // Boxes scattered within 40% of the half size, rejecting heavy overlaps so that each one
    // casts a distinct shadow; the scale follows `size` (defaults tuned for 40 m).
    Mesh boxMesh = proceduralMesh("boxes", 2);
    const float k = size / 40.0f;
    std::vector<glm::vec3> placed;  // x, z, footprint radius
    for (int i = 0; i < boxes; ++i) {
        glm::vec3 half{}, center{};
        for (int attempt = 0; attempt < 32; ++attempt) {
            const bool tall = i % 4 == 0;
            half = glm::vec3(rng.range(0.4f, 1.5f),
                             tall ? rng.range(3.0f, 5.0f) : rng.range(0.25f, 2.0f),
                             rng.range(0.4f, 1.5f)) *
                   k;
            const float r = rng.range(0.0f, 0.4f * size), a = rng.range(0.0f, 2.0f * kPi);
            center = glm::vec3(r * std::cos(a), half.y, r * std::sin(a));
            const float foot = std::max(half.x, half.z) * 1.42f;
            const bool overlaps =
                std::any_of(placed.begin(), placed.end(), [&](const glm::vec3& p) {
                    return glm::length(glm::vec2(p.x - center.x, p.y - center.z)) < p.z + foot;
                });
            if (!overlaps || attempt == 31) {
                placed.emplace_back(center.x, center.z, foot);
                break;
            }
        }
        addBox(boxMesh, center, half, rng.range(0.0f, kPi));
    }
    Mesh poles = proceduralMesh("poles", 3);
    for (int i = 0; i < kPoles; ++i) {
        const float a = 2.0f * kPi * (float(i) + rng.unit()) / kPoles;
        const float r = rng.range(0.2f, 0.45f) * size;
        const float h = rng.range(3.0f, 4.0f) * k;
        const float radius = params.thickness > 0 ? params.thickness : 0.08f * k;
        addBox(poles, {r * std::cos(a), h, r * std::sin(a)}, {radius, h, radius}, 0.0f);
    }
    s.meshes = {std::move(ground), std::move(boxMesh), std::move(poles)};
    return finishProcedural(std::move(s), "groundWithBoxes");
}

Scene hairball(const ProceduralParams& params) {
    Rng rng(params.seed);
    const float radius = params.size > 0 ? 0.5f * params.size : 5.0f;
    const float tube = params.thickness > 0 ? params.thickness : radius * 0.004f;
    const long budget = params.triangleBudget ? long(params.triangleBudget) : 100000L;
    constexpr int kSides = 6;
    const long hairBudget = std::max(2L * kSides, budget - 2);
    // 32 segments per strand, fewer for small budgets so that strands stay numerous (>= 20).
    const int segments = int(std::clamp(hairBudget / (20L * 2 * kSides), 1L, 32L));
    const long perStrand = 2L * kSides * segments;
    const long strands = std::max(1L, std::lround(double(hairBudget) / double(perStrand)));

    Scene s;
    s.materials = {defaultMaterial(), proceduralMaterial("ground", {0.6f, 0.6f, 0.6f}),
                   proceduralMaterial("hair", {0.55f, 0.42f, 0.3f})};
    Mesh ground = proceduralMesh("ground", 1);
    addGrid(ground, 0.0f, 0.0f, radius * 4.0f, radius * 4.0f, 0.0f, 1, 1);
    Mesh hair = proceduralMesh("hairball", 2);
    hair.positions.reserve(size_t(strands) * (segments + 1) * kSides);
    hair.normals.reserve(hair.positions.capacity());
    hair.indices.reserve(size_t(strands * perStrand * 3));
    const glm::vec3 center(0.0f, radius * 1.3f, 0.0f);
    const float step = radius * 0.1f;
    std::vector<glm::vec3> points(size_t(segments) + 1);
    for (long i = 0; i < strands; ++i) {
        glm::vec3 p = rng.inUnitSphere() * radius;
        glm::vec3 dir = rng.onUnitSphere();
        for (int j = 0; j <= segments; ++j) {
            points[size_t(j)] = center + p;
            dir = glm::normalize(dir + rng.inUnitSphere() * 0.6f);
            if (glm::length(p + dir * step) > radius)  // turn back inside the sphere
                dir = glm::normalize(-glm::normalize(p) + rng.inUnitSphere() * 0.5f);
            p += dir * step;
        }
        addTube(hair, points, tube, kSides);
    }
    s.meshes = {std::move(ground), std::move(hair)};
    return finishProcedural(std::move(s), "hairball");
}

Scene grassField(const ProceduralParams& params) {
    Rng rng(params.seed);
    const float size = params.size > 0 ? params.size : 20.0f;
    const float width = params.thickness > 0 ? params.thickness : 0.012f;
    const long budget = params.triangleBudget ? long(params.triangleBudget) : 100000L;
    constexpr int kPerBlade = 5;  // two quads and a tip
    const long blades = std::max(1L, (budget - 2) / kPerBlade);

    Scene s;
    s.materials = {defaultMaterial(), proceduralMaterial("soil", {0.35f, 0.27f, 0.18f}),
                   proceduralMaterial("grass", {0.3f, 0.6f, 0.2f})};
    Mesh ground = proceduralMesh("ground", 1);
    addGrid(ground, 0.0f, 0.0f, size, size, 0.0f, 1, 1);
    Mesh grass = proceduralMesh("grass", 2);
    grass.positions.reserve(size_t(blades) * 7);
    grass.indices.reserve(size_t(blades) * kPerBlade * 3);
    for (long i = 0; i < blades; ++i) {
        const glm::vec3 root(rng.range(-0.5f, 0.5f) * size, 0.0f, rng.range(-0.5f, 0.5f) * size);
        const float height = rng.range(0.15f, 0.6f);
        const float yaw = rng.range(0.0f, 2.0f * kPi);
        const float lean = rng.range(0.0f, 0.6f);  // tip offset / height along the facing normal
        const glm::vec3 side(std::cos(yaw), 0.0f, std::sin(yaw));
        const glm::vec3 facing(-side.z, 0.0f, side.x);
        const float w = width * rng.range(0.7f, 1.3f);
        const uint32_t base = uint32_t(grass.positions.size());
        for (int level = 0; level < 3; ++level) {
            const float t = float(level) / 3.0f;
            const glm::vec3 c =
                root + glm::vec3(0.0f, height * t, 0.0f) + facing * (lean * height * t * t);
            const float hw = w * (1.0f - 0.6f * t);
            grass.positions.push_back(c - side * hw);
            grass.positions.push_back(c + side * hw);
        }
        grass.positions.push_back(root + glm::vec3(0.0f, height, 0.0f) + facing * (lean * height));
        for (uint32_t q = 0; q < 2; ++q) {
            const uint32_t a = base + 2 * q;
            grass.indices.insert(grass.indices.end(), {a, a + 1, a + 2, a + 1, a + 3, a + 2});
        }
        grass.indices.insert(grass.indices.end(), {base + 4, base + 5, base + 6});
    }
    grass.normals.assign(grass.positions.size(), glm::vec3(0.0f));
    for (size_t t = 0; t < grass.indices.size(); t += 3) {  // flat-ish, area weighted
        const glm::vec3& a = grass.positions[grass.indices[t]];
        const glm::vec3 n = glm::cross(grass.positions[grass.indices[t + 1]] - a,
                                       grass.positions[grass.indices[t + 2]] - a);
        for (int k = 0; k < 3; ++k) grass.normals[grass.indices[t + size_t(k)]] += n;
    }
    for (glm::vec3& n : grass.normals) n = glm::normalize(n);
    s.meshes = {std::move(ground), std::move(grass)};
    return finishProcedural(std::move(s), "grassField");
}

Scene wires(const ProceduralParams& params) {
    Rng rng(params.seed);
    const float size = params.size > 0 ? params.size : 40.0f;
    const float radius = params.thickness > 0 ? params.thickness : 0.005f;
    const long budget = params.triangleBudget ? long(params.triangleBudget) : 20000L;
    constexpr int kSides = 6, kSegments = 24, kFrameBoxes = 6;
    constexpr long kPerWire = 2L * kSides * kSegments;
    const long fixed = 2 + 12L * kFrameBoxes;
    const long count = std::max(1L, std::lround(double(budget - fixed) / double(kPerWire)));

    Scene s;
    s.materials = {defaultMaterial(), proceduralMaterial("ground", {0.55f, 0.58f, 0.5f}),
                   proceduralMaterial("frames", {0.4f, 0.4f, 0.42f}),
                   proceduralMaterial("wires", {0.1f, 0.1f, 0.1f})};
    Mesh ground = proceduralMesh("ground", 1);
    addGrid(ground, 0.0f, 0.0f, size, size, 0.0f, 1, 1);
    // Two gantries (two posts and a beam each) at x = +-0.35 size, 8 m high.
    Mesh frames = proceduralMesh("gantries", 2);
    const float gx = 0.35f * size, span = 0.3f * size, height = 8.0f;
    for (float x : {-gx, gx}) {
        addBox(frames, {x, height * 0.5f, -span}, {0.15f, height * 0.5f, 0.15f}, 0.0f);
        addBox(frames, {x, height * 0.5f, span}, {0.15f, height * 0.5f, 0.15f}, 0.0f);
        addBox(frames, {x, height + 0.15f, 0.0f}, {0.15f, 0.15f, span + 0.15f}, 0.0f);
    }
    Mesh wireMesh = proceduralMesh("wires", 3);
    std::vector<glm::vec3> points(kSegments + 1);
    for (long i = 0; i < count; ++i) {
        const glm::vec3 a(-gx, height - rng.range(0.0f, 2.0f), rng.range(-span, span));
        const glm::vec3 b(gx, height - rng.range(0.0f, 2.0f), rng.range(-span, span));
        const float sag = rng.range(0.3f, 2.5f);
        for (int j = 0; j <= kSegments; ++j) {
            const float t = float(j) / kSegments;
            points[size_t(j)] =
                glm::mix(a, b, t) - glm::vec3(0.0f, 4.0f * sag * t * (1.0f - t), 0.0f);
        }
        addTube(wireMesh, points, radius, kSides);
    }
    s.meshes = {std::move(ground), std::move(frames), std::move(wireMesh)};
    return finishProcedural(std::move(s), "wires");
}

Scene ground(const ProceduralParams& params) {
    Scene s;
    s.materials = {defaultMaterial(), proceduralMaterial("ground", {0.62f, 0.6f, 0.56f})};
    Mesh g = proceduralMesh("ground", 1);
    addGroundGrid(g, params.size > 0 ? params.size : 10.0f,
                  std::max(2L, long(params.triangleBudget)));
    s.meshes = {std::move(g)};
    return finishProcedural(std::move(s), "ground");
}

Scene makeProcedural(const std::string& type, const ProceduralParams& params,
                     const std::string& context) {
    if (type == "ground") return ground(params);
    if (type == "groundWithBoxes") return groundWithBoxes(params);
    if (type == "hairball") return hairball(params);
    if (type == "grassField") return grassField(params);
    if (type == "wires") return wires(params);
    if (type == "hedge") return hedge(params);
    if (type == "chainLinkFence") return chainLinkFence(params);
    if (type == "checkerCard") return checkerCard(params);
    throw SceneError(context + ": unknown procedural type '" + type +
                     "' (expected ground, groundWithBoxes, hairball, grassField, wires, hedge, "
                     "chainLinkFence or checkerCard).");
}

}  // namespace shadowlab::scene
