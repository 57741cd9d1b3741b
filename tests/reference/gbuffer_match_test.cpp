// The real G-buffer (rasterised on the test device) traced in same-samples mode at 1 spp
// against truth with one ray through each pixel centre: the two must agree on every pixel where
// the rasteriser and Embree see the same surface; only silhouette pixels (the pixel centre
// grazes an edge, so the two hit different surfaces) may differ, and they are counted.

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "framework/gpu/frame_submitter.h"
#include "framework/graph/executor.h"
#include "framework/render/gbuffer_pass.h"
#include "framework/render/readback.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/reference/reference_scenes.h"

namespace shadowlab::test {

namespace {

reference::HostGBuffer renderGBuffer(gpu::Device& device, const scene::Scene& s,
                                     const render::FrameView& view) {
    const uint32_t w = view.width, h = view.height;
    render::GpuScene gpuScene(device, s);
    render::GBufferPass pass(device);
    graph::GraphExecutor exec(device);
    gpu::Buffer pos = render::makeReadbackBuffer(device, {w, h, 1, render::kPositionFormat});
    gpu::Buffer geo = render::makeReadbackBuffer(device, {w, h, 1, render::kNormalFormat});
    {
        graph::RenderGraph g;
        auto buffers = render::importScene(g, gpuScene);
        render::GBuffer gb = pass.add(g, gpuScene, buffers, view);
        render::addImageReadback(g, gb.position, pos);
        render::addImageReadback(g, gb.geoNormal, geo);
        gpu::FrameSubmitter frames(device, 1);
        exec.record(g, frames.begin());
        frames.submit();
        frames.waitIdle();
    }
    reference::HostGBuffer out;
    out.width = w;
    out.height = h;
    out.position.resize(size_t(w) * h);
    std::memcpy(out.position.data(), pos.mapped(), out.position.size() * sizeof(glm::vec4));
    const auto* G = static_cast<const uint16_t*>(geo.mapped());
    for (size_t i = 0; i < size_t(w) * h; ++i) {
        out.geoNormal.emplace_back(glm::unpackHalf1x16(G[i * 4]), glm::unpackHalf1x16(G[i * 4 + 1]),
                                   glm::unpackHalf1x16(G[i * 4 + 2]));
    }
    return out;
}

scene::Scene planeAndBoxes() {
    scene::Scene s = emptyScene("plane-and-boxes");
    addMesh(s, groundMesh(10.0f));
    scene::Mesh boxes;
    boxes.name = "boxes";
    addBox(boxes, {-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f});
    addBox(boxes, {1.0f, 0.0f, -1.5f}, {1.4f, 2.0f, -1.1f});  // a pillar
    addBox(boxes, {-1.8f, 0.6f, 0.6f}, {-0.9f, 0.8f, 1.4f});  // a floating slab
    addMesh(s, std::move(boxes));
    return s;
}

}  // namespace

using ReferenceGBufferTest = GpuTest;

TEST_F(ReferenceGBufferTest, SameSamplesAtOneSppEqualsTruthWithOneRay) {
    const uint32_t w = 96, h = 64;
    scene::Scene base = planeAndBoxes();
    view::Light spot;
    spot.type = view::LightType::Spot;
    spot.position = {2.5, 4.0, 2.0};
    spot.direction = glm::normalize(glm::vec3(-2.5f, -4.0f, -2.0f));
    spot.coneAngle = 0.55f;
    const view::Light lights[] = {sunFrom(0.6f, 4.0f), sunFrom(1.2f, 3.5f), spot};
    for (int variant = 0; variant < 2; ++variant) {
        scene::Scene s = base;
        if (variant == 1) s.origin = {2e5, -1e5, 3e5};  // far from the world origin
        reference::EmbreeScene es(s);
        for (int li = 0; li < 3; ++li) {
            view::Light l = lights[li];
            l.position += s.origin;
            render::FrameView view =
                lookAtView(s, s.origin + glm::dvec3(2.0, 3.2, 5.0), s.origin, l, w, h);
            reference::HostGBuffer g = renderGBuffer(device(), s, view);
            auto same = reference::traceSameSamples(es, g, view, 1);
            metrics::ImageF truth = reference::traceTruth(es, view, 1);
            size_t silhouette = 0, compared = 0, shadowed = 0;
            for (uint32_t y = 0; y < h; ++y) {
                for (uint32_t x = 0; x < w; ++x) {
                    const size_t i = size_t(y) * w + x;
                    auto hit = primaryHit(es, view, glm::vec2(x + 0.5f, y + 0.5f));
                    const bool covered = g.position[i].w > 0.0f;
                    // Same surface: both hit, at the same point (fp32 interpolation: 2e-4 of
                    // the distance, as the G-buffer test) with the same normal.
                    bool sameSurface = bool(hit) == covered;
                    if (hit && covered) {
                        glm::vec3 p(g.position[i]);
                        sameSurface = glm::length(p - hit->position) <= 2e-4f * glm::length(p) &&
                                      glm::dot(hit->normal, glm::normalize(g.geoNormal[i])) > 0.99f;
                    }
                    if (!sameSurface) {
                        ++silhouette;
                        continue;
                    }
                    ++compared;
                    shadowed += truth.at(x, y) == 0.0f;
                    EXPECT_EQ(same.visibility.at(x, y), truth.at(x, y))
                        << "pixel " << x << "," << y << " variant " << variant << " light " << li;
                }
            }
            EXPECT_LT(silhouette, size_t(w * h) / 50) << "silhouette pixels";
            EXPECT_GT(compared, size_t(w * h) * 9 / 10);
            EXPECT_GT(shadowed, 100u) << "the view should contain shadows";
            std::printf(
                "[ reference ] variant %d light %d: %zu pixels compared, %zu shadowed, "
                "%zu silhouette pixels skipped\n",
                variant, li, compared, shadowed, silhouette);
        }
    }
}

// An alpha-tested card (checkerboard alpha, every wrap mode): the G-buffer discards where the
// reference's primary rays pass (gbuffer.frag's alpha variant and the Embree filter apply the same
// rule), so the two see the same surface on every pixel but those whose centre lies within
// rounding of a checker or card edge, and the same samples have the truth's shadows.
TEST_F(ReferenceGBufferTest, AlphaTestedCardMatchesTheTruthThroughItsHoles) {
    const uint32_t w = 128, h = 96;
    for (scene::AlphaWrap wrap :
         {scene::AlphaWrap::Repeat, scene::AlphaWrap::Clamp, scene::AlphaWrap::Mirror}) {
        const scene::Scene s = checkerCardScene(wrap, 2.5, -0.75);
        reference::EmbreeScene es(s);
        const glm::dvec3 eye(0.6, 2.6, 1.4);
        const render::FrameView view = lookAtView(s, eye, {0, 0.5, 0}, sunFrom(0.5f, 2.0f), w, h);
        const reference::HostGBuffer g = renderGBuffer(device(), s, view);
        const auto same = reference::traceSameSamples(es, g, view, 1);
        const metrics::ImageF truth = reference::traceTruth(es, view, 1);
        size_t different = 0, throughHoles = 0, wrong = 0;
        for (uint32_t y = 0; y < h; ++y) {
            for (uint32_t x = 0; x < w; ++x) {
                const size_t i = size_t(y) * w + x;
                const auto hit = primaryHit(es, view, glm::vec2(x + 0.5f, y + 0.5f));
                const bool covered = g.position[i].w > 0.0f;
                bool sameSurface = bool(hit) == covered;
                if (hit && covered) {
                    const glm::vec3 p(g.position[i]);
                    sameSurface = glm::length(p - hit->position) <= 2e-4f * glm::length(p);
                }
                if (!sameSurface) {
                    ++different;
                    continue;
                }
                // On the ground, through the card's square: through a hole.
                if (hit && (glm::dvec3(hit->position) + eye).y < 0.5) {
                    const glm::dvec3 d = glm::dvec3(hit->position);
                    const glm::dvec3 atCard = eye + d * ((kCheckerCardHeight - eye.y) / d.y);
                    throughHoles += std::max(std::abs(atCard.x), std::abs(atCard.z)) < 0.5;
                }
                wrong += same.visibility.at(x, y) != truth.at(x, y);
            }
        }
        std::printf("[ reference ] wrap %d: %zu pixels through holes, %zu differing surfaces\n",
                    int(wrap), throughHoles, different);
        EXPECT_EQ(wrong, 0u) << int(wrap);
        EXPECT_LE(different, 8u) << int(wrap);  // measured 0
        EXPECT_GT(throughHoles, 500u) << int(wrap);  // measured 765-786
    }
}

}  // namespace shadowlab::test
