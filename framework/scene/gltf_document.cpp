// The single translation unit that compiles tinygltf and stb_image.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE_WRITE  // we never write glTF
#define TINYGLTF_NO_EXTERNAL_IMAGE   // external images are read only when a load needs one
                                     // (decodeImage: an alpha test, or a base colour asked for)
#include "framework/scene/gltf_document.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <set>

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include "framework/scene/path_safety.h"
#include "framework/scene/scene_error.h"

namespace shadowlab::scene {

namespace fs = std::filesystem;
using nlohmann::json;

GltfDocument::GltfDocument() : model(std::make_unique<tinygltf::Model>()) {}
GltfDocument::~GltfDocument() = default;
GltfDocument::GltfDocument(GltfDocument&&) noexcept = default;

namespace {

// Extensions that change how geometry is stored; a file that requires them cannot be read
// correctly without support, so it is refused rather than loaded wrong.
const std::set<std::string> kUnsupportedRequired = {
    "KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_mesh_quantization",
    "EXT_mesh_gpu_instancing"};

std::vector<unsigned char> readFile(const fs::path& file) {
    std::error_code ec;
    if (!fs::exists(file, ec)) refuse(file, "the file does not exist (" + file.string() + ")");
    if (!fs::is_regular_file(file, ec)) refuse(file, "the path is not a regular file");
    std::ifstream in(file, std::ios::binary);
    if (!in) refuse(file, "the file cannot be opened");
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    if (in.bad()) refuse(file, "the file cannot be read");
    return bytes;
}

uint32_t readU32(const unsigned char* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;  // glTF is little-endian, as are all our targets
}

bool isGlb(const std::vector<unsigned char>& bytes) {
    return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

// The JSON text of a .gltf, or the JSON chunk of a .glb after checking the framing.
std::string jsonText(const fs::path& file, const std::vector<unsigned char>& bytes) {
    // Said as it is: parsed as JSON, an empty or foreign file would be "not valid JSON".
    if (bytes.empty()) refuse(file, "the file is empty");
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".glb" && !isGlb(bytes))
        refuse(file, "the file is not a GLB container (it does not start with 'glTF')");
    if (!isGlb(bytes)) return std::string(bytes.begin(), bytes.end());
    if (bytes.size() < 20) refuse(file, "the GLB file is truncated before its first chunk");
    const uint32_t version = readU32(&bytes[4]);
    const uint32_t length = readU32(&bytes[8]);
    const uint32_t chunkLength = readU32(&bytes[12]);
    const uint32_t chunkType = readU32(&bytes[16]);
    if (version != 2)
        refuse(file, "the GLB container version is " + std::to_string(version) +
                         " but only version 2 is supported");
    if (length > bytes.size())
        refuse(file, "the GLB header claims " + std::to_string(length) +
                         " bytes but the file has " + std::to_string(bytes.size()));
    if (chunkType != 0x4E4F534Au) refuse(file, "the first GLB chunk is not JSON");
    if (uint64_t(chunkLength) + 20 > length)
        refuse(file, "the GLB JSON chunk runs past the end of the file");
    return std::string(reinterpret_cast<const char*>(&bytes[20]), chunkLength);
}

const json* member(const json& o, const char* key) {
    if (!o.is_object()) return nullptr;
    auto it = o.find(key);
    return it == o.end() ? nullptr : &*it;
}

// Checks made on the raw JSON before tinygltf opens any other file. Returns, per image,
// whether an alpha-tested (MASK or BLEND) material's base-colour texture uses it (with
// BaseColorImages::All, any material's).
std::vector<bool> precheck(const fs::path& file, const std::string& text, BaseColorImages which) {
    const json root = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (root.is_discarded()) refuse(file, "the file is not valid JSON");
    if (!root.is_object()) refuse(file, "the JSON root is not an object");
    const json* asset = member(root, "asset");
    const json* version = asset ? member(*asset, "version") : nullptr;
    if (!version || !version->is_string()) refuse(file, "asset.version is missing");
    const std::string v = version->get<std::string>();
    if (v.empty() || v[0] != '2')
        refuse(file, "it is glTF version " + v + " but only glTF 2.0 is supported");
    if (const json* req = member(root, "extensionsRequired"); req && req->is_array()) {
        for (const json& e : *req)
            if (e.is_string() && kUnsupportedRequired.count(e.get<std::string>()))
                refuse(file, "it requires extension " + e.get<std::string>() +
                                 ", which is not supported");
    }
    for (const char* kind : {"buffers", "images"}) {
        const json* arr = member(root, kind);
        if (!arr || !arr->is_array()) continue;
        for (size_t i = 0; i < arr->size(); ++i) {
            const json* uri = member((*arr)[i], "uri");
            if (!uri || !uri->is_string()) continue;
            if (auto reason = uriEscapeReason(uri->get<std::string>()))
                refuse(file, std::string(kind).substr(0, std::strlen(kind) - 1) + " " +
                                 std::to_string(i) + " " + *reason);
        }
    }
    std::vector<bool> needed;
    const json* images = member(root, "images");
    if (images && images->is_array()) needed.assign(images->size(), false);
    const json* materials = member(root, "materials");
    const json* textures = member(root, "textures");
    if (!materials || !materials->is_array() || !textures || !textures->is_array()) return needed;
    for (const json& m : *materials) {
        const json* mode = member(m, "alphaMode");
        const bool alphaTested = mode && (*mode == "MASK" || *mode == "BLEND");
        if (!alphaTested && which != BaseColorImages::All) continue;
        const json* pbr = member(m, "pbrMetallicRoughness");
        const json* tex = pbr ? member(*pbr, "baseColorTexture") : nullptr;
        const json* index = tex ? member(*tex, "index") : nullptr;
        if (!index || !index->is_number_unsigned() || *index >= textures->size()) continue;
        const json* source = member((*textures)[index->get<size_t>()], "source");
        if (source && source->is_number_unsigned() && *source < needed.size())
            needed[source->get<size_t>()] = true;
    }
    return needed;
}

struct ImageContext {
    const std::vector<bool>* needed;
    std::map<int, std::vector<unsigned char>>* bytes;
};

// tinygltf image callback: never decodes. Keeps the encoded bytes of the data: URI images that
// are needed (precheck); bufferView images are read later from validated ranges (tinygltf hands
// us a pointer computed from an unchecked bufferView, which we must not dereference).
bool keepImageBytes(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                    const unsigned char* data, int size, void* user) {
    auto* ctx = static_cast<ImageContext*>(user);
    if (image->bufferView != -1 || index < 0 || size_t(index) >= ctx->needed->size() ||
        !(*ctx->needed)[size_t(index)] || size <= 0)
        return true;
    (*ctx->bytes)[index].assign(data, data + size);
    return true;
}

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ';';
    while (!s.empty() && (s.back() == ';' || s.back() == ' ' || s.back() == '.')) s.pop_back();
    if (s.size() > 300) s = s.substr(0, 300) + "...";
    return s.empty() ? "unknown error" : s;
}

}  // namespace

