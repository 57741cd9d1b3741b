#pragma once
// Helpers for the scene tests: temporary folders, base64 data: URIs, tiny glTF documents.

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace shadowlab::scene::test {

// A fresh folder removed (with its contents) when the object dies.
class TempDir {
  public:
    TempDir() {
        static std::atomic<int> counter{0};
        m_path = std::filesystem::temp_directory_path() /
                 ("shadowlab_scene_test_" + std::to_string(::getpid()) + "_" +
                  std::to_string(counter++));
        std::filesystem::create_directories(m_path);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(m_path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }
    std::filesystem::path write(const std::string& name, const std::string& text) const {
        const std::filesystem::path p = m_path / name;
        std::filesystem::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }

  private:
    std::filesystem::path m_path;
};

inline std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t b0 = bytes[i];
        const uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0;
        const uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const uint32_t v = b0 << 16 | b1 << 8 | b2;
        out += kTable[(v >> 18) & 63];
        out += kTable[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? kTable[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kTable[v & 63] : '=';
    }
    return out;
}

// Raw buffer bytes: positions (VEC3 FLOAT) then indices (UNSIGNED_INT).
inline std::vector<unsigned char> packBuffer(const std::vector<glm::vec3>& positions,
                                             const std::vector<uint32_t>& indices) {
    std::vector<unsigned char> bytes(positions.size() * 12 + indices.size() * 4);
    std::memcpy(bytes.data(), positions.data(), positions.size() * 12);
    std::memcpy(bytes.data() + positions.size() * 12, indices.data(), indices.size() * 4);
    return bytes;
}

// A complete one-mesh glTF: accessor 0 = POSITION, accessor 1 = indices, buffer 0 embedded as
// a data: URI unless `bufferUri` is given. Tests mutate the JSON to make it malformed.
inline nlohmann::json tinyGltf(const std::vector<glm::vec3>& positions,
                               const std::vector<uint32_t>& indices,
                               const std::string& bufferUri = "") {
    using nlohmann::json;
    const std::vector<unsigned char> bytes = packBuffer(positions, indices);
    const size_t posBytes = positions.size() * 12;
    json doc;
    doc["asset"] = {{"version", "2.0"}};
    doc["scene"] = 0;
    doc["scenes"] = json::array({{{"nodes", {0}}}});
    doc["nodes"] = json::array({{{"mesh", 0}}});
    doc["meshes"] = json::array(
        {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}})}}});
    doc["buffers"] = json::array(
        {{{"byteLength", bytes.size()},
          {"uri", bufferUri.empty() ? "data:application/octet-stream;base64," + base64(bytes)
                                    : bufferUri}}});
    doc["bufferViews"] = json::array(
        {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", posBytes}},
         {{"buffer", 0}, {"byteOffset", posBytes}, {"byteLength", indices.size() * 4}}});
    doc["accessors"] = json::array({{{"bufferView", 0},
                                     {"componentType", 5126},
                                     {"count", positions.size()},
                                     {"type", "VEC3"}},
                                    {{"bufferView", 1},
                                     {"componentType", 5125},
                                     {"count", indices.size()},
                                     {"type", "SCALAR"}}});
    return doc;
}

// Two triangles of a unit quad in the XZ plane.
inline std::vector<glm::vec3> quadPositions() {
    return {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 0, 1}};
}
inline std::vector<uint32_t> quadIndices() {
    return {0, 1, 2, 2, 1, 3};
}

}  // namespace shadowlab::scene::test
