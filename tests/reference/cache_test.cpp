// ReferenceCache: keys (every input, one ulp of one G-buffer sample), round trip, corrupt and
// stale entries, and cachedTruth.

#include <cmath>
#include <fstream>
#include <set>

#include <unistd.h>

#include <gtest/gtest.h>

#include "framework/metrics/image_io.h"
#include "techniques/reference/reference_cache.h"
#include "tests/reference/reference_scenes.h"

namespace shadowlab::test {

namespace {

std::filesystem::path freshDir(const char* name) {
    auto dir = std::filesystem::temp_directory_path() /
               ("shadowlab-cache-test-" + std::string(name) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    return dir;
}

render::FrameView smallView(const view::Light& light) {
    scene::Scene s = emptyScene("x");
    return lookAtView(s, {0, 3, 4}, {0, 0, 0}, light, 16, 12);
}

// A small G-buffer of made-up samples: the hash sees bits, not geometry.
struct Samples {
    uint32_t w = 8, h = 6;
    std::vector<float> position = std::vector<float>(size_t(8) * 6 * 4);
    std::vector<float> normal = std::vector<float>(size_t(8) * 6 * 3);
    Samples() {
        for (size_t i = 0; i < position.size(); ++i) position[i] = 0.37f * float(i) - 3.0f;
        for (size_t i = 0; i < normal.size(); ++i) normal[i] = float(i % 3 == 1);
    }
    uint64_t hash() const { return reference::gbufferHash(w, h, position, normal); }
};

reference::KeyInputs inputs(uint64_t scene, const char* mode, int samples) {
    return {scene, mode, samples, "llvmpipe (LLVM 15.0.6, 256 bits)", std::nullopt};
}

}  // namespace

TEST(ReferenceCache, KeysChangeWithEveryInput) {
    using reference::ReferenceCache;
    view::Light sun = sunFrom(0.5f, 0.3f);
    render::FrameView v = smallView(sun);
    const reference::CacheKey k = ReferenceCache::key(inputs(42, "truth", 4), v);
    EXPECT_EQ(k.name, ReferenceCache::key(inputs(42, "truth", 4), v).name) << "deterministic";
    EXPECT_EQ(k.name.rfind("truth-4-16x12-", 0), 0u) << k.name;
    std::set<std::string> keys{k.name};
    keys.insert(ReferenceCache::key(inputs(43, "truth", 4), v).name);
    keys.insert(ReferenceCache::key(inputs(42, "same", 4), v).name);
    keys.insert(ReferenceCache::key(inputs(42, "truth", 8), v).name);
    keys.insert(
        ReferenceCache::key(inputs(42, "truth", 4), smallView(sunFrom(0.5f, 0.30001f))).name);
    render::FrameView moved = v;
    moved.camera.position.x += 1e-9;
    keys.insert(ReferenceCache::key(inputs(42, "truth", 4), moved).name);
    render::FrameView bigger = v;
    bigger.width = 17;
    keys.insert(ReferenceCache::key(inputs(42, "truth", 4), bigger).name);
    reference::KeyInputs otherDevice = inputs(42, "truth", 4);
    otherDevice.device = "NVIDIA GeForce RTX 4090";
    keys.insert(ReferenceCache::key(otherDevice, v).name);
    reference::KeyInputs withSamples = inputs(42, "truth", 4);
    withSamples.gbuffer = 0;  // a G-buffer hash of 0 is not the same as none
    keys.insert(ReferenceCache::key(withSamples, v).name);
    EXPECT_EQ(keys.size(), 9u);
    render::FrameView brighter = v;
    brighter.light.intensity *= 2.0f;  // colour and intensity do not change visibility
    EXPECT_EQ(ReferenceCache::key(inputs(42, "truth", 4), brighter).name, k.name);
    EXPECT_THROW(ReferenceCache::key(inputs(42, "../x", 4), v), std::invalid_argument);
    // The build's hash of the tracer's sources is in every key: 16 hex digits.
    const size_t at = k.text.find(";tracer=");
    ASSERT_NE(at, std::string::npos) << k.text;
    const std::string tracer = k.text.substr(at + 8, 17);
    EXPECT_EQ(tracer.find_first_not_of("0123456789abcdef"), 16u) << k.text;
}

TEST(ReferenceCache, GbufferHashSeesOneUlpAndTheSize) {
    const Samples base;
    const uint64_t h = base.hash();
    EXPECT_EQ(Samples().hash(), h) << "deterministic";
    std::set<uint64_t> hashes{h};
    for (size_t i : {size_t(0), size_t(101), base.position.size() - 1}) {
        Samples s;
        s.position[i] = std::nextafter(s.position[i], 1e30f);  // one ulp
        hashes.insert(s.hash());
    }
    for (size_t i : {size_t(1), base.normal.size() - 1}) {
        Samples s;
        s.normal[i] = std::nextafter(s.normal[i], -1e30f);
        hashes.insert(s.hash());
    }
    Samples transposed;  // the same floats as 6 x 8 pixels
    std::swap(transposed.w, transposed.h);
    hashes.insert(transposed.hash());
    Samples swapped;  // two whole samples trade places
    std::swap_ranges(swapped.position.begin(), swapped.position.begin() + 4,
                     swapped.position.begin() + 4);
    hashes.insert(swapped.hash());
    EXPECT_EQ(hashes.size(), 8u);

    // ... and so does the same-samples key, at every spp.
    const render::FrameView v = smallView(sunFrom(0.4f, 0.2f));
    Samples moved;
    moved.position[57] = std::nextafter(moved.position[57], 0.0f);
    std::set<std::string> keys;
    for (uint64_t g : {h, moved.hash()}) {
        for (int spp : {1, 32}) {
            reference::KeyInputs in = inputs(9, "same", spp);
            in.gbuffer = g;
            keys.insert(reference::ReferenceCache::key(in, v).name);
        }
    }
    EXPECT_EQ(keys.size(), 4u);
}

TEST(ReferenceCache, StaleEntriesAreNotUsed) {
    auto dir = freshDir("stale");
    reference::ReferenceCache cache(dir);
    const reference::CacheKey k =
        reference::ReferenceCache::key(inputs(7, "truth", 1), smallView(sunFrom(0.2f, 0.1f)));
    const metrics::ImageF marker(5, 3, 1, 0.25f);
    // An entry of the old format under this file name: the bare image, no key text.
    std::filesystem::create_directories(dir);
    metrics::writeExr(cache.pathFor(k), marker, {"visibility"});
    EXPECT_FALSE(cache.load(k));
    // An entry written for another key text under the same name (another format, a collision).
    cache.store({k.name, k.text + "x"}, marker);
    EXPECT_FALSE(cache.load(k));
    cache.store(k, marker);
    EXPECT_TRUE(cache.load(k));
    std::filesystem::remove_all(dir);
}

TEST(ReferenceCache, RoundTripAndCorruptEntriesAreIgnored) {
    auto dir = freshDir("roundtrip");
    reference::ReferenceCache cache(dir);
    const reference::CacheKey k =
        reference::ReferenceCache::key(inputs(7, "truth", 1), smallView(sunFrom(0.2f, 0.1f)));
    EXPECT_FALSE(cache.load(k)) << "empty cache";
    metrics::ImageF img(5, 3, 1);
    for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = float(i) / 7.0f;
    cache.store(k, img);
    auto back = cache.load(k);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->width, 5u);
    EXPECT_EQ(back->height, 3u);
    EXPECT_EQ(back->data, img.data);
    // Truncate the file: load must treat it as absent rather than throw.
    {
        std::ofstream f(cache.pathFor(k), std::ios::binary | std::ios::trunc);
        f << "not an exr file";
    }
    EXPECT_FALSE(cache.load(k));
    cache.store(k, img);  // replaced atomically
    EXPECT_TRUE(cache.load(k));
    std::filesystem::remove_all(dir);
}

TEST(ReferenceCache, CachedTruthTracesOnceAndDirectoryFollowsTheEnvironment) {
    auto dir = freshDir("truth");
    ::setenv("SHADOWLAB_CACHE", dir.c_str(), 1);
    EXPECT_EQ(reference::ReferenceCache::defaultDirectory(), dir);
    ::unsetenv("SHADOWLAB_CACHE");
    ::setenv("XDG_CACHE_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(reference::ReferenceCache::defaultDirectory(),
              std::filesystem::path("/tmp/xdg-test/shadowlab"));
    ::unsetenv("XDG_CACHE_HOME");

    scene::Scene s = emptyScene("box");
    addMesh(s, groundMesh(5.0f));
    scene::Mesh box;
    addBox(box, {-0.5f, 0, -0.5f}, {0.5f, 1, 0.5f});
    addMesh(s, std::move(box));
    reference::EmbreeScene es(s);
    render::FrameView view = lookAtView(s, {2, 3, 4}, {0, 0, 0}, sunFrom(0.5f, 0.7f), 32, 24);
    reference::ReferenceCache cache(dir);
    const std::string device = "llvmpipe (LLVM 15.0.6, 256 bits)";
    metrics::ImageF first = reference::cachedTruth(cache, es, view, 4, device);
    const reference::CacheKey k =
        reference::ReferenceCache::key({es.contentHash(), "truth", 4, device, {}}, view);
    ASSERT_TRUE(std::filesystem::exists(cache.pathFor(k)));
    // Overwrite the entry with a marker: a second call must return the cached image.
    metrics::ImageF marker(32, 24, 1, 0.25f);
    cache.store(k, marker);
    EXPECT_EQ(reference::cachedTruth(cache, es, view, 4, device).data, marker.data);
    EXPECT_EQ(reference::traceTruth(es, view, 4).data, first.data);
    // Another device's frame does not see this device's entry, and a stale file (the bare
    // image, as the old key format wrote it) is traced again, not returned.
    EXPECT_EQ(reference::cachedTruth(cache, es, view, 4, "another device").data, first.data);
    metrics::writeExr(cache.pathFor(k), marker, {"visibility"});
    EXPECT_EQ(reference::cachedTruth(cache, es, view, 4, device).data, first.data);
    // A scene change changes the hash.
    s.meshes[1].positions[0].y += 0.01f;
    EXPECT_NE(reference::EmbreeScene(s).contentHash(), es.contentHash());
    std::filesystem::remove_all(dir);
}

}  // namespace shadowlab::test
