#include "framework/scene/gltf_accessor.h"

#include <cstring>

#include <tiny_gltf.h>

#include "framework/scene/scene_error.h"

namespace shadowlab::scene {

namespace fs = std::filesystem;

namespace {

// Upper bound on elements per accessor: far above any real scene, low enough that a hostile
// count cannot make us allocate gigabytes of zeros.
constexpr size_t kMaxElements = size_t(1) << 28;

size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
    }
}

std::string name(int accessor) {
    return "accessor " + std::to_string(accessor);
}

// A checked [data, data + length) view of one bufferView.
struct ByteRange {
    const unsigned char* data = nullptr;
    size_t length = 0;
    size_t stride = 0;  // 0: tightly packed
};

ByteRange bufferViewRange(const fs::path& file, const tinygltf::Model& model, int view,
                          const std::string& who) {
    if (view < 0 || size_t(view) >= model.bufferViews.size())
        refuse(file, who + " names bufferView " + std::to_string(view) + ", which does not exist");
    const tinygltf::BufferView& bv = model.bufferViews[size_t(view)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model.buffers.size())
        refuse(file, "bufferView " + std::to_string(view) + " names buffer " +
                         std::to_string(bv.buffer) + ", which does not exist");
    const std::vector<unsigned char>& data = model.buffers[size_t(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
        refuse(file,
               "bufferView " + std::to_string(view) + " (offset " + std::to_string(bv.byteOffset) +
                   ", length " + std::to_string(bv.byteLength) + ") runs past the end of buffer " +
                   std::to_string(bv.buffer) + " (" + std::to_string(data.size()) + " bytes)");
    if (bv.byteStride != 0 && (bv.byteStride < 4 || bv.byteStride > 252 || bv.byteStride % 4))
        refuse(file, "bufferView " + std::to_string(view) + " has invalid byteStride " +
                         std::to_string(bv.byteStride));
    return {data.data() + bv.byteOffset, bv.byteLength, bv.byteStride};
}

// Checks that `count` elements of `elementSize` bytes at `offset` with the view's stride fit.
const unsigned char* checkedElements(const fs::path& file, const ByteRange& r, size_t offset,
                                     size_t count, size_t elementSize, const std::string& who,
                                     size_t* strideOut) {
    const size_t stride = r.stride ? r.stride : elementSize;
    if (stride < elementSize)
        refuse(file, who + " has elements of " + std::to_string(elementSize) +
                         " bytes but a byteStride of " + std::to_string(stride));
    const bool fits = offset <= r.length && count > 0 &&
                      (count - 1) <= (r.length - offset) / stride &&
                      (count - 1) * stride + elementSize <= r.length - offset;
    if (!fits)
        refuse(file, who + " (" + std::to_string(count) + " elements at offset " +
                         std::to_string(offset) + ") runs past the end of its bufferView (" +
                         std::to_string(r.length) + " bytes)");
    *strideOut = stride;
    return r.data + offset;
}

float readComponent(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? p[0] / 255.0f : p[0];
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? v / 65535.0f : v;
        }
        default:
            return 0.0f;
    }
}

