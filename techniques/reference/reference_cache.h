#pragma once
// Disk cache of reference images (EXR, 1 channel float), keyed by everything a result depends
// on: the scene's contentHash, camera, light (geometry only: colour and intensity do not change
// visibility), resolution, mode, samples per pixel, and the versions of sampling.h
// (kSamplingVersion) and of the tracer (kTracerVersion). Directory: $SHADOWLAB_CACHE, else
// $XDG_CACHE_HOME/shadowlab, else $HOME/.cache/shadowlab, else ./.shadowlab-cache.
// Unreadable or corrupt entries are ignored (load returns nothing, the caller recomputes);
// writes are atomic (metrics::writeExr writes a temporary file and renames it).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "framework/metrics/image.h"
#include "framework/render/frame_view.h"
#include "techniques/reference/reference_tracer.h"

namespace shadowlab::reference {

// Bump when the tracer's results change for the same inputs (a fix, a new ray rule).
inline constexpr int kTracerVersion = 1;

class ReferenceCache {
  public:
    explicit ReferenceCache(std::filesystem::path directory = defaultDirectory());

    static std::filesystem::path defaultDirectory();
    const std::filesystem::path& directory() const { return m_dir; }

    // mode: a short name made of [a-z0-9_] ("truth", "same"); samples: N or spp. The key is a
    // file name: "<mode>-<samples>-<w>x<h>-<16 hex digits>".
    static std::string key(uint64_t sceneHash, const render::FrameView& view, std::string_view mode,
                           int samples);

    // The cached image, or nothing when absent, unreadable, corrupt or not 1 channel.
    std::optional<metrics::ImageF> load(const std::string& key) const;
    // Creates the directory if needed. Throws std::runtime_error when the file cannot be written.
    void store(const std::string& key, const metrics::ImageF& image) const;

    std::filesystem::path pathFor(const std::string& key) const;

  private:
    std::filesystem::path m_dir;
};

// traceTruth through the cache: loads the entry when present and of the view's size, else traces
// and stores it.
metrics::ImageF cachedTruth(const ReferenceCache& cache, const EmbreeScene& scene,
                            const render::FrameView& view, int raysPerPixel,
                            const TraceOptions& options = {});

}  // namespace shadowlab::reference
