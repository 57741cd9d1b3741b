#pragma once
// Reading a glTF 2.0 file (.gltf or .glb) into a tinygltf::Model, safely: the JSON is checked
// before tinygltf touches the file system (URIs may not leave the model's folder, unsupported
// required extensions are refused), and images are never decoded except the base-colour
// textures of MASK materials, whose alpha channel is all the renderer needs.
// The only TINYGLTF_IMPLEMENTATION / STB_IMAGE_IMPLEMENTATION live in gltf_document.cpp.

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
    // Encoded bytes of the images that MASK materials need and that came from data: URIs
    // (tinygltf decodes the base64; we keep the PNG/JPEG bytes and decode them ourselves).
    std::map<int, std::vector<unsigned char>> maskImageBytes;
    std::vector<bool> maskImageNeeded;  // per glTF image
    GltfDocument();
    ~GltfDocument();
    GltfDocument(GltfDocument&&) noexcept;
};

// Throws SceneError for a missing/unreadable file, invalid GLB framing or JSON, escaping URIs,
// unsupported required extensions, and whatever tinygltf refuses.
GltfDocument readGltfDocument(const std::filesystem::path& file);

// Decodes the alpha channel of glTF image `image` (for a MASK material). Returns false if the
// image cannot be read or decoded (the material then falls back to its base-colour alpha).
// Throws SceneError only for out-of-range bufferViews.
bool decodeAlphaImage(const GltfDocument& doc, int image, AlphaTexture& out);

}  // namespace shadowlab::scene
