#include "techniques/reference/embree_scene.h"

#include <cstring>
#include <optional>
#include <stdexcept>

namespace shadowlab::reference {

namespace {

struct Fnv1a {
    uint64_t h = 1469598103934665603ull;
    void bytes(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    }
    template <typename T>
    void value(const T& v) {
        bytes(&v, sizeof v);
    }
};

const char* errorName(RTCError code) {
    switch (code) {
        case RTC_ERROR_NONE:
            return "no error";
        case RTC_ERROR_UNKNOWN:
            return "unknown error";
        case RTC_ERROR_INVALID_ARGUMENT:
            return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION:
            return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY:
            return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU:
            return "unsupported CPU";
        case RTC_ERROR_CANCELLED:
            return "cancelled";
    }
    return "unrecognised error";
}

// Embree's filter for an alpha-tested mesh: a candidate hit where alpha.h's rule says
// transparent is rejected. Embree's u, v weigh vertices 1 and 2 (p = (1-u-v) p0 + u p1 + v p2).
void alphaFilter(const RTCFilterFunctionNArguments* args) {
    const auto* surface = static_cast<const scene::AlphaSurface*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const float u = RTCHitN_u(args->hit, args->N, i);
        const float v = RTCHitN_v(args->hit, args->N, i);
        if (!surface->opaque(RTCHitN_primID(args->hit, args->N, i), {1.0f - u - v, u, v}))
            args->valid[i] = 0;
    }
}

void hashAlpha(Fnv1a& hash, const scene::AlphaSurface& s) {
    hash.value(s.baseAlpha);
    hash.value(s.cutoff);
    hash.value(s.wrapU);
    hash.value(s.wrapV);
    if (!s.texture) return;
    hash.bytes(s.uvs->data(), s.uvs->size() * sizeof(glm::vec2));
    hash.value(s.texture->width);
    hash.value(s.texture->height);
    hash.bytes(s.texture->alpha.data(), s.texture->alpha.size());
}

}  // namespace

float EmbreeScene::scaleRadius(const scene::Scene& scene) {
    scene::Bounds b = scene.bounds();
    if (b.empty()) return 0.0f;
    return glm::length(glm::max(glm::abs(b.min), glm::abs(b.max)));
}

void EmbreeScene::onError(void* user, RTCError code, const char* message) {
    auto* self = static_cast<EmbreeScene*>(user);
    std::lock_guard lock(self->m_errorMutex);
    if (self->m_firstError.empty()) {
        self->m_firstError =
            std::string(errorName(code)) + (message ? std::string(": ") + message : "");
    }
}

void EmbreeScene::checkError(const char* what) const {
    RTCError code = m_device ? rtcGetDeviceError(m_device) : RTC_ERROR_UNKNOWN;
    std::string message;
    {
        std::lock_guard lock(m_errorMutex);
        message = m_firstError;
    }
    if (code == RTC_ERROR_NONE && message.empty()) return;
    if (message.empty()) message = errorName(code);
    throw std::runtime_error(std::string("Embree failed while ") + what + " (" + message + ").");
}

EmbreeScene::EmbreeScene(const scene::Scene& scene) : m_origin(scene.origin) {
    m_radius = scaleRadius(scene);
    size_t filteredMeshes = 0;  // m_alpha's elements are the filters' user data: no reallocation
    for (const scene::Mesh& m : scene.meshes)
        if (const auto a = scene::alphaSurface(scene, m); a && !a->uniform()) ++filteredMeshes;
    m_alpha.reserve(filteredMeshes);
    Fnv1a hash;
    hash.value(scene.origin);
    hash.value(uint64_t(scene.meshes.size()));
    for (const scene::Mesh& m : scene.meshes) {
        hash.value(uint64_t(m.positions.size()));
        hash.bytes(m.positions.data(), m.positions.size() * sizeof(glm::vec3));
        hash.value(uint64_t(m.indices.size()));
        hash.bytes(m.indices.data(), m.indices.size() * sizeof(uint32_t));
        if (const auto alpha = scene::alphaSurface(scene, m)) hashAlpha(hash, *alpha);
    }
    m_hash = hash.h;

    m_device = rtcNewDevice("verbose=0");
    if (!m_device) {
        throw std::runtime_error(std::string("Embree could not create a device (") +
                                 errorName(rtcGetDeviceError(nullptr)) + ").");
    }
    rtcSetDeviceErrorFunction(m_device, &EmbreeScene::onError, this);
    try {
        m_scene = rtcNewScene(m_device);
        checkError("creating the scene");
        rtcSetSceneFlags(m_scene,
                         RTC_SCENE_FLAG_ROBUST);  // accuracy over speed: it is the reference
        rtcSetSceneBuildQuality(m_scene, RTC_BUILD_QUALITY_MEDIUM);
        for (size_t mi = 0; mi < scene.meshes.size(); ++mi) {
            const scene::Mesh& m = scene.meshes[mi];
            size_t tris = m.indices.size() / 3;
            if (tris == 0 || m.positions.empty()) continue;
            const std::optional<scene::AlphaSurface> alpha = scene::alphaSurface(scene, m);
            const bool filtered = alpha && !alpha->uniform();
            if (alpha && alpha->uniform() && !alpha->opaque(0, glm::vec3(1.0f, 0.0f, 0.0f)))
                continue;  // transparent everywhere: casts and shows nothing
            for (uint32_t idx : m.indices) {
                if (idx >= m.positions.size()) {
                    throw std::runtime_error("mesh '" + m.name + "' has index " +
                                             std::to_string(idx) + " out of range for " +
                                             std::to_string(m.positions.size()) + " vertices.");
                }
            }
            RTCGeometry g = rtcNewGeometry(m_device, RTC_GEOMETRY_TYPE_TRIANGLE);
            // New (Embree-owned) buffers: Embree pads them for its 16-byte vector loads.
            auto* v = static_cast<float*>(
                rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        3 * sizeof(float), m.positions.size()));
            auto* ix = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
                g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), tris));
            if (v && ix) {
                std::memcpy(v, m.positions.data(), m.positions.size() * sizeof(glm::vec3));
                std::memcpy(ix, m.indices.data(), tris * 3 * sizeof(uint32_t));
                if (filtered) {
                    rtcSetGeometryUserData(g, &m_alpha.emplace_back(*alpha));
                    rtcSetGeometryIntersectFilterFunction(g, &alphaFilter);
                    rtcSetGeometryOccludedFilterFunction(g, &alphaFilter);
                }
                rtcCommitGeometry(g);
                rtcAttachGeometry(m_scene, g);
            }
            rtcReleaseGeometry(g);
            checkError("uploading a mesh");
            m_triangles += tris;
        }
        rtcCommitScene(m_scene);
        checkError("building the BVH");
    } catch (...) {
        if (m_scene) rtcReleaseScene(m_scene);
        rtcReleaseDevice(m_device);
        throw;
    }
}

EmbreeScene::~EmbreeScene() {
    if (m_scene) rtcReleaseScene(m_scene);
    if (m_device) rtcReleaseDevice(m_device);
}

}  // namespace shadowlab::reference
