// `shadowlab render` end to end: outputs and their contract, and bad input that must fail
// cleanly (one sentence, non-zero exit, nothing written).

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/shadowlab/render_command.h"
#include "framework/metrics/image_io.h"
#include "tests/apps/cli_test_util.h"

namespace fs = std::filesystem;

namespace shadowlab::test {

TEST(RenderCommand, WritesLitImageGBufferAndStats) {
    app::RenderOptions opt;
    opt.outDir = freshDir("render");
    opt.width = 160;
    opt.height = 90;
    opt.validation = true;
    opt.warmup = 1;
    opt.frames = 2;
    opt.sets = {"reference.cache=false"};  // a stale cache entry must not hide a tracer change
    app::RenderResult r = app::runRender(opt);

    metrics::ImageF lit = metrics::readPng(opt.outDir / "lit.png");
    EXPECT_EQ(lit.width, 160u);
    EXPECT_EQ(lit.height, 90u);
    std::vector<std::string> channels;
    metrics::ImageF gb = metrics::readExr(opt.outDir / "gbuffer.exr", &channels);
    EXPECT_EQ(gb.channels, 8u);
    EXPECT_EQ(channels.front(), "P.X");
    // The default scene fills part of the frame: some pixels covered, some background.
    size_t covered = 0;
    for (size_t i = 0; i < gb.pixelCount(); ++i) covered += gb.data[i * 8 + 3] > 0.0f;
    EXPECT_GT(covered, gb.pixelCount() / 10);
    EXPECT_LT(covered, gb.pixelCount());

    auto stats = nlohmann::json::parse(readFile(opt.outDir / "stats.json"));
    EXPECT_EQ(stats["device"], r.device);
    EXPECT_FALSE(stats["device"].get<std::string>().empty());
    std::vector<std::string> names;
    for (const auto& p : stats["passes"]) {
        names.push_back(p["name"]);
        EXPECT_GE(p["gpu_ms"].get<double>(), 0.0);
    }
    EXPECT_NE(std::find(names.begin(), names.end(), "gbuffer"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "shade"), names.end());
    EXPECT_GT(stats["total_gpu_ms"].get<double>(), 0.0);
    EXPECT_TRUE(fs::exists(opt.outDir / "graph.dot"));
    for (const auto& e : fs::directory_iterator(opt.outDir))
        EXPECT_NE(e.path().extension(), ".tmp") << e.path();
    // An opaque scene allocates nothing for alpha tests.
    EXPECT_EQ(stats["memory"]["scene_alpha"], 0);
    EXPECT_EQ(stats["alpha_textures"]["uploaded"], 0);
}

// A scene with alpha-tested leaf cards reports what its alpha data costs: one texture (the
// leaf, 128^2 bytes), the material table and a {uv, material} per vertex.
TEST(RenderCommand, AlphaTestedSceneReportsItsAlphaMemory) {
    app::RenderOptions opt;
    opt.outDir = freshDir("render-alpha");
    opt.scenePath = fs::path(SHADOWLAB_SOURCE_DIR) / "assets/scenes/foliage.json";
    opt.width = 160;
    opt.height = 90;
    opt.warmup = 0;
    opt.frames = 1;
    opt.technique = "izb";
    app::runRender(opt);
    auto stats = nlohmann::json::parse(readFile(opt.outDir / "stats.json"));
    EXPECT_EQ(stats["alpha_textures"]["uploaded"], 1);
    EXPECT_EQ(stats["alpha_textures"]["unreadable"], 0);
    EXPECT_GE(stats["memory"]["scene_alpha"].get<double>(), 128.0 * 128.0);
    EXPECT_LT(stats["memory"]["scene_alpha"].get<double>(), stats["memory"]["scene"].get<double>());
}

// The foundation's scale target: 4M triangles at 1280x720 on lavapipe (a few seconds a frame).
TEST(RenderCommand, FourMillionTriangleHairballRenders) {
    fs::path dir = freshDir("hairball4m");
    fs::create_directories(dir);
    std::ofstream(dir / "hairball.json") << R"({
        "procedural": [ { "type": "hairball", "seed": 3, "triangles": 4000000 } ],
        "camera": { "position": [12, 10, 12], "target": [0, 6, 0], "fovY": 45 } })";
    app::RenderOptions opt;
    opt.scenePath = dir / "hairball.json";
    opt.technique = "none";  // the G-buffer at scale is what this checks
    opt.outDir = dir / "out";
    opt.warmup = 0;
    opt.frames = 1;
    app::RenderResult r = app::runRender(opt);
    ASSERT_FALSE(r.passes.empty());
    EXPECT_EQ(r.passes.front().name, "gbuffer");
    EXPECT_GT(r.passes.front().gpuMs, 0.0);
    EXPECT_GT(r.sceneBytes, 3'600'000u * 3 * 4) << "about 4M triangles must have been uploaded";
    metrics::ImageF lit = metrics::readPng(opt.outDir / "lit.png");
    EXPECT_EQ(lit.width, 1280u);
    EXPECT_EQ(lit.height, 720u);
}

