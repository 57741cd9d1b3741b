#include "framework/render/cascade_partition_pass.h"

#include <algorithm>
#include <stdexcept>

#include "framework/gpu/device.h"
#include "framework/graph/typed_pass.h"
#include "shaders/cascade_partition_comp.h"
#include "shaders/cascade_setup_comp.h"
#include "shaders/cascade_splits_comp.h"

namespace shadowlab::render {

namespace {
using graph::Usage;
constexpr auto kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr auto kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
}  // namespace

void checkCascadeLayout(const CascadeLayoutOptions& o) {
    if (o.splits == SplitScheme::Sdsm && o.fit != CascadeFit::Samples) {
        throw std::invalid_argument(
            "cascades.splits=sdsm needs cascades.fit=samples: its splits exist only on the "
            "GPU, where the host's stable and tight fits cannot see them");
    }
    if (o.count < 1 || o.count > kMaxCascades)
        throw std::invalid_argument("the cascade count must be in [1, 8]");
    if (!(o.lambda >= 0.0f && o.lambda <= 1.0f) || !(o.blend >= 0.0f && o.blend <= 0.5f))
        throw std::invalid_argument("the split lambda must be in [0, 1] and the blend in [0, 0.5]");
}

CascadeSet hostCascadeSet(const FrameView& view, const scene::Bounds& bounds,
                          const CascadeLayoutOptions& o) {
    checkCascadeLayout(o);
    const glm::vec2 range = sceneDepthRange(view, bounds);
    const std::vector<float> d = splitDistances(o.splits, o.count, range.x, range.y, o.lambda);
    CascadeSet set{};
    const glm::mat4 lv = view::lightView(view.light, view.camera.position);
    for (int c = 0; c < kMaxCascades; ++c) {
        set.xforms[c].viewProj = lv;  // unused cascades, and fit = samples until fitted
        set.xforms[c].light = glm::vec4(glm::normalize(view.light.direction), 0.0f);
        if (c >= o.count || o.fit == CascadeFit::Samples) continue;
        // The slice reaches back over the previous cascade's blend band, which is filtered in
        // this cascade too (cascade_set.glsl's blendWeight).
        const size_t k = size_t(c);
        const float start = c == 0 ? d[0] : d[k] - o.blend * (d[k] - d[k - 1]);
        set.xforms[c].viewProj =
            fitCascade(o.fit, view, sliceCorners(view, start, d[k + 1]), bounds, o.resolution)
                .viewProj;
    }
    for (size_t i = 0; i < d.size(); ++i) set.splits[i / 4][int(i % 4)] = d[i];
    set.info = glm::uvec4(uint32_t(o.count), o.fit == CascadeFit::Samples ? kFitSamples : kFitHost,
                          o.splits == SplitScheme::Sdsm ? 1u : 0u, o.resolution);
    set.params = glm::vec4(o.lambda, o.blend, o.marginTexels, 0.0f);
    set.forward = glm::vec4(glm::normalize(view.camera.forward), 0.0f);
    set.lightView = lv;
    view::Box box;
    box.extend(bounds.min + view.sceneOffset);
    box.extend(bounds.max + view.sceneOffset);
    const view::Box ls = view::lightSpaceBounds(lv, box);
    set.sceneDepth = glm::vec4(ls.min.z, ls.max.z, 0.0f, 0.0f);
    std::fill(std::begin(set.boundsMin), std::end(set.boundsMin), 0xffffffffu);
    return set;
}

CascadePartitionPass::CascadePartitionPass(gpu::Device& device, bool sdsm)
    : m_device(device), m_sdsm(sdsm) {
    if (sdsm) m_bounds.emplace(device);
    m_sampler = gpu::createNearestSampler(device);
    m_splits = gpu::createComputePipeline(device, kCascadeSplitsCompSpv, 0);
    m_partition = gpu::createComputePipeline(device, kCascadePartitionCompSpv, 16);
    m_setup = gpu::createComputePipeline(device, kCascadeSetupCompSpv, 0);
}

CascadePartitionPass::~CascadePartitionPass() {
    vkDestroySampler(m_device.handle(), m_sampler, nullptr);
}

CascadePartitionPass::Result CascadePartitionPass::add(graph::RenderGraph& g, const FrameView& view,
                                                       graph::ImageHandle position,
                                                       graph::BufferHandle set,
                                                       const std::string& name) const {
    struct SetData {
        graph::BufferHandle set;
    };
    if (m_sdsm) {
        // BoundsPass's x = dot(p, forward): the visible view-depth range.
        glm::mat4 t(0.0f);
        const glm::vec3 f = glm::normalize(view.camera.forward);
        t[0][0] = f.x;
        t[1][0] = f.y;
        t[2][0] = f.z;
        graph::BufferHandle range = m_bounds->add(g, position, t, name + ".depth_range");
        set = graph::addTypedPass<SetData>(
                  g, name + ".splits", graph::PassKind::Compute,
                  [&](graph::PassBuilder& b, SetData& d) {
                      b.read(range, Usage::Storage);
                      d.set = b.write(set, Usage::Storage);
                  },
                  [this, range](const SetData& d, graph::PassContext& c) {
                      VkCommandBuffer cmd = c.commandBuffer();
                      m_splits.bind(cmd);
                      m_splits.pushBuffer(cmd, 0, kSsbo, c.buffer(d.set));
                      m_splits.pushBuffer(cmd, 1, kSsbo, c.buffer(range));
                      vkCmdDispatch(cmd, 1, 1, 1);
                  })
                  .set;
    }
    const glm::uvec4 size(view.width, view.height, 0, 0);
    set = graph::addTypedPass<SetData>(
              g, name + ".partition", graph::PassKind::Compute,
              [&](graph::PassBuilder& b, SetData& d) {
                  b.read(position, Usage::Sampled);
                  d.set = b.write(set, Usage::Storage);
              },
              [this, position, size](const SetData& d, graph::PassContext& c) {
                  VkCommandBuffer cmd = c.commandBuffer();
                  m_partition.bind(cmd);
                  m_partition.pushBuffer(cmd, 0, kSsbo, c.buffer(d.set));
                  m_partition.pushImage(cmd, 1, kTex, c.imageView(position),
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, m_sampler);
                  m_partition.pushConstants(cmd, &size, sizeof size);
                  // One invocation per 4x4 pixels, 8x8 invocations per group.
                  vkCmdDispatch(cmd, gpu::groupCount(size.x, 32), gpu::groupCount(size.y, 32), 1);
              })
              .set;
    struct SetupData {
        graph::BufferHandle set, active;
    };
    graph::BufferHandle activeBuf = g.createBuffer(name + ".active", {4 * kMaxCascades});
    SetupData out = graph::addTypedPass<SetupData>(
        g, name + ".setup", graph::PassKind::Compute,
        [&](graph::PassBuilder& b, SetupData& d) {
            d.set = b.write(set, Usage::Storage);
            d.active = b.write(activeBuf, Usage::Storage, graph::Contents::Discard);
        },
        [this](const SetupData& d, graph::PassContext& c) {
            VkCommandBuffer cmd = c.commandBuffer();
            m_setup.bind(cmd);
            m_setup.pushBuffer(cmd, 0, kSsbo, c.buffer(d.set));
            m_setup.pushBuffer(cmd, 1, kSsbo, c.buffer(d.active));
            vkCmdDispatch(cmd, 1, 1, 1);
        });
    return {out.set, out.active};
}

}  // namespace shadowlab::render
