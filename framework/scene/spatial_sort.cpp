#include "framework/scene/spatial_sort.h"

#include <algorithm>
#include <numeric>

#include <meshoptimizer.h>

namespace shadowlab::scene {

namespace {

// Spreads the low 21 bits of x so that there are two zero bits between each.
uint64_t spreadBits(uint64_t x) {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffull;
    x = (x | x << 16) & 0x1f0000ff0000ffull;
    x = (x | x << 8) & 0x100f00f00f00f00full;
    x = (x | x << 4) & 0x10c30c30c30c30c3ull;
    x = (x | x << 2) & 0x1249249249249249ull;
    return x;
}

// LSD radix sort of (key, triangle) pairs, 16 bits per pass over the 63-bit keys: O(n) and
// several times faster than std::sort for the multi-million-triangle procedural scenes.
void radixSort(std::vector<uint64_t>& keys, std::vector<uint32_t>& order) {
    const size_t n = keys.size();
    std::vector<uint64_t> keysTmp(n);
    std::vector<uint32_t> orderTmp(n);
    std::vector<size_t> count(1 << 16);
    for (int shift = 0; shift < 64; shift += 16) {
        std::fill(count.begin(), count.end(), 0);
        for (uint64_t k : keys) ++count[(k >> shift) & 0xffff];
        if (count[keys.empty() ? 0 : (keys[0] >> shift) & 0xffff] == n) continue;  // all equal
        size_t sum = 0;
        for (size_t& c : count) {
            const size_t c0 = c;
            c = sum;
            sum += c0;
        }
        for (size_t i = 0; i < n; ++i) {
            const size_t dst = count[(keys[i] >> shift) & 0xffff]++;
            keysTmp[dst] = keys[i];
            orderTmp[dst] = order[i];
        }
        keys.swap(keysTmp);
        order.swap(orderTmp);
    }
}

template <typename T>
void remapStream(std::vector<T>& stream, const std::vector<uint32_t>& remap, size_t uniqueCount) {
    if (stream.empty()) return;
    std::vector<T> out(uniqueCount);
    meshopt_remapVertexBuffer(out.data(), stream.data(), stream.size(), sizeof(T), remap.data());
    stream.swap(out);
}

}  // namespace

uint64_t morton3(const glm::vec3& unit) {
    const glm::vec3 c = glm::clamp(unit, glm::vec3(0.0f), glm::vec3(1.0f));
    constexpr float kScale = float((1 << 21) - 1);
    return spreadBits(uint64_t(c.x * kScale)) | spreadBits(uint64_t(c.y * kScale)) << 1 |
           spreadBits(uint64_t(c.z * kScale)) << 2;
}

void spatialSort(Mesh& mesh) {
    const size_t triCount = mesh.indices.size() / 3;
    if (triCount == 0 || mesh.positions.empty()) return;
    const std::vector<glm::vec3>& p = mesh.positions;
    Bounds b;
    for (size_t i = 0; i < mesh.indices.size(); ++i) b.extend(p[mesh.indices[i]]);
    const glm::vec3 extent = glm::max(b.extent(), glm::vec3(1e-30f));
    std::vector<uint64_t> keys(triCount);
    for (size_t t = 0; t < triCount; ++t) {
        const glm::vec3 c =
            (p[mesh.indices[3 * t]] + p[mesh.indices[3 * t + 1]] + p[mesh.indices[3 * t + 2]]) *
            (1.0f / 3.0f);
        keys[t] = morton3((c - b.min) / extent);
    }
    std::vector<uint32_t> order(triCount);
    std::iota(order.begin(), order.end(), 0u);
    radixSort(keys, order);

    std::vector<uint32_t> sorted(mesh.indices.size());
    for (size_t t = 0; t < triCount; ++t) {
        const uint32_t src = order[t];
        sorted[3 * t] = mesh.indices[3 * src];
        sorted[3 * t + 1] = mesh.indices[3 * src + 1];
        sorted[3 * t + 2] = mesh.indices[3 * src + 2];
    }

    // Vertices in first-use order; unreferenced vertices are dropped.
    std::vector<uint32_t> remap(mesh.positions.size());
    const size_t unique = meshopt_optimizeVertexFetchRemap(remap.data(), sorted.data(),
                                                           sorted.size(), mesh.positions.size());
    meshopt_remapIndexBuffer(sorted.data(), sorted.data(), sorted.size(), remap.data());
    mesh.indices.swap(sorted);
    remapStream(mesh.positions, remap, unique);
    remapStream(mesh.normals, remap, unique);
    remapStream(mesh.uvs, remap, unique);
}

}  // namespace shadowlab::scene
