#pragma once
// Validated reading of glTF accessors. tinygltf parses the JSON but does not check that an
// accessor's bytes lie inside its bufferView and buffer, so every range is checked here before
// a single byte is read; any violation is a SceneError naming the accessor.

#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

namespace tinygltf {
class Model;
}

namespace shadowlab::scene {

// Reads a VEC3 FLOAT accessor (POSITION, NORMAL). Sparse accessors are applied.
std::vector<glm::vec3> readVec3(const std::filesystem::path& file, const tinygltf::Model& model,
                                int accessor, const char* semantic);

// Reads a VEC2 accessor (TEXCOORD_n): FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT.
std::vector<glm::vec2> readVec2(const std::filesystem::path& file, const tinygltf::Model& model,
                                int accessor, const char* semantic);

// Reads a SCALAR UNSIGNED_BYTE/SHORT/INT index accessor and checks every index is below
// `vertexCount`.
std::vector<uint32_t> readIndices(const std::filesystem::path& file, const tinygltf::Model& model,
                                  int accessor, size_t vertexCount);

}  // namespace shadowlab::scene
