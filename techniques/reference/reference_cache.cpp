#include "techniques/reference/reference_cache.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "framework/metrics/image_io.h"
#include "framework/shadow/sampling.h"

namespace shadowlab::reference {

namespace {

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

uint64_t fnv1a(std::string_view text) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    return h;
}

}  // namespace

ReferenceCache::ReferenceCache(std::filesystem::path directory) : m_dir(std::move(directory)) {}

std::filesystem::path ReferenceCache::defaultDirectory() {
    if (auto p = envPath("SHADOWLAB_CACHE"); !p.empty()) return p;
    if (auto p = envPath("XDG_CACHE_HOME"); !p.empty()) return p / "shadowlab";
    if (auto p = envPath("HOME"); !p.empty()) return p / ".cache" / "shadowlab";
    return ".shadowlab-cache";
}

std::string ReferenceCache::key(uint64_t sceneHash, const render::FrameView& view,
                                std::string_view mode, int samples) {
    if (mode.empty()) throw std::invalid_argument("a reference cache mode must not be empty.");
    for (char c : mode) {
        bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
        if (!ok)
            throw std::invalid_argument("reference cache mode '" + std::string(mode) +
                                        "' may only contain a-z, 0-9 and '_'.");
    }
    std::string s = "shadowlab-reference;sampling=" + std::to_string(shadow::kSamplingVersion) +
                    ";tracer=" + std::to_string(kTracerVersion) +
                    ";scene=" + std::to_string(sceneHash) + ";mode=" + std::string(mode) +
                    ";samples=" + std::to_string(samples) + ";size=" + std::to_string(view.width) +
                    "x" + std::to_string(view.height) + ";camera=";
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
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(s)));
    return std::string(mode) + "-" + std::to_string(samples) + "-" + std::to_string(view.width) +
           "x" + std::to_string(view.height) + "-" + hex;
}

std::filesystem::path ReferenceCache::pathFor(const std::string& key) const {
    return m_dir / (key + ".exr");
}

std::optional<metrics::ImageF> ReferenceCache::load(const std::string& key) const {
    std::error_code ec;
    const auto path = pathFor(key);
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    try {
        metrics::ImageF img = metrics::readExr(path);
        if (img.channels != 1 || !img.consistent() || img.empty()) return std::nullopt;
        return img;
    } catch (const std::exception&) {
        return std::nullopt;  // corrupt or truncated: recompute (store replaces it atomically)
    }
}

void ReferenceCache::store(const std::string& key, const metrics::ImageF& image) const {
    std::error_code ec;
    std::filesystem::create_directories(m_dir, ec);
    if (ec) {
        throw std::runtime_error("cannot create the reference cache directory '" + m_dir.string() +
                                 "' (" + ec.message() + ").");
    }
    metrics::writeExr(pathFor(key), image, {"visibility"});
}

metrics::ImageF cachedTruth(const ReferenceCache& cache, const EmbreeScene& scene,
                            const render::FrameView& view, int raysPerPixel,
                            const TraceOptions& options) {
    const std::string k = ReferenceCache::key(scene.contentHash(), view, "truth", raysPerPixel);
    if (auto img = cache.load(k); img && img->width == view.width && img->height == view.height)
        return *img;
    metrics::ImageF img = traceTruth(scene, view, raysPerPixel, options);
    cache.store(k, img);
    return img;
}

}  // namespace shadowlab::reference
