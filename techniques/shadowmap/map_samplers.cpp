#include "techniques/shadowmap/map_samplers.h"

#include <stdexcept>

#include "framework/gpu/device.h"

namespace shadowlab::shadowmap {

namespace {
VkSampler createSampler(gpu::Device& device, VkFilter filter, bool compare, bool border) {
    VkSamplerCreateInfo ci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    ci.magFilter = ci.minFilter = filter;
    ci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    const VkSamplerAddressMode mode =
        border ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    ci.addressModeU = ci.addressModeV = ci.addressModeW = mode;
    ci.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;  // depth 1: the far plane, lit
    ci.compareEnable = compare ? VK_TRUE : VK_FALSE;
    ci.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    ci.maxLod = 0.0f;
    VkSampler s = VK_NULL_HANDLE;
    if (vkCreateSampler(device.handle(), &ci, nullptr, &s) != VK_SUCCESS)
        throw std::runtime_error("shadow maps: vkCreateSampler failed");
    return s;
}
}  // namespace

MapSamplers::MapSamplers(gpu::Device& device) : m_device(device) {
    m_nearest = createSampler(device, VK_FILTER_NEAREST, false, true);
    m_compare = createSampler(device, VK_FILTER_LINEAR, true, true);
    m_linear = createSampler(device, VK_FILTER_LINEAR, false, false);
}

MapSamplers::~MapSamplers() {
    for (VkSampler s : {m_nearest, m_compare, m_linear})
        vkDestroySampler(m_device.handle(), s, nullptr);
}

}  // namespace shadowlab::shadowmap
