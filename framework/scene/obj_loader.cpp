#include "framework/scene/obj_loader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <unordered_map>

#include <stb_image.h>  // compiled once, in gltf_document.cpp
#include <tiny_obj_loader.h>

#include "framework/scene/color_texture.h"
#include "framework/scene/mesh_validation.h"
#include "framework/scene/path_safety.h"
#include "framework/scene/scene_error.h"

namespace shadowlab::scene {

namespace fs = std::filesystem;

namespace {

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ';';
    while (!s.empty() && (s.back() == ';' || s.back() == ' ' || s.back() == '.')) s.pop_back();
    return s.empty() ? "unknown error" : s.substr(0, 300);
}

// The encoded bytes of an image file; empty if it cannot be read (or is too large for stb).
std::vector<unsigned char> readImageFile(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return {};
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    if (in.bad() || bytes.size() > size_t(INT32_MAX)) return {};
    return bytes;
}

// The image at `path` (a map_Kd) as RGBA8, resized to at most `side` texels a side.
bool readMapKd(const fs::path& path, uint32_t side, ColorTexture& out) {
    const std::vector<unsigned char> bytes = readImageFile(path);
    if (bytes.empty()) return false;
    int w = 0, h = 0, channels = 0;
    unsigned char* rgba =
        stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 4);
    if (!rgba) return false;
    out = resizedColorTexture(rgba, uint32_t(w), uint32_t(h), side);
    stbi_image_free(rgba);
    return true;
}

// The index in scene.colorTextures of map_Kd `name`, read once per name, as mapDTexture below;
// -1 (counted in stats.colorTexturesMissing) if it cannot be read or would leave the folder.
int mapKdTexture(const fs::path& file, std::string name, uint32_t side,
                 std::map<std::string, int>& cache, Scene& scene) {
    std::replace(name.begin(), name.end(), '\\', '/');  // MTL files written on Windows
    if (auto it = cache.find(name); it != cache.end()) return it->second;
    ColorTexture t;
    int& index = cache[name];
    if (!uriEscapeReason(name) && readMapKd(file.parent_path() / name, side, t)) {
        index = int(scene.colorTextures.size());
        scene.colorTextures.push_back(std::move(t));
    } else {
        index = -1;
        ++scene.stats.colorTexturesMissing;
    }
    return index;
}

// The first channel of the image at `path`, at 8 bits: the grey of the greyscale masks that
// map_d names (the MTL spec reads a scalar texture's first channel), and of a colour image its
// red, not its alpha channel (`-imfchan` is not read). False if it cannot be read or decoded.
bool readMapD(const fs::path& path, AlphaTexture& out) {
    const std::vector<unsigned char> bytes = readImageFile(path);
    if (bytes.empty()) return false;
    int w = 0, h = 0, channels = 0;
    unsigned char* pixels =
        stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 0);
    if (!pixels) return false;
    out.width = uint32_t(w);
    out.height = uint32_t(h);
    out.alpha.resize(size_t(w) * size_t(h));
    for (size_t i = 0; i < out.alpha.size(); ++i) out.alpha[i] = pixels[size_t(channels) * i];
    stbi_image_free(pixels);
    return true;
}

// The index in scene.alphaTextures of map_d `name` (relative to the model's folder), read once
// per name; -1 (counted in stats.texturesMissing) if it cannot be read or would leave the
// folder. Exported MTL files often name absolute paths: such a map_d is not read, and the
// model still loads.
int mapDTexture(const fs::path& file, std::string name, std::map<std::string, int>& cache,
                Scene& scene) {
    std::replace(name.begin(), name.end(), '\\', '/');  // MTL files written on Windows
    if (auto it = cache.find(name); it != cache.end()) return it->second;
    AlphaTexture t;
    int& index = cache[name];
    if (!uriEscapeReason(name) && readMapD(file.parent_path() / name, t)) {
        index = int(scene.alphaTextures.size());
        scene.alphaTextures.push_back(std::move(t));
    } else {
        index = -1;
        ++scene.stats.texturesMissing;
    }
    return index;
}

