#pragma once
// The samplers shadow-map passes read maps with (shadowmap, cascades): nearest for texel
// fetches, a comparison sampler for the hardware 2x2 PCF (LESS_OR_EQUAL: lit where the
// receiver is not behind the stored depth; bilinear; outside the map the border is the far
// plane, so lit), and linear for filterable moments (clamped to the edge).

#include <vulkan/vulkan.h>

namespace shadowlab::gpu {
class Device;
}

namespace shadowlab::shadowmap {

class MapSamplers {
  public:
    explicit MapSamplers(gpu::Device& device);
    ~MapSamplers();
    MapSamplers(const MapSamplers&) = delete;
    MapSamplers& operator=(const MapSamplers&) = delete;

    VkSampler nearest() const { return m_nearest; }
    VkSampler compare() const { return m_compare; }
    VkSampler linear() const { return m_linear; }

  private:
    gpu::Device& m_device;
    VkSampler m_nearest = VK_NULL_HANDLE, m_compare = VK_NULL_HANDLE, m_linear = VK_NULL_HANDLE;
};

}  // namespace shadowlab::shadowmap
