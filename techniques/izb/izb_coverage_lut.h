#pragma once
// The paper's coverage table for IZB at 32 spp (Wyman et al., section 3.2): a line across the
// pixel footprint, quantised to 32 normal angles x 32 distances from the footprint's centre,
// maps to the 32-bit mask of the samples (sampling.h's pattern) on its positive side. The
// traversal's `lut` mode ANDs the masks of a triangle's four lines instead of testing every
// sample; `exact` tests every sample. Shared by the GPU (uploaded) and the tests.

#include <array>
#include <cstdint>

namespace shadowlab::izb {

constexpr int kLutAngles = 32;
constexpr int kLutDistances = 32;
// Distances are from the footprint centre (0.5, 0.5) along the unit normal, in footprint
// coordinates; no sample lies farther than this (half the unit square's diagonal).
constexpr float kLutMaxDistance = 0.70710678f;

// Entry [angle * kLutDistances + distance]: bit k set when sample k satisfies
// dot(n, s_k - (0.5, 0.5)) + d >= 0 for the bin's centre angle (n = (cos, sin)) and distance d.
std::array<uint32_t, kLutAngles * kLutDistances> makeCoverageLut();

// The lookup the shader does (izb_traverse32.frag), for the line a + b u + c v >= 0.
uint32_t lutCoverage(const std::array<uint32_t, kLutAngles * kLutDistances>& lut, float a, float b,
                     float c);

}  // namespace shadowlab::izb
