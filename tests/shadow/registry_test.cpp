// A technique registered here, in the test, with one line: it must appear in the technique
// listing and be usable from the command line with its parameters, with no other edit.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/shadowlab/cli.h"
#include "framework/graph/typed_pass.h"
#include "framework/metrics/image_io.h"
#include "framework/render/shade_pass.h"
#include "framework/shadow/registry.h"

namespace shadowlab::shadow {

namespace {

// Visibility = `level` everywhere: real passes through the graph, nothing else.
class DummyTechnique final : public ShadowTechnique {
  public:
    explicit DummyTechnique(const ParamSet& params) : m_level(float(params.getFloat("level"))) {}
    TechniqueOutput addPasses(FrameContext& ctx) override {
        graph::ImageHandle vis = ctx.graph.createImage(
            "visibility/dummy", {ctx.view.width, ctx.view.height, 1, render::kVisibilityFormat});
        struct Data {
            graph::ImageHandle out;
        };
        float level = m_level;
        const Data& d = graph::addTypedPass<Data>(
            ctx.graph, "dummy.fill", graph::PassKind::Transfer,
            [&](graph::PassBuilder& b, Data& data) {
                data.out = b.write(vis, graph::Usage::TransferDst, graph::Contents::Discard);
            },
            [level](const Data& data, graph::PassContext& pc) {
                VkClearColorValue c{};
                c.float32[0] = level;
                VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                vkCmdClearColorImage(pc.commandBuffer(), pc.image(data.out),
                                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &c, 1, &range);
            });
        return {d.out, {}};
    }
    std::map<std::string, double> counters() const override { return {{"fills", 1.0}}; }

  private:
    float m_level;
};

const TechniqueInfo kDummy{
    "dummy",
    "test technique: constant visibility",
    {ParamDecl::real("level", 1.0, 0.0, 1.0, "the visibility everywhere")},
    [](gpu::Device&, const ParamSet& p) { return std::make_unique<DummyTechnique>(p); }};
SHADOWLAB_REGISTER_TECHNIQUE(kDummy);

std::string capture(const std::vector<std::string>& args, int* code) {
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    *code = app::runCli(args);
    std::string out = testing::internal::GetCapturedStdout();
    return out + testing::internal::GetCapturedStderr();
}

}  // namespace

TEST(Registry, DummyTechniqueIsListedWithItsParameters) {
    int code = -1;
    std::string out = capture({"techniques"}, &code);
    EXPECT_EQ(code, 0);
    EXPECT_NE(out.find("dummy: test technique"), std::string::npos) << out;
    EXPECT_NE(out.find("--set dummy.level=<float>  default 1, 0..1"), std::string::npos) << out;
}

TEST(Registry, DummyTechniqueRunsFromTheCommandLine) {
    namespace fs = std::filesystem;
    fs::path out = fs::temp_directory_path() / "shadowlab_test_dummy";
    fs::remove_all(out);
    int code = -1;
    std::string log = capture(
        {"render", "--technique", "dummy", "--set", "dummy.level=0.25", "--width", "40", "--height",
         "30", "--frames", "1", "--warmup", "0", "--validation", "--out", out.string()},
        &code);
    ASSERT_EQ(code, 0) << log;
    metrics::ImageF vis = metrics::readExr(out / "visibility.exr");
    ASSERT_EQ(vis.pixelCount(), 40u * 30u);
    for (float v : vis.data) ASSERT_EQ(v, 0.25f);
    metrics::ImageF png = metrics::readPng(out / "visibility.png");
    EXPECT_NEAR(png.data[0], 0.25f, 1.0f / 65535.0f);
    std::ifstream in(out / "stats.json");
    nlohmann::json stats = nlohmann::json::parse(in);
    EXPECT_EQ(stats["technique"], "dummy");
    EXPECT_DOUBLE_EQ(stats["params"]["level"].get<double>(), 0.25);
    EXPECT_EQ(stats["counters"]["fills"], 1.0);
    bool found = false;
    for (const auto& p : stats["passes"])
        found |= p["name"] == "dummy.fill" && p["technique"] == true;
    EXPECT_TRUE(found) << stats.dump();
    for (const char* key : {"device", "passes", "total_gpu_ms", "memory_bytes"})
        EXPECT_TRUE(stats.contains(key));
    EXPECT_GT(stats["memory_bytes"].get<uint64_t>(), 0u)
        << "its visibility image is technique memory";
}

TEST(Registry, InvalidParameterIsRefusedBeforeRendering) {
    namespace fs = std::filesystem;
    fs::path out = fs::temp_directory_path() / "shadowlab_test_dummy_bad";
    fs::remove_all(out);
    int code = -1;
    std::string log = capture(
        {"render", "--technique", "dummy", "--set", "dummy.level=2", "--out", out.string()}, &code);
    EXPECT_NE(code, 0);
    EXPECT_NE(log.find("parameter 'dummy.level' must be 0..1, got 2"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(out));
    log = capture({"render", "--technique", "nosuch", "--out", out.string()}, &code);
    EXPECT_NE(code, 0);
    EXPECT_NE(log.find("unknown technique 'nosuch' (known: "), std::string::npos) << log;
}

TEST(Registry, DuplicateAndMalformedRegistrationsAreRejected) {
    EXPECT_THROW(Registry::instance().add(kDummy), std::logic_error);
    TechniqueInfo bad = kDummy;
    bad.name = "has.dot";
    EXPECT_THROW(Registry::instance().add(bad), std::logic_error);
}

}  // namespace shadowlab::shadow
