#pragma once
// The virtual shadow map's host side that needs no GPU: the clipmap levels of a frame (their
// transforms, windows and texel sizes) and what makes cached pages stale (the light, the
// casters that moved). Tested in tests/vsm/vsm_layout_test.cpp.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "framework/render/frame_view.h"
#include "framework/scene/scene.h"
#include "framework/view/light_space.h"
#include "techniques/vsm/vsm_interface.h"

namespace shadowlab::vsm {

struct LayoutSettings {
    uint32_t virtualTexels = 16384;  // per side of each level
    uint32_t pageTexels = 128;
    uint32_t levels = 12;  // a directional light's clipmap levels, a spot's mips
    // World side of level 0; 0 = auto: the coarsest level's texel is the footprint of a pixel
    // (`pixelAngle`) twice the scene's diameter away, and its window at least twice the scene.
    double extent = 0.0;
    uint32_t pagesPerSide() const { return virtualTexels / pageTexels; }
};

// What stays fixed while pages are cached: the light, the depth range, level 0's extent.
struct LayoutEpoch {
    view::Light light;
    double nearDepth = 0.0, farDepth = 1.0;  // directional: light distances mapped to 0 and 1
    double extent0 = 1.0;                    // directional: world side of level 0
    glm::dmat3 rotation{1.0};                // world -> light space (directional)
    double pixelAngle = 0.0;                 // radians of one pixel (the auto extent's input)
    bool operator==(const LayoutEpoch&) const = default;
};

// The epoch for a scene whose world bounds are `worldMin`..`worldMax`: the depth range holds
// the bounds with a margin, so casters may move a little without a new epoch.
LayoutEpoch makeEpoch(const view::Light& light, const glm::dvec3& worldMin,
                      const glm::dvec3& worldMax, const LayoutSettings& s, double pixelAngle);

// Whether `epoch` still holds the bounds (a directional light's depth range contains them).
bool epochHolds(const LayoutEpoch& epoch, const glm::dvec3& worldMin, const glm::dvec3& worldMax);

// The frame's levels for a camera at world position `camera` (directional: `s.levels` windows
// centred on the camera by whole pages; spot: `s.levels` mips of the cone fitted to
// `cameraBounds`, the scene's camera-relative box, each in the corner of a fixed window).
std::vector<VsmLevel> makeLevels(const LayoutEpoch& epoch, const glm::dvec3& camera,
                                 const LayoutSettings& s, const view::Box& cameraBounds);

// World light-space xy box (min, max) of a world box, for the pages a moved caster touches.
glm::vec4 lightBox(const LayoutEpoch& epoch, const glm::dvec3& worldMin,
                   const glm::dvec3& worldMax);

// A mesh's fingerprint: its world bounds and the sum of its positions (a caster that moved
// changes it; the same data gives the same value, bit for bit).
struct MeshPrint {
    glm::dvec3 min{0.0}, max{0.0}, sum{0.0};
    size_t vertices = 0;
    bool operator==(const MeshPrint&) const = default;
};
std::vector<MeshPrint> meshPrints(const scene::Scene& scene);

// The light-space boxes of the meshes that differ between `before` and `after` (each the union
// of its old and new bounds), or nothing when every page must go (a different mesh count, or
// more moved meshes than `maxBoxes`).
std::optional<std::vector<glm::vec4>> movedBoxes(const LayoutEpoch& epoch,
                                                 const std::vector<MeshPrint>& before,
                                                 const std::vector<MeshPrint>& after,
                                                 size_t maxBoxes);

}  // namespace shadowlab::vsm
