// Procedural scenes whose occluders are alpha-tested cards: a hedge of leaf cards, a chain-link
// fence, and a checkerboard card whose shadow has a closed form (declared in procedural.h).

#include <algorithm>
#include <cmath>

#include "framework/scene/procedural.h"
#include "framework/scene/procedural_geometry.h"

namespace shadowlab::scene {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kSqrt2 = 1.41421356237f;
// The chain link's ramp, in texels: its edges run at 45 degrees, where a texel cell's corners lie
// up to sqrt(2) texels across the edge from the 0.5 level; a ramp wider than 2 sqrt(2) keeps all
// four linear (unclamped), so the bilinear blend puts the 0.5 level exactly on the edge.
constexpr float kChainLinkRamp = 3.0f;

// Alpha byte of a linear ramp across an edge: `inside` is the signed distance into the opaque
// side in texels, `ramp` the ramp's width in texels; the 0.5 level lies on the edge.
uint8_t rampAlpha(float inside, float ramp) {
    const float a = std::clamp(0.5f + inside / ramp, 0.0f, 1.0f);
    return uint8_t(std::lround(a * 255.0f));
}

AlphaTexture blankTexture(uint32_t width, uint32_t height) {
    AlphaTexture t;
    t.width = width;
    t.height = height;
    t.alpha.assign(size_t(width) * height, 0);
    return t;
}

// The one MASK material of a generator: alphaCutoff 0.5, baseAlpha 1, texture 0 of the scene.
Material maskMaterial(const char* name, glm::vec3 color, AlphaWrap wrap) {
    Material m = proceduralMaterial(name, color);
    m.alphaMode = AlphaMode::Mask;
    m.alphaCutoff = 0.5f;
    m.baseAlpha = 1.0f;
    m.alphaTexture = 0;
    m.wrapU = m.wrapV = wrap;
    return m;
}

// A quad of two triangles: centre c, half extents hu along the texture's u and hv along its v,
// uv from (0, 0) to uvMax. CCW seen from cross(hu, hv), which is the normal.
void addCard(Mesh& mesh, const glm::vec3& c, const glm::vec3& hu, const glm::vec3& hv,
             glm::vec2 uvMax) {
    const glm::vec3 n = glm::normalize(glm::cross(hu, hv));
    const uint32_t base = uint32_t(mesh.positions.size());
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const glm::vec2& k : corners) {
        mesh.positions.push_back(c + hu * (2.0f * k.x - 1.0f) + hv * (2.0f * k.y - 1.0f));
        mesh.normals.push_back(n);
        mesh.uvs.push_back(k * uvMax);
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

// One stem or branch: a polyline of `segments` from `root` along `dir` (length `length`),
// bending by random amounts, at least `radius` above the ground (a tube of that radius around
// it stays above y = 0 if the root is); its points go to `points`.
void growLimb(Rng& rng, glm::vec3 root, glm::vec3 dir, float length, int segments, float radius,
              std::vector<glm::vec3>& points) {
    points.assign(1, root);
    for (int i = 0; i < segments; ++i) {
        dir = glm::normalize(dir + rng.inUnitSphere() * 0.25f);
        root += dir * (length / float(segments));
        root.y = std::max(root.y, std::max(radius, 0.05f));  // the tube stays above the ground
        points.push_back(root);
    }
}

// A leaf card near `cluster`: random orientation facing up on average, its long axis (the
// texture's v) pointing away from the cluster's centre.
void addLeaf(Rng& rng, Mesh& leaves, const glm::vec3& cluster, float clusterRadius) {
    glm::vec3 offset = rng.inUnitSphere() * clusterRadius;
    glm::vec3 c = cluster + offset;
    c.y = std::max(c.y, 0.12f);
    const glm::vec3 n = glm::normalize(rng.onUnitSphere() + glm::vec3(0.0f, 0.6f, 0.0f));
    glm::vec3 along = offset - n * glm::dot(offset, n);
    if (glm::length(along) < 1e-3f * clusterRadius) {  // offset along the normal: any tangent
        along = glm::cross(n, std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
    }
    along = glm::normalize(along);
    const float scale = rng.range(0.75f, 1.25f);
    const glm::vec3 hv = along * (0.065f * scale);
    const glm::vec3 hu = glm::normalize(glm::cross(along, n)) * (0.045f * scale);
    addCard(leaves, c, hu, hv, {1.0f, 1.0f});
}

}  // namespace

AlphaTexture leafAlphaTexture(uint32_t size) {
    size = std::max(size, 8u);
    AlphaTexture t = blankTexture(size, size);
    const float a = kLeafSemiAxisU * float(size), b = kLeafSemiAxisV * float(size);  // texels
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const float px = float(x) + 0.5f - 0.5f * float(size);
            const float py = float(y) + 0.5f - 0.5f * float(size);
            // Signed distance to the ellipse to first order: f / |grad f|, f = (px/a)^2 +
            // (py/b)^2 - 1; exact enough within the ramp (the curvature radius is >> 1 texel).
            const float f = (px * px) / (a * a) + (py * py) / (b * b) - 1.0f;
            const float gx = 2.0f * px / (a * a), gy = 2.0f * py / (b * b);
            const float g = std::sqrt(gx * gx + gy * gy);
            const float inside = g > 1e-6f ? -f / g : float(size);
            t.alpha[size_t(y) * size + x] = rampAlpha(inside, 1.5f);
        }
    return t;
}

AlphaTexture chainLinkAlphaTexture(uint32_t size, float wire) {
    size = std::max(size, 8u);
    AlphaTexture t = blankTexture(size, size);
    const float texel = 1.0f / float(size);  // in repeats
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const float u = (float(x) + 0.5f) * texel, v = (float(y) + 0.5f) * texel;
            // Distance (in repeats) to the nearest line of each family, across the line.
            const float s = u + v, d = u - v;
            const float d1 = std::abs(s - std::round(s)) / kSqrt2;
            const float d2 = std::abs(d - std::round(d)) / kSqrt2;
            const float inside = (0.5f * wire - std::min(d1, d2)) / texel;
            t.alpha[size_t(y) * size + x] = rampAlpha(inside, kChainLinkRamp);
        }
    return t;
}

