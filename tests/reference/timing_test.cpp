// Not a test: timings of the reference on Sponza at 1920x1080. Run with
//   reference_tests --gtest_also_run_disabled_tests --gtest_filter='*DISABLED_Sponza*'
// With SHADOWLAB_TIMING_DUMP=<dir>, the truth images are written there as PNG.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "framework/metrics/image_io.h"
#include "framework/scene/framing.h"
#include "framework/scene/load.h"
#include "tests/reference/reference_scenes.h"

namespace shadowlab::test {

namespace {
double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

TEST(ReferenceTiming, DISABLED_Sponza1080p) {
    const std::filesystem::path file =
        "/work/shared/assets-external/sponza-intel-lod4/sponza_s_lod4.glb";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " not found";
    using Clock = std::chrono::steady_clock;
    auto t = Clock::now();
    scene::Scene s = scene::loadScene(file);
    std::printf("load: %.2f s, %zu triangles\n", secondsSince(t), s.triangleCount());
    t = Clock::now();
    reference::EmbreeScene es(s);
    std::printf("Embree build: %.2f s (radius %.2f)\n", secondsSince(t), es.radius());
    // The brief's view (frameCamera: from outside, a raised diagonal) and an interior view
    // along the atrium (where most shadow rays must traverse the building).
    render::FrameView outside = render::FrameView::make(scene::frameCamera(s, 16.0f / 9.0f),
                                                        scene::defaultSun(s), s.origin, 1920, 1080);
    scene::Bounds b = s.bounds();
    glm::vec3 c = b.center(), e = b.extent();
    glm::dvec3 eye = s.origin + glm::dvec3(c + glm::vec3(0.4f * e.x, -0.3f * e.y, 0.0f));
    render::FrameView inside =
        lookAtView(s, eye, s.origin + glm::dvec3(c - glm::vec3(0.4f * e.x, 0.1f * e.y, 0.0f)),
                   scene::defaultSun(s), 1920, 1080);
    reference::TraceStats stats;
    reference::TraceOptions opt{0, true, &stats};
    for (const render::FrameView* view : {&outside, &inside}) {
        std::printf("-- %s view\n", view == &outside ? "frameCamera" : "interior");
        for (int n : {1, 32}) {
            t = Clock::now();
            metrics::ImageF img = reference::traceTruth(es, *view, n, opt);
            double sec = secondsSince(t);
            if (const char* dir = std::getenv("SHADOWLAB_TIMING_DUMP")) {
                metrics::writePng8(std::filesystem::path(dir) /
                                       ((view == &outside ? "outside-truth" : "inside-truth") +
                                        std::to_string(n) + ".png"),
                                   img);
            }
            double lit = 0;
            for (float v : img.data) lit += v;
            std::printf(
                "truth N=%d: %.2f s, %.1f M primary + %.1f M shadow rays, %.2f M rays/s, "
                "mean visibility %.3f\n",
                n, sec, stats.primaryRays / 1e6, stats.shadowRays / 1e6,
                double(stats.primaryRays + stats.shadowRays) / sec / 1e6,
                lit / double(img.data.size()));
        }
        // Same samples on a G-buffer made of Embree's own primary hits.
        reference::HostGBuffer g;
        g.width = 1920;
        g.height = 1080;
        size_t covered = 0;
        for (uint32_t y = 0; y < 1080; ++y) {
            for (uint32_t x = 0; x < 1920; ++x) {
                auto hit = primaryHit(es, *view, glm::vec2(x + 0.5f, y + 0.5f));
                covered += bool(hit);
                g.position.push_back(hit ? glm::vec4(hit->position, 1.0f) : glm::vec4(0.0f));
                g.geoNormal.push_back(hit ? hit->normal : glm::vec3(0.0f));
            }
        }
        std::printf("covered pixels: %.1f %%\n", 100.0 * double(covered) / (1920.0 * 1080.0));
        for (int spp : {1, 32}) {
            t = Clock::now();
            auto r = reference::traceSameSamples(es, g, *view, spp, opt);
            double sec = secondsSince(t);
            double lit = 0;
            for (float v : r.visibility.data) lit += v;
            std::printf(
                "same samples %d spp: %.2f s, %.1f M shadow rays, %.2f M rays/s, "
                "%.2f M samples/s, mean visibility %.3f\n",
                spp, sec, stats.shadowRays / 1e6, double(stats.shadowRays) / sec / 1e6,
                1920.0 * 1080.0 * spp / sec / 1e6, lit / double(r.visibility.data.size()));
        }
    }
}

}  // namespace shadowlab::test
