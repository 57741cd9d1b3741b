#pragma once
// The scene in Embree: exactly the triangles the GPU draws (every mesh, every index, in the
// scene's local coordinates relative to Scene::origin, as GpuScene uploads them). Degenerate
// triangles are kept; Embree skips them, as the rasteriser produces no fragment for them.
// Alpha-tested materials (scene::alphaTested) cut their holes with filter functions that apply
// framework/shadow/alpha.h's rule at every candidate hit, of shadow and primary rays alike; a
// mesh whose alpha is the same everywhere (no texture) is either attached plainly or left out.
// The Scene must outlive the EmbreeScene (the filters read its UVs and textures).

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "framework/scene/alpha_surface.h"
#include "framework/scene/scene.h"

namespace shadowlab::reference {

class EmbreeScene {
  public:
    // Throws std::runtime_error (one sentence) on an Embree device error or an index out of
    // range. An empty scene (no triangles) is allowed: every ray misses.
    explicit EmbreeScene(const scene::Scene& scene);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // Scale of the local coordinates, for selfShadowEpsilon: the distance from the local origin
    // to the farthest corner of Scene::bounds() (>= |v| for every vertex v). 0 when empty.
    // GPU techniques get the same value from scaleRadius(scene).
    float radius() const { return m_radius; }
    static float scaleRadius(const scene::Scene& scene);

    // FNV-1a 64 over everything visibility depends on: Scene::origin, then per mesh the vertex
    // positions and indices (bit patterns), and for an alpha-tested mesh its alpha parameters,
    // UVs and texture. Normals, opaque materials and names are not included.
    uint64_t contentHash() const { return m_hash; }

    const glm::dvec3& origin() const { return m_origin; }  // Scene::origin
    RTCScene handle() const { return m_scene; }
    RTCDevice device() const { return m_device; }
    size_t triangleCount() const { return m_triangles; }
    size_t alphaTestedMeshes() const { return m_alpha.size(); }  // with a filter function

    // Throws std::runtime_error naming `what` if the device recorded an error on this thread
    // (Embree error codes are per thread) or through the error callback.
    void checkError(const char* what) const;

  private:
    static void onError(void* user, RTCError code, const char* message);
    RTCDevice m_device = nullptr;
    RTCScene m_scene = nullptr;
    glm::dvec3 m_origin{0.0};
    float m_radius = 0.0f;
    uint64_t m_hash = 0;
    size_t m_triangles = 0;
    std::vector<scene::AlphaSurface> m_alpha;  // the filters' user data (never reallocated)
    mutable std::mutex m_errorMutex;
    std::string m_firstError;  // from the callback, guarded by m_errorMutex
};

}  // namespace shadowlab::reference
