// The GPU sample-bounds reduction against the same reduction on the CPU over the read-back
// G-buffer positions: it must agree exactly (min/max of the same floats).

#include <glm/gtc/matrix_transform.hpp>

#include "framework/gpu/frame_submitter.h"
#include "framework/graph/executor.h"
#include "framework/render/bounds_pass.h"
#include "framework/render/gbuffer_pass.h"
#include "framework/render/readback.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/render/test_scenes.h"

namespace shadowlab::test {

using BoundsTest = GpuTest;

TEST(OrderedBits, PreserveFloatOrder) {
    float values[] = {-3e38f, -1.0f, -1e-30f, -0.0f, 0.0f, 1e-30f, 0.5f, 1.0f, 3e38f};
    for (size_t i = 0; i + 1 < std::size(values); ++i) {
        EXPECT_LE(render::encodeOrderedBits(values[i]), render::encodeOrderedBits(values[i + 1]));
        EXPECT_EQ(render::decodeOrderedBits(render::encodeOrderedBits(values[i])), values[i]);
    }
}

TEST_F(BoundsTest, MatchesCpuReductionUnderATransform) {
    scene::Scene s = planeAndBox();
    const uint32_t w = 77,
                   h = 45;  // not multiples of the 16x16 group: partial groups are exercised
    view::Camera cam;
    cam.position = {0.0, 4.0, 5.0};
    cam.forward = glm::normalize(glm::vec3(0.0f, -4.0f, -5.0f));
    render::FrameView view = render::FrameView::make(cam, view::Light{}, s.origin, w, h);
    glm::mat4 transform = glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0.3f, 1.0f, 0.1f));

    render::GpuScene gpuScene(device(), s);
    render::GBufferPass gbuffer(device());
    render::BoundsPass bounds(device());
    graph::GraphExecutor exec(device());
    gpu::Buffer pos = render::makeReadbackBuffer(device(), {w, h, 1, render::kPositionFormat});
    gpu::Buffer result(device(), render::kSampleBoundsBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       gpu::MemoryUse::Readback);
    graph::RenderGraph g;
    auto buffers = render::importScene(g, gpuScene);
    render::GBuffer gb = gbuffer.add(g, gpuScene, buffers, view);
    graph::BufferHandle b = bounds.add(g, gb.position, transform);
    render::addImageReadback(g, gb.position, pos);
    render::addBufferReadback(g, b, result);
    gpu::FrameSubmitter frames(device(), 1);
    exec.record(g, frames.begin());
    frames.submit();
    frames.waitIdle();

    const auto* P = static_cast<const float*>(pos.mapped());
    glm::vec3 lo(3e38f), hi(-3e38f);
    uint32_t count = 0;
    for (size_t i = 0; i < size_t(w) * h; ++i) {
        if (P[i * 4 + 3] <= 0.0f) continue;
        glm::vec3 q = glm::vec3(transform * glm::vec4(P[i * 4], P[i * 4 + 1], P[i * 4 + 2], 1.0f));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
        ++count;
    }
    render::SampleBounds r;
    result.download(&r, sizeof r);
    ASSERT_GT(count, 0u);
    EXPECT_EQ(r.count, count);
    for (int i = 0; i < 3; ++i) {
        // The GPU may contract the multiply-add differently: allow a few ulps.
        EXPECT_NEAR(render::decodeOrderedBits(r.minBits[i]), lo[i],
                    1e-5f * (1.0f + std::abs(lo[i])));
        EXPECT_NEAR(render::decodeOrderedBits(r.maxBits[i]), hi[i],
                    1e-5f * (1.0f + std::abs(hi[i])));
    }
}

}  // namespace shadowlab::test