TEST(RenderCommand, MissingSceneFileFailsWithOneSentenceAndWritesNothing) {
    fs::path out = freshDir("missing");
    CommandResult r = runCli("render --scene /nonexistent/dir/scene.gltf --out " + out.string());
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("scene.gltf"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

// Exit code 2 for a wrong command line, 1 for what fails while running (a device, a scene);
// one line either way, and nothing written.
TEST(RenderCommand, BadArgumentsFailCleanly) {
    fs::path out = freshDir("badargs");
    for (const char* args :
         {"render --width 0", "render --height -3", "render --width abc", "render --frobnicate",
          "nosuchcommand", "render --width 20000", "render --technique izb --set izb.grid=10",
          "render --technique izb --set izb.grid=99999",
          "render --technique izb --set izb.epsilon=nan", "render --technique izb --set izb.spp=7",
          "render --technique izb --set izb.hotspot=-1", "render --set nosuch.param=1"}) {
        CommandResult r = runCli(std::string(args) + " --out " + out.string());
        EXPECT_EQ(r.exitCode, 2) << args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
        EXPECT_FALSE(fs::exists(out)) << args;
    }
    for (const char* args : {"render --device no-such-device-xyz", "render --scene /tmp"}) {
        CommandResult r = runCli(std::string(args) + " --out " + out.string());
        EXPECT_EQ(r.exitCode, 1) << args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
        EXPECT_FALSE(fs::exists(out)) << args;
    }
}

// --opt=VALUE is --opt VALUE, and booleans take every spelling (izb.cull=no, --validation=yes).
TEST(RenderCommand, EqualsFormsAndBooleanSpellings) {
    const fs::path out = freshDir("equals");
    CommandResult r = runCli(
        "render --width=40 --height=24 --technique=izb --set=izb.cull=no "
        "--set izb.nlcull=off --validation=yes --frames=1 --warmup=0 --out=" +
        out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto stats = nlohmann::json::parse(readFile(out / "stats.json"));
    EXPECT_EQ(stats["width"], 40);
    EXPECT_EQ(stats["height"], 24);
    EXPECT_EQ(stats["technique"], "izb");
    EXPECT_EQ(stats["params"]["cull"], false);
    EXPECT_EQ(stats["params"]["nlcull"], false);
    EXPECT_EQ(stats["frames"], 1);
}

// stdout and stderr into one file keep their order: what was printed before the error comes
// before it (stdout is line-buffered and flushed before every error).
TEST(RenderCommand, ALogOfBothStreamsIsInOrder) {
    const fs::path out = freshDir("order");
    const CommandResult r = runCliLog(
        "bench --technique izb --scene /no/such/scene.glb --size 32x18 --frames 1 --warmup 0 "
        "--out " +
        out.string() + ".json");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    const size_t device = r.out.find("device: "), error = r.out.find("shadowlab: error: ");
    ASSERT_NE(device, std::string::npos) << r.out;
    ASSERT_NE(error, std::string::npos) << r.out;
    EXPECT_LT(device, error) << r.out;
    EXPECT_NE(r.out.find("such/scene.glb"), std::string::npos) << r.out;
}

// A frame the device cannot hold (16384^2: its G-buffer alone is 10 GiB, over lavapipe's 2 GiB
// allocations) is refused before the scene is uploaded, whatever the technique: exit code 1,
// one sentence with the sizes, no Vulkan call or source path, nothing written.
TEST(RenderCommand, OversizedFrameIsRefusedWithTheSizes) {
    fs::path out = freshDir("oversized");
    for (const char* technique : {"izb", "shadowmap", "reference", "none"}) {
        CommandResult r = runCli(std::string("render --width 16384 --height 16384 --technique ") +
                                 technique + " --out " + out.string());
        EXPECT_EQ(r.exitCode, 1) << technique << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << technique << ": " << r.err;
        EXPECT_NE(r.err.find("16384x16384"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(" MiB"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("allows at most"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("Vulkan call"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find(".cpp"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out / "stats.json")) << technique;
    }
}

// An output folder that cannot be made is refused before any GPU work, with one sentence,
// and nothing is left behind (/proc refuses new entries even to root).
TEST(RenderCommand, UnwritableOutputFolderIsRefusedFirst) {
    const fs::path file = freshDir("unwritable_file");
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "not a folder";
    for (const fs::path& out : {fs::path("/proc/shadowlab_render_test"), file / "sub"}) {
        CommandResult r = runCli("render --width 32 --height 18 --out " + out.string());
        EXPECT_NE(r.exitCode, 0) << out;
        EXPECT_NE(r.err.find("cannot write the output folder '" + out.string() + "'"),
                  std::string::npos)
            << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(out)) << out;
    }
    EXPECT_TRUE(fs::is_regular_file(file));
}

}  // namespace shadowlab::test
