#pragma once
// What the CPU techniques (the reference, raytraced) share: the frame runner's host G-buffer
// in the tracer's layout, and the upload of the visibility they traced into the frame's graph.

#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/packing.hpp>

#include "framework/gpu/resources.h"
#include "framework/render/readback.h"
#include "framework/render/shade_pass.h"
#include "framework/shadow/technique.h"
#include "techniques/reference/reference_tracer.h"

namespace shadowlab::reference {

// Into a buffer kept between frames: fresh multi-MiB vectors cost more in first-touch page
// faults than the 1-spp trace itself (measured: ~140 ms vs 38 ms at 1080p).
inline void toTracer(const shadow::HostGBuffer& g, HostGBuffer& out) {
    out.width = g.position.width;
    out.height = g.position.height;
    const size_t n = g.position.pixelCount();
    out.position.resize(n);
    out.geoNormal.resize(n);
    std::memcpy(out.position.data(), g.position.data.data(), n * sizeof(glm::vec4));
    std::memcpy(out.geoNormal.data(), g.geoNormal.data.data(), n * sizeof(glm::vec3));
}

// The visibility as the frame's `name` image (render::kVisibilityFormat), through `staging`
// (kept by the caller between frames, resized when the frame size changes).
inline graph::ImageHandle uploadVisibility(gpu::Device& device, graph::RenderGraph& graph,
                                           const std::string& name,
                                           const metrics::ImageF& visibility,
                                           gpu::Buffer& staging) {
    const uint32_t w = visibility.width, h = visibility.height;
    const VkDeviceSize bytes = VkDeviceSize(w) * h * sizeof(uint16_t);
    if (!staging.handle() || staging.size() != bytes)
        staging = gpu::Buffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                              gpu::MemoryUse::Upload, "the traced visibility's upload buffer");
    std::vector<uint16_t> half(size_t(w) * h);
    for (size_t i = 0; i < half.size(); ++i)
        half[i] = uint16_t(glm::packHalf1x16(visibility.data[i]));
    staging.upload(half.data(), bytes);
    return render::addImageUpload(graph, name, {w, h, 1, render::kVisibilityFormat}, staging);
}

}  // namespace shadowlab::reference