// .mtl materials: dissolve d < 1 is BLEND with baseAlpha d; a readable map_d makes the material
// MASK at 0.5 (the cut-outs of leaves and fences that map_d is used for) with baseAlpha d,
// wrapping Repeat unless the map says `-clamp on`. An unreadable map_d leaves the d material.
// With LoadOptions::colorTextureSide, map_Kd is the base-colour texture (its wrap mode where
// there is no map_d).
void addMaterials(const fs::path& file, const std::vector<tinyobj::material_t>& mtls,
                  const LoadOptions& options, Scene& scene) {
    std::map<std::string, int> textureOfName, colorOfName;
    for (const tinyobj::material_t& m : mtls) {
        Material mat;
        mat.name = m.name;
        mat.baseColor = glm::vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]);
        mat.baseAlpha = m.dissolve;
        mat.alphaMode = m.dissolve < 1.0f ? AlphaMode::Blend : AlphaMode::Opaque;
        if (options.colorTextureSide > 0 && !m.diffuse_texname.empty()) {
            mat.colorTexture =
                mapKdTexture(file, m.diffuse_texname, options.colorTextureSide, colorOfName, scene);
            mat.wrapU = mat.wrapV = m.diffuse_texopt.clamp ? AlphaWrap::Clamp : AlphaWrap::Repeat;
        }
        if (!m.alpha_texname.empty()) {
            const int texture = mapDTexture(file, m.alpha_texname, textureOfName, scene);
            if (texture >= 0) {
                mat.alphaMode = AlphaMode::Mask;
                mat.alphaCutoff = 0.5f;
                mat.alphaTexture = texture;
                mat.wrapU = mat.wrapV = m.alpha_texopt.clamp ? AlphaWrap::Clamp : AlphaWrap::Repeat;
            }
        }
        scene.materials.push_back(std::move(mat));
    }
    scene.stats.materialsLoaded = mtls.size();
}

struct CornerKey {
    uint32_t position, normal, texcoord;
    bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
    size_t operator()(const CornerKey& k) const {
        const uint64_t a = uint64_t(k.position) << 32 | k.normal;
        return std::hash<uint64_t>()(a * 0x9e3779b97f4a7c15ull ^ k.texcoord);
    }
};

