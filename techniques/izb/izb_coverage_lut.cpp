#include "techniques/izb/izb_coverage_lut.h"

#include <algorithm>
#include <cmath>

#include "framework/shadow/sampling.h"

namespace shadowlab::izb {

namespace {
constexpr float kTwoPi = 6.28318531f;
}

std::array<uint32_t, kLutAngles * kLutDistances> makeCoverageLut() {
    std::array<uint32_t, kLutAngles * kLutDistances> lut{};
    for (int a = 0; a < kLutAngles; ++a) {
        float theta = (float(a) + 0.5f) * kTwoPi / float(kLutAngles);
        float nx = std::cos(theta), ny = std::sin(theta);
        for (int d = 0; d < kLutDistances; ++d) {
            float dist = ((float(d) + 0.5f) / float(kLutDistances) * 2.0f - 1.0f) * kLutMaxDistance;
            uint32_t mask = 0;
            for (int k = 0; k < shadow::kSampleCount; ++k) {
                glm::vec2 s = shadow::samplePoint(k) - glm::vec2(0.5f);
                if (nx * s.x + ny * s.y + dist >= 0.0f) mask |= 1u << k;
            }
            lut[size_t(a) * kLutDistances + size_t(d)] = mask;
        }
    }
    return lut;
}

uint32_t lutCoverage(const std::array<uint32_t, kLutAngles * kLutDistances>& lut, float a, float b,
                     float c) {
    float len = std::sqrt(b * b + c * c);
    if (!(len > 0.0f)) return a >= 0.0f ? ~0u : 0u;  // constant over the footprint
    float dist = (a + 0.5f * b + 0.5f * c) / len;
    if (dist >= kLutMaxDistance) return ~0u;
    if (dist < -kLutMaxDistance) return 0u;
    float theta = std::atan2(c, b);
    if (theta < 0.0f) theta += kTwoPi;
    int ai = std::min(int(theta / kTwoPi * float(kLutAngles)), kLutAngles - 1);
    int di = std::clamp(int((dist / kLutMaxDistance * 0.5f + 0.5f) * float(kLutDistances)), 0,
                        kLutDistances - 1);
    return lut[size_t(ai) * kLutDistances + size_t(di)];
}

}  // namespace shadowlab::izb