AlphaTexture checkerAlphaTexture(int squares) {
    squares = std::clamp(squares, 1, 256);
    const uint32_t perSquare = uint32_t(std::max(2, 256 / squares));
    const uint32_t size = uint32_t(squares) * perSquare;
    AlphaTexture t = blankTexture(size, size);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x)
            if ((x / perSquare + y / perSquare) % 2 == 0) t.alpha[size_t(y) * size + x] = 255;
    return t;
}

Scene hedge(const ProceduralParams& params) {
    Rng rng(params.seed);
    const float length = params.size > 0 ? params.size : 6.0f;
    const int shrubs = params.count > 0 ? std::min(params.count, 10000) : 5;
    const float stemRadius = params.thickness > 0 ? params.thickness : 0.025f;
    constexpr int kSides = 6, kStems = 3, kStemSegments = 3, kBranches = 2, kBranchSegments = 2;
    constexpr long kPerStem = 2L * kSides * (kStemSegments + kBranches * kBranchSegments);
    const long fixed = 2 + kPerStem * kStems * shrubs;
    const long budget = params.triangleBudget ? long(params.triangleBudget) : 20000L;
    const long leafCount = std::max(1L, (budget - fixed) / 2);

    Scene s;
    s.materials = {defaultMaterial(), proceduralMaterial("ground", {0.5f, 0.45f, 0.35f}),
                   proceduralMaterial("bark", {0.35f, 0.25f, 0.17f}),
                   maskMaterial("leaves", {0.25f, 0.5f, 0.18f}, AlphaWrap::Clamp)};
    s.alphaTextures = {leafAlphaTexture(128)};
    Mesh ground = proceduralMesh("ground", 1);
    addGrid(ground, 0.0f, 0.0f, 2.0f * length, 2.0f * length, 0.0f, 1, 1);
    Mesh bark = proceduralMesh("stems", 2);
    std::vector<glm::vec3> clusters, stem, branch;  // leaves cluster around stem and branch points
    for (int i = 0; i < shrubs; ++i) {
        const glm::vec3 centre(-0.5f * length + (float(i) + 0.5f) * length / float(shrubs), 0.0f,
                               rng.range(-0.1f, 0.1f));
        for (int j = 0; j < kStems; ++j) {
            const float a = 2.0f * kPi * (float(j) + rng.unit()) / kStems;
            const glm::vec3 out(std::cos(a), 0.0f, std::sin(a));
            const glm::vec3 root =
                centre + out * rng.range(0.0f, 0.15f) + glm::vec3(0.0f, stemRadius, 0.0f);
            const glm::vec3 dir =
                glm::normalize(glm::vec3(0, 1, 0) + out * rng.range(0.15f, 0.45f));
            growLimb(rng, root, dir, rng.range(1.1f, 1.7f), kStemSegments, stemRadius, stem);
            addTube(bark, stem, stemRadius, kSides);
            clusters.insert(clusters.end(), stem.begin() + 1, stem.end());
            for (int k = 0; k < kBranches; ++k) {
                const glm::vec3 from = stem[size_t(1 + k)];
                const glm::vec3 side = glm::normalize(rng.onUnitSphere() * glm::vec3(1, 0, 1) +
                                                      out + glm::vec3(0, 0.5f, 0));
                growLimb(rng, from, side, rng.range(0.4f, 0.7f), kBranchSegments, stemRadius,
                         branch);
                addTube(bark, branch, stemRadius * 0.6f, kSides);
                clusters.insert(clusters.end(), branch.begin() + 1, branch.end());
            }
        }
    }
    Mesh leaves = proceduralMesh("leaves", 3);
    leaves.positions.reserve(size_t(leafCount) * 4);
    leaves.normals.reserve(size_t(leafCount) * 4);
    leaves.uvs.reserve(size_t(leafCount) * 4);
    leaves.indices.reserve(size_t(leafCount) * 6);
    for (long i = 0; i < leafCount; ++i)
        addLeaf(rng, leaves, clusters[size_t(i) % clusters.size()], 0.3f);
    s.meshes = {std::move(ground), std::move(bark), std::move(leaves)};
    return finishProcedural(std::move(s), "hedge");
}

