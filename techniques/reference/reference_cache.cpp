#include "techniques/reference/reference_cache.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include <embree3/rtcore_config.h>

#include "framework/metrics/image_io.h"
#include "generated/tracer_source_hash.h"

namespace shadowlab::reference {

namespace {

// The entry's header attribute holding its key text.
constexpr const char* kKeyAttribute = "shadowlab.referenceKey";

std::filesystem::path envPath(const char* name) {
    const char* v = std::getenv(name);
    return v && *v ? std::filesystem::path(v) : std::filesystem::path();
}

// Exact text of a float/double (hex float), so that keys differ whenever the bits differ.
void put(std::string& s, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a,", v);
    s += buf;
}
void put(std::string& s, const glm::vec3& v) {
    for (int i = 0; i < 3; ++i) put(s, double(v[i]));
}
void put(std::string& s, const glm::dvec3& v) {
    for (int i = 0; i < 3; ++i) put(s, v[i]);
}

std::string hex64(uint64_t v) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(v));
    return hex;
}

uint64_t fnv1a(std::string_view text) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    return h;
}

// Bulk data (tens of MiB a frame) in four lanes of 8-byte words: lane = rotl((lane ^ word) *
// odd, 31). Each step is a bijection of the lane for a given word, and so is the final fold, so
// changing any one word changes the result; four lanes keep the multiply's latency off the
// critical path (1080p's 56 MiB of samples: see docs/ARCHITECTURE.md, "The reference cache").
class WordHash {
  public:
    void add(const void* data, size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        size_t i = 0;
        for (; i + 32 <= bytes; i += 32) {
            for (int k = 0; k < 4; ++k) {
                uint64_t w;
                std::memcpy(&w, p + i + 8 * k, 8);
                m_lane[k] = step(m_lane[k], w);
            }
        }
        for (; i < bytes; ++i) m_lane[0] = step(m_lane[0], p[i]);
        m_bytes += bytes;
    }
    uint64_t value() const {
        uint64_t h = step(kMul, m_bytes);
        for (uint64_t lane : m_lane) h = step(h, lane);
        return h;
    }

  private:
    static constexpr uint64_t kMul = 0x9e3779b97f4a7c15ull;  // odd: multiplying is a bijection
    static uint64_t step(uint64_t lane, uint64_t word) {
        const uint64_t x = (lane ^ word) * kMul;
        return (x << 31) | (x >> 33);
    }
    uint64_t m_lane[4] = {1, 2, 3, 4};
    uint64_t m_bytes = 0;
};

void checkMode(std::string_view mode) {
    if (mode.empty()) throw std::invalid_argument("a reference cache mode must not be empty.");
    for (char c : mode) {
        bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
        if (!ok)
            throw std::invalid_argument("reference cache mode '" + std::string(mode) +
                                        "' may only contain a-z, 0-9 and '_'.");
    }
}

}  // namespace

uint64_t gbufferHash(uint32_t width, uint32_t height, std::span<const float> position,
                     std::span<const float> geoNormal) {
    WordHash h;
    const uint32_t size[2] = {width, height};
    h.add(size, sizeof size);
    h.add(position.data(), position.size_bytes());
    h.add(geoNormal.data(), geoNormal.size_bytes());
    return h.value();
}

ReferenceCache::ReferenceCache(std::filesystem::path directory) : m_dir(std::move(directory)) {}

std::filesystem::path ReferenceCache::defaultDirectory() {
    if (auto p = envPath("SHADOWLAB_CACHE"); !p.empty()) return p;
    if (auto p = envPath("XDG_CACHE_HOME"); !p.empty()) return p / "shadowlab";
    if (auto p = envPath("HOME"); !p.empty()) return p / ".cache" / "shadowlab";
    return ".shadowlab-cache";
}

CacheKey ReferenceCache::key(const KeyInputs& in, const render::FrameView& view) {
    checkMode(in.mode);
    const std::string size = std::to_string(view.width) + "x" + std::to_string(view.height);
    std::string s =
        std::string("shadowlab-reference;tracer=") + kTracerSourceHash +
        ";embree=" RTC_VERSION_STRING ";device=" + in.device + ";scene=" + hex64(in.sceneHash) +
        ";gbuffer=" + (in.gbuffer ? hex64(*in.gbuffer) : std::string("none")) + ";mode=" + in.mode +
        ";samples=" + std::to_string(in.samples) + ";size=" + size + ";camera=";
    const view::Camera& c = view.camera;
    put(s, c.position);
    put(s, c.forward);
    put(s, c.up);
    put(s, c.fovY);
    put(s, c.nearPlane);
    put(s, c.farPlane);
    const view::Light& l = view.light;
    s += ";light=" + std::to_string(int(l.type)) + ",";
    put(s, l.direction);
    if (l.type == view::LightType::Spot) {
        put(s, l.position);
        put(s, l.coneAngle);
    }
    std::string name =
        in.mode + "-" + std::to_string(in.samples) + "-" + size + "-" + hex64(fnv1a(s));
    return {std::move(name), std::move(s)};
}

std::filesystem::path ReferenceCache::pathFor(const CacheKey& key) const {
    return m_dir / (key.name + ".exr");
}

std::optional<metrics::ImageF> ReferenceCache::load(const CacheKey& key) const {
    std::error_code ec;
    const auto path = pathFor(key);
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    try {
        metrics::ExrAttributes attributes;
        metrics::ImageF img = metrics::readExr(path, nullptr, &attributes);
        if (img.channels != 1 || !img.consistent() || img.empty()) return std::nullopt;
        auto stored = attributes.find(kKeyAttribute);
        if (stored == attributes.end() || stored->second != key.text) return std::nullopt;
        return img;
    } catch (const std::exception&) {
        return std::nullopt;  // corrupt or truncated: recompute (store replaces it atomically)
    }
}

void ReferenceCache::store(const CacheKey& key, const metrics::ImageF& image) const {
    std::error_code ec;
    std::filesystem::create_directories(m_dir, ec);
    if (ec) {
        throw std::runtime_error("cannot create the reference cache directory '" + m_dir.string() +
                                 "' (" + ec.message() + ").");
    }
    metrics::writeExr(pathFor(key), image, {"visibility"}, {{kKeyAttribute, key.text}});
}

metrics::ImageF cachedTruth(const ReferenceCache& cache, const EmbreeScene& scene,
                            const render::FrameView& view, int raysPerPixel,
                            const std::string& device, const TraceOptions& options) {
    const CacheKey k =
        ReferenceCache::key({scene.contentHash(), "truth", raysPerPixel, device, {}}, view);
    if (auto img = cache.load(k); img && img->width == view.width && img->height == view.height)
        return *img;
    metrics::ImageF img = traceTruth(scene, view, raysPerPixel, options);
    cache.store(k, img);
    return img;
}

}  // namespace shadowlab::reference