GltfDocument readGltfDocument(const fs::path& file, BaseColorImages images) {
    GltfDocument doc;
    doc.file = file;
    const std::vector<unsigned char> bytes = readFile(file);
    const std::string text = jsonText(file, bytes);
    doc.maskImageNeeded = precheck(file, text, images);

    tinygltf::TinyGLTF loader;
    ImageContext ctx{&doc.maskImageNeeded, &doc.maskImageBytes};
    loader.SetImageLoader(&keepImageBytes, &ctx);
    std::string err, warn;
    const fs::path parent = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    bool ok;
    if (isGlb(bytes)) {
        ok = loader.LoadBinaryFromMemory(doc.model.get(), &err, &warn, bytes.data(),
                                         static_cast<unsigned int>(bytes.size()), parent.string());
    } else {
        ok = loader.LoadASCIIFromString(doc.model.get(), &err, &warn, text.data(),
                                        static_cast<unsigned int>(text.size()), parent.string());
    }
    if (!ok) refuse(file, "tinygltf refused it (" + oneLine(err) + ")");
    return doc;
}

bool decodeImage(const GltfDocument& doc, int imageIndex, DecodedImage& out) {
    const tinygltf::Model& model = *doc.model;
    if (imageIndex < 0 || size_t(imageIndex) >= model.images.size()) return false;
    const tinygltf::Image& image = model.images[size_t(imageIndex)];
    std::vector<unsigned char> external;
    const unsigned char* data = nullptr;
    size_t size = 0;
    if (auto it = doc.maskImageBytes.find(imageIndex); it != doc.maskImageBytes.end()) {
        data = it->second.data();
        size = it->second.size();
    } else if (image.bufferView >= 0) {
        if (size_t(image.bufferView) >= model.bufferViews.size())
            refuse(doc.file, "image " + std::to_string(imageIndex) + " names bufferView " +
                                 std::to_string(image.bufferView) + ", which does not exist");
        const tinygltf::BufferView& bv = model.bufferViews[size_t(image.bufferView)];
        if (bv.buffer < 0 || size_t(bv.buffer) >= model.buffers.size() ||
            bv.byteOffset > model.buffers[size_t(bv.buffer)].data.size() ||
            bv.byteLength > model.buffers[size_t(bv.buffer)].data.size() - bv.byteOffset)
            refuse(doc.file,
                   "image " + std::to_string(imageIndex) + " has a bufferView outside its buffer");
        data = model.buffers[size_t(bv.buffer)].data.data() + bv.byteOffset;
        size = bv.byteLength;
    } else if (!image.uri.empty() && !isDataUri(image.uri)) {
        // The URI was checked by precheck(): relative and inside the model's folder.
        const fs::path path = doc.file.parent_path() / percentDecode(image.uri);
        std::ifstream in(path, std::ios::binary);
        if (!in) return false;
        external.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        data = external.data();
        size = external.size();
    }
    if (!data || size == 0 || size > size_t(INT32_MAX)) return false;
    int w = 0, h = 0, comp = 0;
    unsigned char* rgba = stbi_load_from_memory(data, int(size), &w, &h, &comp, 4);
    if (!rgba) return false;
    out.width = uint32_t(w);
    out.height = uint32_t(h);
    out.rgba.assign(rgba, rgba + size_t(w) * size_t(h) * 4);
    stbi_image_free(rgba);
    return true;
}

}  // namespace shadowlab::scene
