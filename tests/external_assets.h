#pragma once
// The third-party scenes the project's tests use by path, never copied in (../shared/
// assets-external: a checkout without it still passes, skipping what needs them). Where the
// folder is there (every CI run), a scene a test names must be in it: a missing one fails the
// test instead of quietly shrinking it.

#include <cstdlib>
#include <filesystem>
#include <optional>

#include <gtest/gtest.h>

namespace shadowlab::test {

// $SHADOWLAB_ASSETS_EXTERNAL, else ../shared/assets-external beside the checkout, else
// /work/shared/assets-external (where a fresh clone in /tmp finds it); empty when none is a
// folder.
inline std::filesystem::path externalAssetsRoot() {
    std::error_code ec;
    if (const char* env = std::getenv("SHADOWLAB_ASSETS_EXTERNAL"); env && *env)
        return std::filesystem::is_directory(env, ec) ? std::filesystem::path(env)
                                                      : std::filesystem::path();
    for (const std::filesystem::path& p :
         {std::filesystem::path(SHADOWLAB_SOURCE_DIR) / "../shared/assets-external",
          std::filesystem::path("/work/shared/assets-external")})
        if (std::filesystem::is_directory(p, ec)) return p;
    return {};
}

// Whether the shipped scene files that name third-party models (assets/scenes: lamp, scooter,
// the sponza views) can load them: they name them relative to the checkout, ../shared beside
// it, which a clone elsewhere lacks even where externalAssetsRoot() finds the folder.
inline bool sceneFilesReachExternalAssets() {
    std::error_code ec;
    return std::filesystem::is_directory(
        std::filesystem::path(SHADOWLAB_SOURCE_DIR) / "../shared/assets-external", ec);
}

// The scene at `relative` under the root; nothing without the root (the caller skips), and a
// test failure when the root is there but the scene is not.
inline std::optional<std::filesystem::path> externalAsset(const std::filesystem::path& relative) {
    const std::filesystem::path root = externalAssetsRoot();
    if (root.empty()) return std::nullopt;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(root / relative, ec)) {
        ADD_FAILURE() << (root / relative) << " is missing from " << root
                      << ", which the tests rely on.";
        return std::nullopt;
    }
    return root / relative;
}

}  // namespace shadowlab::test
