#pragma once
// A closed-form visibility oracle for scenes made of convex solids (a ground quad, squares, boxes,
// bars, tessellated spheres): for every sample of a G-buffer, at 1 sample per pixel (the G-buffer
// sample) or 32 (sampling.h's footprint samples, built from the G-buffer's values exactly as the
// reference builds them), whether it sees the light, decided in double precision from the
// sample's position and the scene's triangles exactly as the GPU renders them (the same fp32
// vertices; a sphere is its tessellated polyhedron, which is what every technique claims to be
// exact about). No Embree, no BVH, and not sampling.h's self-shadow epsilon:
//  - the shadow ray starts on the sample. At 1 spp the solid the sample lies on (found from the
//    geometry; the G-buffer's normal only tells which of the faces near it was drawn) is
//    ignored: a ray that leaves a face of a convex solid facing the light never meets that solid
//    again. At 32 spp the footprint samples lie on the tangent plane, off the surface, so every
//    solid is traced from sampling.h's ray start (footprintRayStart; a fraction of the way to a
//    spot light), which is part of what the samples are, not a tolerance;
//  - the facing rule uses the exact normal of the face the sample was drawn from;
//  - instead of an epsilon, a sample is excluded (never compared) when a small move could change
//    its answer: its ray passes within delta of a silhouette edge, an end of the ray lies within
//    delta of a surface, N.L is within the fp16 normal's rounding of 0, it lies within delta of
//    the spot cone's surface, it lies where two solids touch (so which one it is on is not
//    known), or (32 spp) a crease level that fp32 rounding may move changes it.
// delta = sampling.h's selfShadowEpsilon at the pixel plus 16 fp32 ulps of max(|p|, scene radius):
// the techniques start their rays eps off the surface along the normal, i.e. they trace the
// oracle's ray moved by eps, and round in fp32; farther than delta from every boundary, the moved
// ray gives the same answer. At half this delta, 1-2 samples differ in 3 of the GPU tests' 12
// views (measured).

#include <cstdint>
#include <string>
#include <vector>

#include "framework/render/frame_view.h"
#include "framework/scene/scene.h"
#include "framework/shadow/technique.h"
#include "tests/shadow/closed_form_geometry.h"

namespace shadowlab::test {

enum class Verdict : uint8_t {
    Lit,           // the ray meets nothing (or the pixel is empty)
    Occluded,      // the ray meets a solid, robustly
    RuleShadowed,  // facing away from the light or outside the spot cone: shadowed by definition
    // Excluded samples:
    NearBoundary,  // the ray within delta of a silhouette edge, or an end of it of a solid
    Grazing,       // |N.L| <= kGrazingCosine: the G-buffer's fp16 normal may decide either way
    FacetEdge,     // drawn from one of two faces that the light sees differently: not known which
    ConeEdge,      // within delta of the spot cone's surface
    OffSurface,    // no triangle near the sample has its G-buffer normal: never expected
    Contact,       // the G-buffer sample lies on two solids: where they touch
    CreaseTie,     // 32 spp: the levels fp32 rounding could give a crease disagree on this sample
};

inline bool isExcluded(Verdict v) {
    return v >= Verdict::NearBoundary;
}
inline bool isShadowed(Verdict v) {
    return v == Verdict::Occluded || v == Verdict::RuleShadowed;
}

// The rounding of the G-buffer's fp16 geometric normal: 11 significant bits per component give
// at most 2^-11 = 4.9e-4 of error each, below 1e-3 in N.L after normalisation (measured up to
// 2.7e-4 against the exact normals on the GPU tests' scenes: ClosedFormFrame::maxNormalError).
inline constexpr double kGrazingCosine = 1e-3;
// A G-buffer sample lies on a triangle when within onSurfaceTolerance of it: kOnSurface of its
// distance from the camera (the fp32 interpolation: 16 ulps of 2^-24) plus kSubPixel of a pixel's
// width on the surface there. The rasteriser decides coverage on vertices snapped to its
// sub-pixel grid (8 bits on lavapipe and NVIDIA: 1/256 pixel), so a pixel centre just outside a
// triangle may take its attributes, extrapolated onto its plane beyond its edge, and lie nearer a
// neighbouring face than its own (seen on the sphere). Measured up to 4.5e-4 surface pixel from
// the face it was drawn from; kSubPixel, half a step of the grid, is 4.3 times that.
inline constexpr double kOnSurface = 1e-6;
inline constexpr double kSubPixel = 1.0 / 512.0;

// One frame's verdicts: pixel-major, spp per pixel (sample k of pixel i at i * spp + k).
struct ClosedFormFrame {
    uint32_t width = 0, height = 0;
    int spp = 1;
    std::vector<Verdict> verdicts;
    // Measured over the pixels, for the triangles a sample was drawn from (near it, with its
    // G-buffer normal): the largest distance from them in surface pixels, and the largest
    // |G-buffer normal - their normal|.
    double maxOnSurfaceDistance = 0.0;
    double maxNormalError = 0.0;
    // 32 spp: footprint half-axes cut at a crease, and those whose level fp32 rounding may move.
    size_t clippedHalves = 0, tiedHalves = 0;

