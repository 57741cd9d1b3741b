#pragma once
// Reading a glTF 2.0 file (.gltf or .glb) into a tinygltf::Model, safely: the JSON is checked
// before tinygltf touches the file system (URIs may not leave the model's folder, unsupported
// required extensions are refused), and images are never decoded except the base-colour
// textures of alpha-tested materials (their alpha channel) and, when asked for, the base-colour
// textures of every material (for the lit image).
// The only TINYGLTF_IMPLEMENTATION / STB_IMAGE_IMPLEMENTATION live in gltf_document.cpp.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "framework/scene/scene.h"

namespace tinygltf {
class Model;
}

namespace shadowlab::scene {

struct GltfDocument {
    std::filesystem::path file;
    std::unique_ptr<tinygltf::Model> model;
    // Encoded bytes of the images that are needed (see maskImageNeeded) and that came from
    // data: URIs (tinygltf decodes the base64; we keep the PNG/JPEG bytes and decode them
    // ourselves).
    std::map<int, std::vector<unsigned char>> maskImageBytes;
    // Per glTF image: an alpha-tested material's base colour, or any material's base colour
    // when base-colour textures were asked for.
    std::vector<bool> maskImageNeeded;
    GltfDocument();
    ~GltfDocument();
    GltfDocument(GltfDocument&&) noexcept;
};

// Throws SceneError for a missing/unreadable file, invalid GLB framing or JSON, escaping URIs,
// unsupported required extensions, and whatever tinygltf refuses.
// Which base-colour images a load decodes: alpha-tested materials' (their alpha), or every
// material's (LoadOptions::colorTextureSide > 0).
enum class BaseColorImages { AlphaTestedOnly, All };
GltfDocument readGltfDocument(const std::filesystem::path& file,
                              BaseColorImages images = BaseColorImages::AlphaTestedOnly);

struct DecodedImage {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4, as the file encodes it
};

// Decodes glTF image `image` to RGBA8. Returns false if the image cannot be read or decoded
// (a material then falls back to its base-colour factor). Throws SceneError only for
// out-of-range bufferViews.
bool decodeImage(const GltfDocument& doc, int image, DecodedImage& out);

}  // namespace shadowlab::scene
