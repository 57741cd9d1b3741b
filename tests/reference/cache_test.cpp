// ReferenceCache: keys, round trip, corrupt entries, and cachedTruth.

#include <fstream>
#include <set>

#include <unistd.h>

#include <gtest/gtest.h>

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

}  // namespace

TEST(ReferenceCache, KeysChangeWithEveryInput) {
    view::Light sun = sunFrom(0.5f, 0.3f);
    render::FrameView v = smallView(sun);
    const std::string k = reference::ReferenceCache::key(42, v, "truth", 4);
    EXPECT_EQ(k, reference::ReferenceCache::key(42, v, "truth", 4)) << "deterministic";
    EXPECT_EQ(k.rfind("truth-4-16x12-", 0), 0u) << k;
    std::set<std::string> keys{k};
    keys.insert(reference::ReferenceCache::key(43, v, "truth", 4));
    keys.insert(reference::ReferenceCache::key(42, v, "same", 4));
    keys.insert(reference::ReferenceCache::key(42, v, "truth", 8));
    keys.insert(reference::ReferenceCache::key(42, smallView(sunFrom(0.5f, 0.30001f)), "truth", 4));
    render::FrameView moved = v;
    moved.camera.position.x += 1e-9;
    keys.insert(reference::ReferenceCache::key(42, moved, "truth", 4));
    render::FrameView bigger = v;
    bigger.width = 17;
    keys.insert(reference::ReferenceCache::key(42, bigger, "truth", 4));
    EXPECT_EQ(keys.size(), 7u);
    render::FrameView brighter = v;
    brighter.light.intensity *= 2.0f;  // colour and intensity do not change visibility
    EXPECT_EQ(reference::ReferenceCache::key(42, brighter, "truth", 4), k);
    EXPECT_THROW(reference::ReferenceCache::key(42, v, "../x", 4), std::invalid_argument);
}

TEST(ReferenceCache, RoundTripAndCorruptEntriesAreIgnored) {
    auto dir = freshDir("roundtrip");
    reference::ReferenceCache cache(dir);
    const std::string k =
        reference::ReferenceCache::key(7, smallView(sunFrom(0.2f, 0.1f)), "truth", 1);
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
    metrics::ImageF first = reference::cachedTruth(cache, es, view, 4);
    const std::string k = reference::ReferenceCache::key(es.contentHash(), view, "truth", 4);
    ASSERT_TRUE(std::filesystem::exists(cache.pathFor(k)));
    // Overwrite the entry with a marker: a second call must return the cached image.
    metrics::ImageF marker(32, 24, 1, 0.25f);
    cache.store(k, marker);
    EXPECT_EQ(reference::cachedTruth(cache, es, view, 4).data, marker.data);
    EXPECT_EQ(reference::traceTruth(es, view, 4).data, first.data);
    // A scene change changes the hash.
    s.meshes[1].positions[0].y += 0.01f;
    EXPECT_NE(reference::EmbreeScene(s).contentHash(), es.contentHash());
    std::filesystem::remove_all(dir);
}

}  // namespace shadowlab::test