    Verdict at(uint32_t x, uint32_t y, int k = 0) const {
        return verdicts[(size_t(y) * width + x) * size_t(spp) + size_t(k)];
    }
    size_t count(Verdict v) const;
    size_t excluded() const;
};

class ClosedFormOracle {
  public:
    // Every mesh of the scene must be one convex solid (ConvexSolid throws otherwise).
    ClosedFormOracle(const scene::Scene& scene, const render::FrameView& view);

    // spp: 1 (the G-buffer sample) or 32 (sampling.h's footprint samples, crease-clipped).
    ClosedFormFrame evaluate(const shadow::HostGBuffer& gbuffer, int spp) const;

    // The exclusion distance at a camera-relative sample position (see the top of this file).
    double delta(const glm::dvec3& p) const;
    // A pixel's width on a surface of normal n at p: its width at distance |p| (the vertical
    // field of view over the image height) over |N.V|, at most 8 times it (sampling.h's
    // kMaxFootprintStretch).
    double surfacePixel(const glm::dvec3& p, const glm::dvec3& n) const;
    // How far a G-buffer sample (p, its G-buffer normal n) may lie from the triangle it was
    // drawn from (see kOnSurface).
    double onSurfaceTolerance(const glm::dvec3& p, const glm::dvec3& n) const;

  private:
    struct Surface {     // the solid a G-buffer sample lies on, and its exact normals
        int solid = -1;  // -1: none (OffSurface); -2: two (Contact)
        // The solid's triangles the rasteriser may have drawn the sample from: within
        // onSurfaceTolerance, normal (facing the viewer) within kGrazingCosine of the G-buffer's.
        std::vector<ConvexSolid::Near> triangles;
    };
    Surface surfaceOf(const glm::dvec3& p, const glm::dvec3& n) const;
    // The verdict of one sample at q, on (or, at 32 spp, in the tangent plane of) surface s.
    // start: sampling.h's ray start (0 at 1 spp; a distance, or for a spot light a fraction of
    // the way to it). skipOwn: ignore the surface's own solid (1 spp).
    Verdict sample(const glm::dvec3& q, const Surface& s, double start, bool skipOwn,
                   double delta) const;
    // The pixel's 32 verdicts; counts its crease-clipped half-axes and those whose level ties.
    void pixel32(const shadow::HostGBuffer& g, uint32_t x, uint32_t y, const Surface& s,
                 Verdict* out, size_t& clipped, size_t& tied) const;

    render::FrameView m_view;
    std::vector<ConvexSolid> m_solids;
    bool m_spot = false;
    glm::dvec3 m_toLight{0.0};   // directional: unit, towards the light
    glm::dvec3 m_lightRel{0.0};  // spot: camera-relative position
    glm::dvec3 m_axis{0.0};      // spot: unit axis
    double m_cosCone = 0.0;
    double m_sceneRadius = 0.0;  // EmbreeScene::scaleRadius's value, for selfShadowEpsilon
};

// The levels shadow::creaseLevel may give for one half-axis (its arguments) when its fp32 inputs
// are computed with another rounding, the GPU's: each of its comparisons that lies within 16 fp32
// ulps of its threshold is taken both ways, and a cut within that of a 1/64 step gives both
// levels. The first is creaseLevel's own. The oracle decides a footprint sample under every
// combination of its pixel's candidates and excludes it (CreaseTie) where they disagree.
std::vector<int> creaseLevelCandidates(const glm::vec3& p, const glm::vec3& n,
                                       const glm::vec3& halfAxis, bool has, const glm::vec3& q,
                                       const glm::vec3& nq);

// How a technique's shadowed samples (bit k of bits[pixel] = sample k shadowed; 1 spp: bit 0)
// agree with the oracle on the samples it does not exclude.
struct Agreement {
    size_t compared = 0, mismatched = 0, excluded = 0;
    size_t occluded = 0, ruleShadowed = 0;  // among the compared samples, per the oracle
    size_t falseLit = 0, falseShadowed = 0;
    std::string firstMismatches;  // up to 10, "x,y bit k: oracle <verdict>, technique <state>"
};
Agreement agreement(const ClosedFormFrame& oracle, const std::vector<uint32_t>& bits);

const char* verdictName(Verdict v);

}  // namespace shadowlab::test