uint32_t readIndex(const unsigned char* p, int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return p[0];
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        default: {
            uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

const tinygltf::Accessor& getAccessor(const fs::path& file, const tinygltf::Model& model,
                                      int accessor, const char* semantic) {
    if (accessor < 0 || size_t(accessor) >= model.accessors.size())
        refuse(file, std::string(semantic) + " names " + name(accessor) + ", which does not exist");
    const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
    if (a.count == 0) refuse(file, name(accessor) + " (" + semantic + ") has no elements");
    if (a.count > kMaxElements)
        refuse(file, name(accessor) + " has an implausible count of " + std::to_string(a.count));
    return a;
}

// Reads `components` floats per element into out (size count * components), applying sparse.
void readFloats(const fs::path& file, const tinygltf::Model& model, int accessor, int components,
                std::vector<float>& out) {
    const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
    const size_t compSize = componentSize(a.componentType);
    const size_t elemSize = compSize * size_t(components);
    out.assign(a.count * size_t(components), 0.0f);  // no bufferView: zeros (spec)
    if (a.bufferView >= 0) {
        const ByteRange r = bufferViewRange(file, model, a.bufferView, name(accessor));
        size_t stride = 0;
        const unsigned char* p =
            checkedElements(file, r, a.byteOffset, a.count, elemSize, name(accessor), &stride);
        for (size_t i = 0; i < a.count; ++i, p += stride)
            for (int c = 0; c < components; ++c)
                out[i * size_t(components) + size_t(c)] =
                    readComponent(p + size_t(c) * compSize, a.componentType, a.normalized);
    }
    if (!a.sparse.isSparse) return;
    const std::string who = name(accessor) + " sparse";
    const int n = a.sparse.count;
    const int idxType = a.sparse.indices.componentType;
    const size_t idxSize = componentSize(idxType);
    if (n <= 0 || size_t(n) > a.count || idxSize == 0 || idxType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
        refuse(file, who + " storage is invalid");
    const ByteRange ir = bufferViewRange(file, model, a.sparse.indices.bufferView, who);
    const ByteRange vr = bufferViewRange(file, model, a.sparse.values.bufferView, who);
    size_t is = 0, vs = 0;
    const unsigned char* ip =
        checkedElements(file, {ir.data, ir.length, 0}, size_t(a.sparse.indices.byteOffset),
                        size_t(n), idxSize, who + " indices", &is);
    const unsigned char* vp =
        checkedElements(file, {vr.data, vr.length, 0}, size_t(a.sparse.values.byteOffset),
                        size_t(n), elemSize, who + " values", &vs);
    for (int k = 0; k < n; ++k, ip += is, vp += vs) {
        const uint32_t target = readIndex(ip, idxType);
        if (target >= a.count)
            refuse(file, who + " index " + std::to_string(target) + " is out of range for " +
                             std::to_string(a.count) + " elements");
        for (int c = 0; c < components; ++c)
            out[size_t(target) * size_t(components) + size_t(c)] =
                readComponent(vp + size_t(c) * compSize, a.componentType, a.normalized);
    }
}

}  // namespace

std::vector<glm::vec3> readVec3(const fs::path& file, const tinygltf::Model& model, int accessor,
                                const char* semantic) {
    const tinygltf::Accessor& a = getAccessor(file, model, accessor, semantic);
    if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        refuse(file, name(accessor) + " (" + semantic + ") must be VEC3 of FLOAT but has type " +
                         std::to_string(a.type) + " and component type " +
                         std::to_string(a.componentType));
    std::vector<float> f;
    readFloats(file, model, accessor, 3, f);
    std::vector<glm::vec3> out(a.count);
    std::memcpy(out.data(), f.data(), f.size() * sizeof(float));
    return out;
}

std::vector<glm::vec2> readVec2(const fs::path& file, const tinygltf::Model& model, int accessor,
                                const char* semantic) {
    const tinygltf::Accessor& a = getAccessor(file, model, accessor, semantic);
    const bool typeOk =
        a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                          a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
    if (a.type != TINYGLTF_TYPE_VEC2 || !typeOk)
        refuse(file, name(accessor) + " (" + semantic +
                         ") must be VEC2 of FLOAT or normalized unsigned integers");
    std::vector<float> f;
    readFloats(file, model, accessor, 2, f);
    std::vector<glm::vec2> out(a.count);
    std::memcpy(out.data(), f.data(), f.size() * sizeof(float));
    return out;
}

std::vector<uint32_t> readIndices(const fs::path& file, const tinygltf::Model& model, int accessor,
                                  size_t vertexCount) {
    const tinygltf::Accessor& a = getAccessor(file, model, accessor, "indices");
    const int ct = a.componentType;
    if (a.type != TINYGLTF_TYPE_SCALAR || (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                           ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                           ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        refuse(file, name(accessor) + " (indices) must be SCALAR of unsigned integers");
    if (a.sparse.isSparse)
        refuse(file, name(accessor) + " (indices) is sparse, which is not supported");
    if (a.bufferView < 0) refuse(file, name(accessor) + " (indices) has no bufferView");
    const ByteRange r = bufferViewRange(file, model, a.bufferView, name(accessor));
    size_t stride = 0;
    const unsigned char* p =
        checkedElements(file, r, a.byteOffset, a.count, componentSize(ct), name(accessor), &stride);
    std::vector<uint32_t> out(a.count);
    for (size_t i = 0; i < a.count; ++i, p += stride) {
        out[i] = readIndex(p, ct);
        if (out[i] >= vertexCount)
            refuse(file, name(accessor) + " index " + std::to_string(out[i]) +
                             " is out of range for " + std::to_string(vertexCount) + " vertices");
    }
    return out;
}

}  // namespace shadowlab::scene
