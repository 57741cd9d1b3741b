#pragma once
// Runs a compiled RenderGraph on a gpu::Device: creates the transient resources inside one
// aliased heap, records every surviving pass with its barriers, and wraps each pass in GPU
// timestamps. Transients are kept between frames while the graph's allocation plan is unchanged.

#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "framework/graph/render_graph.h"

namespace shadowlab::gpu {
class Device;
class Heap;
class Image;
class TimestampPool;
}  // namespace shadowlab::gpu

namespace shadowlab::graph {

struct PassTiming {
    std::string name;
    double gpuMs = 0.0;
};

class GraphExecutor {
  public:
    explicit GraphExecutor(gpu::Device& device);
    ~GraphExecutor();
    GraphExecutor(const GraphExecutor&) = delete;
    GraphExecutor& operator=(const GraphExecutor&) = delete;

    // Compiles `graph` with the device's memory requirements, (re)creates transients when the
    // plan changed, and records all passes into cmd. Resources are valid until the next call.
    void record(RenderGraph& graph, VkCommandBuffer cmd);
    // Per-pass GPU times of the last recorded frame; call after its submission completed.
    std::vector<PassTiming> timings() const;

    VkDeviceSize transientBytes() const { return m_heapSize; }
    VkDeviceSize savedBytes() const { return m_savedBytes; }

    // Physical objects behind a handle of the last recorded graph (tests, readback).
    VkImage image(uint32_t resource) const;
    VkImageView imageView(uint32_t resource) const;
    VkImageView imageLayerView(uint32_t resource, uint32_t layer) const;
    VkBuffer buffer(uint32_t resource) const;

  private:
    struct Physical;
    void allocate(const RenderGraph& graph);
    std::string planSignature(const RenderGraph& graph) const;

    gpu::Device& m_device;
    std::unique_ptr<gpu::TimestampPool> m_timestamps;
    std::unique_ptr<gpu::Heap> m_heap;
    std::vector<std::unique_ptr<Physical>> m_physical;  // indexed by resource
    std::string m_signature;
    VkDeviceSize m_heapSize = 0;
    VkDeviceSize m_savedBytes = 0;
    const RenderGraph* m_graph = nullptr;
};

}  // namespace shadowlab::graph
