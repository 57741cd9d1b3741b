#include "techniques/reference/embree_scene.h"

#include <cstring>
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
    Fnv1a hash;
    hash.value(scene.origin);
    hash.value(uint64_t(scene.meshes.size()));
    for (const scene::Mesh& m : scene.meshes) {
        hash.value(uint64_t(m.positions.size()));
        hash.bytes(m.positions.data(), m.positions.size() * sizeof(glm::vec3));
        hash.value(uint64_t(m.indices.size()));
        hash.bytes(m.indices.data(), m.indices.size() * sizeof(uint32_t));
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