Scene chainLinkFence(const ProceduralParams& params) {
    Rng rng(params.seed);
    const float length = params.size > 0 ? params.size : 12.0f;
    const int panels = params.count > 0 ? std::min(params.count, 10000) : 4;
    constexpr uint32_t kTexels = 128;
    const float wire = std::clamp(params.thickness > 0 ? params.thickness : 0.005f,
                                  2.0f * kChainLinkPitch / kTexels, 0.5f * kChainLinkPitch);
    const long fixed = 12L * (panels + 1) + 14L * panels;  // posts; rails and panels
    const long budget = params.triangleBudget ? long(params.triangleBudget) : fixed + 2;

    Scene s;
    s.materials = {defaultMaterial(), proceduralMaterial("ground", {0.5f, 0.55f, 0.45f}),
                   proceduralMaterial("posts", {0.45f, 0.45f, 0.47f}),
                   maskMaterial("chain link", {0.6f, 0.62f, 0.65f}, AlphaWrap::Repeat)};
    s.alphaTextures = {chainLinkAlphaTexture(kTexels, wire / kChainLinkPitch)};
    Mesh ground = proceduralMesh("ground", 1);
    addGroundGrid(ground, 1.5f * length, std::max(2L, budget - fixed));
    Mesh posts = proceduralMesh("posts", 2);
    Mesh mesh = proceduralMesh("chain link", 3);
    const float height = 2.0f * rng.range(0.9f, 1.1f), span = length / float(panels);
    const glm::vec3 post(0.03f, 0.5f * height + 0.05f, 0.03f);  // half extents
    glm::vec3 a(-0.5f * length, 0.0f, 0.0f);
    float heading = 0.0f;  // radians from +x towards +z, kept within +-0.5
    addBox(posts, a + glm::vec3(0.0f, post.y, 0.0f), post, 0.0f);
    for (int i = 0; i < panels; ++i) {
        heading = std::clamp(heading + rng.range(-0.3f, 0.3f), -0.5f, 0.5f);
        const glm::vec3 dir(std::cos(heading), 0.0f, std::sin(heading));
        const glm::vec3 b = a + dir * span;
        addBox(posts, b + glm::vec3(0.0f, post.y, 0.0f), post, 0.0f);
        // addBox's yaw turns local +x to (cos yaw, 0, -sin yaw).
        addBox(posts, 0.5f * (a + b) + glm::vec3(0.0f, height + 0.05f, 0.0f),
               {0.5f * span, 0.02f, 0.02f}, -heading);
        const float bottom = rng.range(0.03f, 0.08f);
        const glm::vec3 centre = 0.5f * (a + b) + glm::vec3(0.0f, 0.5f * (bottom + height), 0.0f);
        addCard(mesh, centre, 0.5f * (b - a), {0.0f, 0.5f * (height - bottom), 0.0f},
                {span / kChainLinkPitch, (height - bottom) / kChainLinkPitch});
        a = b;
    }
    s.meshes = {std::move(ground), std::move(posts), std::move(mesh)};
    return finishProcedural(std::move(s), "chainLinkFence");
}

Scene checkerCard(const ProceduralParams& params) {
    const float side = params.size > 0 ? params.size : 2.0f;
    const int squares = params.count > 0 ? std::min(params.count, 256) : 4;
    const long budget = params.triangleBudget ? long(params.triangleBudget) : 4L;

    Scene s;
    s.materials = {defaultMaterial(), proceduralMaterial("ground", {0.6f, 0.6f, 0.6f}),
                   maskMaterial("checker", {0.8f, 0.3f, 0.25f}, AlphaWrap::Clamp)};
    s.alphaTextures = {checkerAlphaTexture(squares)};
    Mesh ground = proceduralMesh("ground", 1);
    addGroundGrid(ground, 5.0f * side, std::max(2L, budget - 2));
    Mesh card = proceduralMesh("checker card", 2);
    // u along +x, v along -z: cross(+x, -z) = +Y, the card faces up.
    addCard(card, {0.0f, kCheckerCardHeight, 0.0f}, {0.5f * side, 0.0f, 0.0f},
            {0.0f, 0.0f, -0.5f * side}, {1.0f, 1.0f});
    s.meshes = {std::move(ground), std::move(card)};
    return finishProcedural(std::move(s), "checkerCard");
}

}  // namespace shadowlab::scene
