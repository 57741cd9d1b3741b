#pragma once
// The IZB's 32 spp shadow masks (its mask_low / mask_high debug images) and Embree's on the same
// 32 footprint samples of the same G-buffer, compared bit by bit: shared by every test that
// holds the IZB at 32 spp to the reference (tests/izb, tests/stability).

#include <bit>

#include <gtest/gtest.h>

#include "framework/metrics/visibility_error.h"
#include "framework/shadow/frame_runner.h"
#include "framework/shadow/registry.h"
#include "techniques/reference/embree_scene.h"
#include "techniques/reference/reference_tracer.h"

namespace shadowlab::test {

struct Masks {
    std::vector<uint32_t> bits;  // per pixel, bit k = footprint sample k shadowed
    metrics::ImageF visibility;
};

// The masks of an izb.spp=32 frame rendered with debug outputs; a missing mask or an insertion
// overflow is a failure.
inline Masks masksOf(const shadow::FrameResult& r) {
    const auto overflows = r.counters.find("insertion_overflows");
    EXPECT_TRUE(overflows != r.counters.end() && overflows->second == 0.0);
    const metrics::ImageF* low = nullptr;
    const metrics::ImageF* high = nullptr;
    for (const auto& [name, image] : r.debugImages) {
        if (name == "mask_low") low = &image;
        if (name == "mask_high") high = &image;
    }
    Masks m;
    if (!low || !high) {
        ADD_FAILURE() << "no mask images";
        return m;
    }
    m.bits.resize(low->data.size());
    for (size_t i = 0; i < m.bits.size(); ++i)
        m.bits[i] = uint32_t(low->data[i]) | (uint32_t(high->data[i]) << 16);
    m.visibility = r.visibility;
    return m;
}

// One izb.spp=32 frame with `sets`.
inline Masks izbMasks(gpu::Device& device, shadow::FrameRunner& runner,
                      const render::FrameView& view, const std::vector<std::string>& sets = {}) {
    shadow::ParamSet p = shadow::Registry::instance().defaults("izb");
    p.assign("izb.spp=32");
    for (const std::string& s : sets) p.assign(s);
    auto izb = shadow::Registry::instance().get("izb").create(device, p);
    shadow::FrameOutputs out;
    out.visibility = out.debug = true;
    return masksOf(runner.run(view, izb.get(), out));
}

// Embree on the runner's own G-buffer samples, 32 per pixel.
inline Masks referenceMasks(shadow::FrameRunner& runner, const scene::Scene& s,
                            const render::FrameView& view) {
    shadow::HostGBuffer host = runner.readHostGBuffer(view);
    reference::HostGBuffer g;
    g.width = view.width;
    g.height = view.height;
    for (size_t i = 0; i < host.position.pixelCount(); ++i) {
        const float* p = &host.position.data[i * 4];
        const float* n = &host.geoNormal.data[i * 3];
        g.position.emplace_back(p[0], p[1], p[2], p[3]);
        g.geoNormal.emplace_back(n[0], n[1], n[2]);
    }
    reference::EmbreeScene es(s);
    reference::SameSamplesResult r = reference::traceSameSamples(es, g, view, 32);
    return {r.masks, std::move(r.visibility)};
}

// Bit differences, split at the reference's shadow edges (metrics::edgeMask).
struct BitErrors {
    size_t interiorWrongPixels = 0;  // away from edges: pixels with any bit different
    size_t edgeBits = 0;             // at edges: bits different
    size_t shadowedBits = 0;         // the reference's shadowed bits (the view has shadows)
};

inline BitErrors compareBits(const Masks& izb, const Masks& ref) {
    BitErrors e;
    EXPECT_EQ(izb.bits.size(), ref.bits.size());
    if (izb.bits.size() != ref.bits.size()) return e;
    const metrics::PixelMask edges = metrics::edgeMask(ref.visibility);
    for (size_t i = 0; i < ref.bits.size(); ++i) {
        const uint32_t diff = izb.bits[i] ^ ref.bits[i];
        e.shadowedBits += std::popcount(ref.bits[i]);
        if (edges[i])
            e.edgeBits += std::popcount(diff);
        else
            e.interiorWrongPixels += diff != 0;
    }
    return e;
}

inline std::ostream& operator<<(std::ostream& o, const BitErrors& e) {
    return o << "interior pixels wrong " << e.interiorWrongPixels << ", edge bits wrong "
             << e.edgeBits << " (of " << e.shadowedBits << " shadowed bits)";
}

}  // namespace shadowlab::test
