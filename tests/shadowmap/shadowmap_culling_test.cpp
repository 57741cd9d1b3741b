// Caster culling in the shadow map: culling against the fitted light frustum changes which
// clusters are drawn, never a pixel.

#include <gtest/gtest.h>

#include "tests/gpu/gpu_test_env.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

class ShadowMapCullingTest : public GpuTest {};

// Close to a grass field fitted to the visible samples, most clusters lie outside the light's
// volume: fewer triangles drawn, the same visibility bit for bit.
TEST_F(ShadowMapCullingTest, CullingChangesDrawnTrianglesNotVisibility) {
    GeneratedView g(device(), "grassField", 3, 40000, {-0.5f, -0.7f, -0.4f}, 240, 135);
    view::Camera cam = g.view.camera;
    // Most of the way to the framing camera's target: most of the field leaves the view.
    scene::Bounds b = g.scene.bounds();
    const glm::dvec3 target = g.scene.origin + glm::dvec3(b.center());
    cam.position = cam.position + 0.93 * (target - cam.position);
    render::FrameView view =
        render::FrameView::make(cam, g.view.light, g.scene.origin, g.view.width, g.view.height);
    auto run = [&](bool cull, std::map<std::string, double>& counters) {
        shadow::ParamSet p = shadow::Registry::instance().defaults("shadowmap");
        p.assign(std::string("shadowmap.cull=") + (cull ? "true" : "false"));
        auto t = shadow::Registry::instance().get("shadowmap").create(device(), p);
        shadow::FrameOutputs out;
        out.visibility = true;
        shadow::FrameResult r = g.runner.run(view, t.get(), out);
        counters = r.counters;
        return r.visibility;
    };
    std::map<std::string, double> on, off;
    metrics::ImageF culled = run(true, on), all = run(false, off);
    EXPECT_EQ(culled.data, all.data);
    ASSERT_TRUE(on.count("caster_triangles_drawn"));
    std::printf("[ INFO     ] triangles drawn: %.0f of %zu (clusters %.0f of %.0f)\n",
                on["caster_triangles_drawn"], g.scene.triangleCount(), on["caster_clusters_drawn"],
                on["caster_clusters"]);
    EXPECT_LT(on["caster_triangles_drawn"], 0.9 * double(g.scene.triangleCount()));
    EXPECT_GT(on["caster_triangles_drawn"], 0.0);
}

}  // namespace shadowlab::test
