#pragma once
// Double-precision geometry for the closed-form visibility oracle (closed_form.h): convex solids
// made of the very triangles the GPU renders (the scene's fp32 vertices, converted exactly to
// double), ray-triangle intersection, and the distances that decide whether a shadow ray's answer
// is robust (the same for every ray moved by less than a given distance).

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "framework/scene/scene.h"

namespace shadowlab::test {

double pointSegmentDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b);
// Distance between segments [a0, a1] and [b0, b1] (Ericson, Real-Time Collision Detection 5.1.9).
double segmentSegmentDistance(const glm::dvec3& a0, const glm::dvec3& a1, const glm::dvec3& b0,
                              const glm::dvec3& b1);
// Distance from p to the closed triangle abc (Ericson 5.1.5).
double pointTriangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c);
// The ray o + t d meets the closed triangle abc at some t in (t0, t1) (Moller-Trumbore in
// double; a ray in the triangle's plane counts as a miss: such a ray lies within any distance of
// the triangle's edges, so the oracle excludes it before this answer is used).
bool rayHitsTriangle(const glm::dvec3& o, const glm::dvec3& d, double t0, double t1,
                     const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// A shadow ray as the oracle traces it: o + t d, d unit, t in [t0, t1] (t1 may be infinite).
struct ShadowRay {
    glm::dvec3 o, d;
    double t0 = 0.0, t1 = 0.0;
};

enum class RayAnswer { Miss, Hit, Ambiguous };

// One convex occluder: the non-degenerate triangles of one mesh in camera-relative double
// coordinates. Every vertex lies behind or on every triangle's plane (checked; a flat mesh, such
// as a square, is a convex solid of zero volume), which is what lets a sample lying on the solid
// ignore it (closed_form.h). Edges are matched by their endpoints' exact positions, so meshes with
// per-face vertices (flat shading) are closed too.
class ConvexSolid {
  public:
    // offset: Scene::origin - camera position, in double. Throws std::invalid_argument when the
    // mesh is not convex, naming it.
    ConvexSolid(const scene::Mesh& mesh, const glm::dvec3& offset);

    // Marks the silhouette edges for a light: directional (toLight unit) or a point at `light`.
    // A silhouette edge is a border edge, an edge shared by a triangle facing the light and one
    // facing away, or one next to a triangle seen edge-on: only near those can a small move of a
    // ray change whether it meets the solid.
    void setLight(bool spot, const glm::dvec3& toLightOrPosition);

    // Whether the ray meets the solid, or Ambiguous where some ray moved by at most `delta`
    // could answer otherwise: it passes within delta of a silhouette edge, or one of its ends
    // (t0; t1 when finite) lies within delta of the solid.
    RayAnswer trace(const ShadowRay& ray, double delta) const;

    // Distance from p to the solid's surface; farther than twice the radius, the bounding
    // sphere's distance (a lower bound, enough for every caller: each compares it with a
    // distance far below the radius).
    double distance(const glm::dvec3& p) const;
    // The triangles within tol of p (more than one on an edge between faces): unit normal and
    // distance of each.
    struct Near {
        glm::dvec3 normal;
        double distance;
    };
    std::vector<Near> trianglesNear(const glm::dvec3& p, double tol) const;

    // How far p is outside the bounding sphere (negative inside): a lower bound of distance(p).
    double boundDistance(const glm::dvec3& p) const { return glm::length(p - m_centre) - m_radius; }
    const std::string& name() const { return m_name; }
    size_t triangleCount() const { return m_triangles.size(); }
    size_t silhouetteEdgeCount() const { return m_silhouette.size(); }

  private:
    struct Triangle {
        glm::dvec3 a, b, c, n;  // n: unit, outward (flat solids: all along the first triangle's)
    };
    struct Edge {
        glm::dvec3 a, b;
        int left = -1, right = -1;  // triangle indices; right = -1: a border edge
    };
    void buildEdges(const std::vector<std::array<glm::vec3, 3>>& source);
    void orientAndCheck();

    std::string m_name;
    std::vector<Triangle> m_triangles;
    std::vector<Edge> m_edges;
    std::vector<int> m_silhouette;  // indices into m_edges for the current light
    glm::dvec3 m_centre{0.0};
    double m_radius = 0.0;  // bounding sphere about m_centre
};

}  // namespace shadowlab::test