// The mesh of one (shape, material) group: one vertex per distinct (position, normal, texcoord)
// corner; texcoords only when the material is alpha-tested with a texture, v flipped (OBJ's v
// points up the image, AlphaTexture row 0 is at v = 0), (0, 0) for corners without one.
Mesh groupMesh(const fs::path& file, const tinyobj::ObjReader& reader,
               const tinyobj::shape_t& shape, const std::vector<size_t>& faces, uint32_t material,
               bool textured, const ModelPlacement& placement) {
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const tinyobj::mesh_t& m = shape.mesh;
    const size_t vertexCount = attrib.vertices.size() / 3;
    const size_t normalCount = attrib.normals.size() / 3;
    const size_t texcoordCount = attrib.texcoords.size() / 2;
    Mesh mesh;
    mesh.name = shape.name;
    mesh.material = material;
    bool haveNormals = normalCount > 0;
    for (size_t f : faces)
        for (int c = 0; c < 3; ++c) {
            const tinyobj::index_t& ix = m.indices[3 * f + size_t(c)];
            if (ix.vertex_index < 0 || size_t(ix.vertex_index) >= vertexCount)
                // Numbered from 1 as in the file (tinyobjloader's indices start at 0).
                refuse(file, "face " + std::to_string(f + 1) + " of shape '" + shape.name +
                                 "' uses vertex " + std::to_string(int64_t(ix.vertex_index) + 1) +
                                 ", which is out of range for " + std::to_string(vertexCount) +
                                 " vertices (numbered from 1)");
            if (ix.normal_index < 0 || size_t(ix.normal_index) >= normalCount) haveNormals = false;
        }
    const glm::dmat4& world = placement.transform;
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
    constexpr uint32_t kNone = ~0u;
    std::unordered_map<CornerKey, uint32_t, CornerHash> remap;
    remap.reserve(faces.size() * 2);
    for (size_t f : faces) {
        for (int c = 0; c < 3; ++c) {
            const tinyobj::index_t& ix = m.indices[3 * f + size_t(c)];
            const uint32_t vi = uint32_t(ix.vertex_index);
            const uint32_t ni = haveNormals ? uint32_t(ix.normal_index) : 0u;
            const bool hasUv = ix.texcoord_index >= 0 && size_t(ix.texcoord_index) < texcoordCount;
            const uint32_t ti = textured && hasUv ? uint32_t(ix.texcoord_index) : kNone;
            auto [it, inserted] = remap.try_emplace({vi, ni, ti}, uint32_t(mesh.positions.size()));
            if (inserted) {
                const glm::dvec3 p(attrib.vertices[3 * vi], attrib.vertices[3 * vi + 1],
                                   attrib.vertices[3 * vi + 2]);
                mesh.positions.push_back(
                    glm::vec3(glm::dvec3(world * glm::dvec4(p, 1.0)) - placement.origin));
                if (haveNormals) {
                    const glm::dvec3 n(attrib.normals[3 * ni], attrib.normals[3 * ni + 1],
                                       attrib.normals[3 * ni + 2]);
                    mesh.normals.push_back(glm::vec3(normalMatrix * n));
                }
                if (textured) {
                    glm::vec2 uv(0.0f);
                    if (ti != kNone)
                        uv = {attrib.texcoords[2 * ti], 1.0f - attrib.texcoords[2 * ti + 1]};
                    // alpha.h's rule needs finite coordinates: a NaN or Inf one reads as 0.
                    for (int k = 0; k < 2; ++k)
                        if (!std::isfinite(uv[k])) uv[k] = 0.0f;
                    mesh.uvs.push_back(uv);
                }
            }
            mesh.indices.push_back(it->second);
        }
        if (mirrored) std::swap(mesh.indices[mesh.indices.size() - 2], mesh.indices.back());
    }
    return mesh;
}

}  // namespace

Scene loadObj(const fs::path& file, const ModelPlacement& placement, const LoadOptions& options) {
    std::error_code ec;
    if (!fs::exists(file, ec)) refuse(file, "the file does not exist (" + file.string() + ")");
    if (!fs::is_regular_file(file, ec)) refuse(file, "the path is not a regular file");
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(file.string(), config) || !reader.Valid())
        refuse(file, "tinyobjloader refused it (" + oneLine(reader.Error()) + ")");

    Scene scene;
    scene.name = file.stem().string();
    scene.origin = placement.origin;
    scene.materials.assign(1, defaultMaterial());
    addMaterials(file, reader.GetMaterials(), options, scene);

    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const tinyobj::mesh_t& m = shape.mesh;
        // Faces grouped by material; after triangulation every face has 3 corners.
        std::map<int, std::vector<size_t>> facesByMaterial;
        for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
            if (m.num_face_vertices[f] != 3 || 3 * f + 2 >= m.indices.size())
                refuse(file, "face " + std::to_string(f + 1) + " of shape '" + shape.name +
                                 "' was not triangulated");
            int mat = f < m.material_ids.size() ? m.material_ids[f] : -1;
            if (mat < 0 || size_t(mat) >= reader.GetMaterials().size()) mat = -1;
            facesByMaterial[mat].push_back(f);
        }
        for (const auto& [mat, faces] : facesByMaterial) {
            const uint32_t material = uint32_t(mat + 1);
            const bool textured = scene.materials[material].alphaTexture >= 0 ||
                                  scene.materials[material].colorTexture >= 0;
            Mesh mesh = groupMesh(file, reader, shape, faces, material, textured, placement);
            dropBadTriangles(mesh, scene.stats);
            if (mesh.indices.empty()) continue;
            ensureNormals(mesh);
            scene.meshes.push_back(std::move(mesh));
        }
    }
    scene.stats.meshesLoaded = scene.meshes.size();
    refuseIfNoTriangles(scene, file);
    return scene;
}

}  // namespace shadowlab::scene
