// Randomised graphs checked against invariants computed independently of the implementation.

#include <map>
#include <random>
#include <type_traits>
#include <variant>

#include "tests/graph/graph_test_util.h"

namespace shadowlab::graph::test {
namespace {

struct RandomGraph {
    RenderGraph graph;
    std::map<uint32_t, MemoryRequirement> requirements;
    // The latest version of each resource, by resource.
    std::vector<std::variant<ImageHandle, BufferHandle>> latest;
};

// Usages valid for this resource in this kind of pass, with whether each is read or written.
std::vector<std::pair<Usage, bool>> validUses(const RenderGraph& graph, uint32_t resource,
                                              PassKind kind) {
    std::vector<std::pair<Usage, bool>> uses = {{Usage::TransferSrc, false},
                                                {Usage::TransferDst, true}};
    const bool graphics = kind == PassKind::Graphics;
    const bool shaders = kind != PassKind::Transfer;
    if (graph.resourceType(resource) == ResourceType::Image) {
        const bool depth = graph.imageDesc(resource).format == VK_FORMAT_D32_SFLOAT;
        if (shaders) uses.push_back({Usage::Sampled, false});
        if (shaders && !depth) {
            uses.push_back({Usage::Storage, false});
            uses.push_back({Usage::Storage, true});
        }
        if (graphics && depth) {
            uses.push_back({Usage::DepthAttachment, false});
            uses.push_back({Usage::DepthAttachment, true});
        }
        if (graphics && !depth) uses.push_back({Usage::ColorAttachment, true});
    } else {
        if (shaders) {
            uses.push_back({Usage::Storage, false});
            uses.push_back({Usage::Storage, true});
            uses.push_back({Usage::Uniform, false});
            uses.push_back({Usage::Indirect, false});
        }
        if (graphics) {
            uses.push_back({Usage::Vertex, false});
            uses.push_back({Usage::Index, false});
        }
    }
    return uses;
}

void buildRandom(RandomGraph& out, uint32_t seed) {
    std::mt19937 rng(seed);
    auto pick = [&](uint32_t n) { return std::uniform_int_distribution<uint32_t>(0, n - 1)(rng); };
    RenderGraph& graph = out.graph;
    const uint32_t resourceCount = 3 + pick(10);
    for (uint32_t r = 0; r < resourceCount; ++r) {
        const std::string name = "res" + std::to_string(r);
        const uint32_t kind = pick(8);
        if (kind == 0) {
            out.latest.push_back(graph.importImage(
                name, colorDesc(),
                ImportedImage{VK_NULL_HANDLE, VK_NULL_HANDLE,
                              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                              pick(2) ? VK_IMAGE_LAYOUT_PRESENT_SRC_KHR : VK_IMAGE_LAYOUT_UNDEFINED,
                              kAllImageUsage}));
        } else if (kind == 1) {
            out.latest.push_back(graph.importBuffer(
                name, BufferDesc{256}, ImportedBuffer{VK_NULL_HANDLE, kAllBufferUsage}));
        } else if (kind <= 4) {
            out.latest.push_back(graph.createImage(name, colorDesc(8 + pick(64), 8 + pick(64))));
        } else if (kind == 5) {
            out.latest.push_back(graph.createImage(name, depthDesc(8 + pick(64), 8 + pick(64))));
        } else {
            out.latest.push_back(graph.createBuffer(name, BufferDesc{1 + pick(100000)}));
        }
        if (!graph.isImported(r)) {
            out.requirements[r] = MemoryRequirement{1 + pick(1 << 20), VkDeviceSize{1} << pick(13)};
        }
    }
    const uint32_t passCount = 2 + pick(14);
    for (uint32_t p = 0; p < passCount; ++p) {
        const PassKind kind = static_cast<PassKind>(pick(3));
        graph.addPass("pass" + std::to_string(p), kind,
                      [&](PassBuilder& b) {
                          const uint32_t useCount = 1 + pick(3);
                          for (uint32_t u = 0; u < useCount; ++u) {
                              const uint32_t r = pick(resourceCount);
                              const Handle latest = graph.latest(r);
                              const bool initialised = latest.version > 0 || graph.isImported(r);
                              auto uses = validUses(graph, r, kind);
                              const std::pair<Usage, bool> chosen =
                                  uses[pick(static_cast<uint32_t>(uses.size()))];
                              const Usage use = chosen.first;
                              const bool writes = chosen.second;
                              if (!writes && !initialised) continue;
                              std::visit(
                                  [&](auto& h) {
                                      EXPECT_EQ(h, latest);
                                      using Typed = std::remove_reference_t<decltype(h)>;
                                      const auto usage = UsageFor<Typed::kType>::dynamic(use);
                                      if (writes) {
                                          h = b.write(h, usage,
                                                      !initialised || pick(2) == 0
                                                          ? Contents::Discard
                                                          : Contents::Keep);
                                      } else {
                                          b.read(h, usage);
                                      }
                                  },
                                  out.latest[r]);
                          }
                          if (pick(6) == 0) b.sideEffect();
                      },
                      {});
    }
    for (uint32_t r = 0; r < resourceCount; ++r) {
        if (pick(3) == 0) graph.requestOutput(graph.latest(r));
    }
    if (passCount > 3 && pick(2) == 0) graph.addDependency(0, passCount - 1);
}

// Which access bits each stage can perform (ALL_COMMANDS can perform all of them).
bool accessSupported(VkPipelineStageFlags stages, VkAccessFlags access) {
    if (stages & VK_PIPELINE_STAGE_ALL_COMMANDS_BIT) return true;
    const std::vector<std::pair<VkAccessFlags, VkPipelineStageFlags>> table = {
        {VK_ACCESS_INDIRECT_COMMAND_READ_BIT, VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT},
        {VK_ACCESS_INDEX_READ_BIT, VK_PIPELINE_STAGE_VERTEX_INPUT_BIT},
        {VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT, VK_PIPELINE_STAGE_VERTEX_INPUT_BIT},
        {VK_ACCESS_UNIFORM_READ_BIT,
         VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_GEOMETRY_SHADER_BIT |
             VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT},
        {VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
         VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_GEOMETRY_SHADER_BIT |
             VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT},
        {VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
         VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT},
        {VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
         VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT},
        {VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT,
         VK_PIPELINE_STAGE_TRANSFER_BIT},
    };
    for (const auto& [bits, allowed] : table) {
        if ((access & bits) != 0 && (stages & allowed) == 0) return false;
    }
    return (access & (VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT)) == 0;
}

void checkInvariants(RandomGraph& rg) {
    RenderGraph& graph = rg.graph;
    const CompiledGraph& compiled =
        graph.compile([&](uint32_t r) { return rg.requirements.at(r); });
    const std::vector<PassId> order = executionOrder(compiled);
    ASSERT_EQ(order.size() + compiled.culled.size(), graph.passCount());
    std::vector<int> position(graph.passCount(), -1);
    for (size_t i = 0; i < order.size(); ++i) position[order[i]] = static_cast<int>(i);

    // Who wrote each version, from the declarations.
    std::map<std::pair<uint32_t, uint32_t>, PassId> writerOf;
    for (PassId p = 0; p < graph.passCount(); ++p) {
        for (const PassUse& use : graph.passUses(p)) {
            if (use.write) writerOf[{use.handle.resource, use.handle.version + 1}] = p;
        }
    }
    // Dependencies: a surviving reader's writer survives and runs first; readers of a version
    // run before its overwriter.
    for (PassId p : order) {
        for (const PassUse& use : graph.passUses(p)) {
            auto it = writerOf.find({use.handle.resource, use.handle.version});
            if (it != writerOf.end() && it->second != p && (!use.write || !use.discard)) {
                ASSERT_GE(position[it->second], 0) << "writer culled";
                EXPECT_LT(position[it->second], position[p]);
            }
            if (!use.write) {
                auto next = writerOf.find({use.handle.resource, use.handle.version + 1});
                if (next != writerOf.end() && next->second != p && position[next->second] >= 0) {
                    EXPECT_LT(position[p], position[next->second]) << "WAR";
                }
            }
        }
    }

    // Lifetimes from the declarations; overlapping lifetimes never share bytes.
    std::map<uint32_t, std::pair<uint32_t, uint32_t>> lifetime;
    for (uint32_t i = 0; i < order.size(); ++i) {
        for (const PassUse& use : graph.passUses(order[i])) {
            if (graph.isImported(use.handle.resource)) continue;
            auto [it, inserted] = lifetime.try_emplace(use.handle.resource, i, i);
            it->second.second = i;
        }
    }
    ASSERT_EQ(compiled.allocations.size(), lifetime.size());
    VkDeviceSize sum = 0;
    VkDeviceSize end = 0;
    for (const Allocation& a : compiled.allocations) {
        ASSERT_TRUE(lifetime.count(a.resource));
        EXPECT_EQ(a.firstPass, lifetime[a.resource].first);
        EXPECT_EQ(a.lastPass, lifetime[a.resource].second);
        EXPECT_EQ(a.size, rg.requirements[a.resource].size);
        EXPECT_EQ(a.offset % rg.requirements[a.resource].alignment, 0u);
        sum += a.size;
        end = std::max(end, a.offset + a.size);
    }
    EXPECT_EQ(compiled.unaliasedSize, sum);
    EXPECT_EQ(compiled.heapSize, end);
    for (const Allocation& a : compiled.allocations) {
        for (const Allocation& b : compiled.allocations) {
            if (a.resource >= b.resource) continue;
            const bool alive = a.firstPass <= b.lastPass && b.firstPass <= a.lastPass;
            const bool share = a.offset < b.offset + b.size && b.offset < a.offset + a.size;
            EXPECT_FALSE(alive && share) << a.resource << " and " << b.resource;
        }
    }

    // Barriers: supported access masks, and image layouts that chain from one to the next.
    std::vector<VkImageLayout> layout(graph.resourceCount(), VK_IMAGE_LAYOUT_UNDEFINED);
    for (uint32_t r = 0; r < graph.resourceCount(); ++r) {
        if (graph.resourceType(r) == ResourceType::Image && graph.isImported(r)) {
            layout[r] = graph.importedImage(r).initialLayout;
        }
    }
    auto checkBarrier = [&](const Barrier& b) {
        EXPECT_TRUE(accessSupported(b.srcStage, b.srcAccess)) << "src of " << b.resource;
        EXPECT_TRUE(accessSupported(b.dstStage, b.dstAccess)) << "dst of " << b.resource;
        EXPECT_NE(b.srcStage, 0u);
        EXPECT_NE(b.dstStage, 0u);
        if (b.type == ResourceType::Image) {
            EXPECT_EQ(b.oldLayout, layout[b.resource]) << "layout chain of " << b.resource;
            layout[b.resource] = b.newLayout;
        }
    };
    for (const CompiledPass& cp : compiled.passes) {
        for (const Barrier& b : cp.barriers) checkBarrier(b);
        for (const ImageLayoutInPass& l : cp.layouts) EXPECT_EQ(l.layout, layout[l.resource]);
        // Every image the pass uses is listed with its layout.
        for (const PassUse& use : graph.passUses(cp.pass)) {
            if (graph.resourceType(use.handle.resource) != ResourceType::Image) continue;
            EXPECT_TRUE(std::any_of(cp.layouts.begin(), cp.layouts.end(),
                                    [&](auto& l) { return l.resource == use.handle.resource; }));
        }
    }
    for (const Barrier& b : compiled.finalBarriers) checkBarrier(b);
    for (uint32_t r = 0; r < graph.resourceCount(); ++r) {
        if (graph.resourceType(r) == ResourceType::Image && graph.isImported(r) &&
            graph.importedImage(r).finalLayout != VK_IMAGE_LAYOUT_UNDEFINED) {
            EXPECT_EQ(layout[r], graph.importedImage(r).finalLayout);
        }
    }

    // A write followed by another use (or a use followed by a write) always has a barrier for
    // that resource somewhere after the first pass, up to the second.
    for (size_t i = 0; i < order.size(); ++i) {
        for (const PassUse& first : graph.passUses(order[i])) {
            for (size_t j = i + 1; j < order.size(); ++j) {
                bool usesIt = false;
                bool writes = first.write;
                for (const PassUse& second : graph.passUses(order[j])) {
                    if (second.handle.resource != first.handle.resource) continue;
                    usesIt = true;
                    writes = writes || second.write;
                }
                if (!usesIt) continue;
                if (writes) {
                    bool found = false;
                    for (size_t k = i + 1; k <= j && !found; ++k) {
                        found = !barriersFor(compiled, order[k], first.handle.resource).empty();
                    }
                    EXPECT_TRUE(found)
                        << "hazard on resource " << first.handle.resource << " between "
                        << graph.passName(order[i]) << " and " << graph.passName(order[j]);
                }
                break;
            }
        }
    }
}

TEST(RandomGraphs, InvariantsHold) {
    uint32_t aliased = 0;
    for (uint32_t seed = 1; seed <= 300; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        RandomGraph rg;
        ASSERT_NO_THROW(buildRandom(rg, seed));
        checkInvariants(rg);
        if (rg.graph.isCompiled() && rg.graph.compiled().savedBytes() > 0) ++aliased;
        if (::testing::Test::HasFailure()) break;
    }
    // The generator must exercise aliasing at all, or the overlap check proves nothing.
    EXPECT_GT(aliased, 30u);
}

}  // namespace
}  // namespace shadowlab::graph::test
