#pragma once
// Disk cache of reference images (EXR, 1 channel float), keyed by everything a result depends
// on: the scene's contentHash, camera, light (geometry only: colour and intensity do not change
// visibility), resolution, mode, samples per pixel, the name of the device that rendered the
// frame, for same-samples a hash of the G-buffer samples traced (gbufferHash), Embree's version,
// and kTracerSourceHash: a SHA-256 of the tracer's sources (this folder, sampling.h, the camera
// maths) that the build computes (techniques/reference/CMakeLists.txt), so an edit to them makes
// every entry stale without a hand-bumped version.
// An entry stores its whole key text in the EXR header; load ignores a file whose text differs
// (written by another key format, or a name collision), so a stale entry is never used.
// Directory: $SHADOWLAB_CACHE, else $XDG_CACHE_HOME/shadowlab, else $HOME/.cache/shadowlab,
// else ./.shadowlab-cache (every test has its own: tests/CMakeLists.txt).
// Unreadable or corrupt entries are ignored (load returns nothing, the caller recomputes);
// writes are atomic (metrics::writeExr writes a temporary file and renames it).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "framework/metrics/image.h"
#include "framework/render/frame_view.h"
#include "techniques/reference/reference_tracer.h"

namespace shadowlab::reference {

// What a cache entry depends on besides the view, the tracer's sources and Embree's version.
struct KeyInputs {
    uint64_t sceneHash = 0;  // EmbreeScene::contentHash
    std::string mode;        // [a-z0-9_] only: "truth", "same"
    int samples = 0;         // truth: rays per pixel; same samples: spp
    std::string device;      // gpu::DeviceInfo::name of the device that rendered the frame
    // Same samples: gbufferHash of the samples traced. Truth reads no G-buffer: none.
    std::optional<uint64_t> gbuffer;
};

struct CacheKey {
    std::string name;  // the file name without ".exr": "<mode>-<samples>-<w>x<h>-<16 hex>"
    std::string text;  // every input, exactly (hex floats); stored in the entry, compared on load
};

// A hash of the samples the same-samples tracer reads: the size and every bit of the positions
// (4 floats a pixel) and geometric normals (3 floats a pixel). Any one changed word changes it.
uint64_t gbufferHash(uint32_t width, uint32_t height, std::span<const float> position,
                     std::span<const float> geoNormal);

class ReferenceCache {
  public:
    explicit ReferenceCache(std::filesystem::path directory = defaultDirectory());

    static std::filesystem::path defaultDirectory();
    const std::filesystem::path& directory() const { return m_dir; }

    // Throws std::invalid_argument for a mode outside [a-z0-9_]+.
    static CacheKey key(const KeyInputs& inputs, const render::FrameView& view);

    // The cached image, or nothing when absent, unreadable, corrupt, not 1 channel, or written
    // under another key text.
    std::optional<metrics::ImageF> load(const CacheKey& key) const;
    // Creates the directory if needed. Throws std::runtime_error when the file cannot be written.
    void store(const CacheKey& key, const metrics::ImageF& image) const;

    std::filesystem::path pathFor(const CacheKey& key) const;

  private:
    std::filesystem::path m_dir;
};

// traceTruth through the cache: loads the entry when present and of the view's size, else traces
// and stores it. device: the name of the device the caller renders with (KeyInputs::device).
metrics::ImageF cachedTruth(const ReferenceCache& cache, const EmbreeScene& scene,
                            const render::FrameView& view, int raysPerPixel,
                            const std::string& device, const TraceOptions& options = {});

}  // namespace shadowlab::reference
