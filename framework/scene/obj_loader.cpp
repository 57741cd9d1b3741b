#include "framework/scene/obj_loader.h"

#include <map>
#include <unordered_map>

#include <tiny_obj_loader.h>

#include "framework/scene/mesh_validation.h"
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

}  // namespace

Scene loadObj(const fs::path& file, const ModelPlacement& placement) {
    std::error_code ec;
    if (!fs::exists(file, ec)) refuse(file, "the file does not exist (" + file.string() + ")");
    if (!fs::is_regular_file(file, ec)) refuse(file, "the path is not a regular file");
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(file.string(), config) || !reader.Valid())
        refuse(file, "tinyobjloader refused it (" + oneLine(reader.Error()) + ")");
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const size_t vertexCount = attrib.vertices.size() / 3;
    const size_t normalCount = attrib.normals.size() / 3;

    Scene scene;
    scene.name = file.stem().string();
    scene.origin = placement.origin;
    scene.materials.assign(1, defaultMaterial());
    for (const tinyobj::material_t& m : reader.GetMaterials()) {
        Material mat;
        mat.name = m.name;
        mat.baseColor = glm::vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]);
        mat.baseAlpha = m.dissolve;
        mat.alphaMode = m.dissolve < 1.0f ? AlphaMode::Blend : AlphaMode::Opaque;
        scene.materials.push_back(std::move(mat));
    }
    scene.stats.materialsLoaded = reader.GetMaterials().size();

    const glm::dmat4& world = placement.transform;
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;

    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const tinyobj::mesh_t& m = shape.mesh;
        // Faces grouped by material; after triangulation every face has 3 corners.
        std::map<int, std::vector<size_t>> facesByMaterial;
        for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
            if (m.num_face_vertices[f] != 3 || 3 * f + 2 >= m.indices.size())
                refuse(file, "face " + std::to_string(f) + " of shape '" + shape.name +
                                 "' was not triangulated");
            int mat = f < m.material_ids.size() ? m.material_ids[f] : -1;
            if (mat < 0 || size_t(mat) >= reader.GetMaterials().size()) mat = -1;
            facesByMaterial[mat].push_back(f);
        }
        for (const auto& [mat, faces] : facesByMaterial) {
            Mesh mesh;
            mesh.name = shape.name;
            mesh.material = uint32_t(mat + 1);
            bool haveNormals = normalCount > 0;
            for (size_t f : faces)
                for (int c = 0; c < 3; ++c) {
                    const tinyobj::index_t& ix = m.indices[3 * f + size_t(c)];
                    if (ix.vertex_index < 0 || size_t(ix.vertex_index) >= vertexCount)
                        refuse(file, "face " + std::to_string(f) + " of shape '" + shape.name +
                                         "' uses vertex " + std::to_string(ix.vertex_index) +
                                         ", which is out of range for " +
                                         std::to_string(vertexCount) + " vertices");
                    if (ix.normal_index < 0 || size_t(ix.normal_index) >= normalCount)
                        haveNormals = false;
                }
            // One output vertex per distinct (position, normal) pair.
            std::unordered_map<uint64_t, uint32_t> remap;
            remap.reserve(faces.size() * 2);
            for (size_t f : faces) {
                for (int c = 0; c < 3; ++c) {
                    const tinyobj::index_t& ix = m.indices[3 * f + size_t(c)];
                    const uint32_t vi = uint32_t(ix.vertex_index);
                    const uint32_t ni = haveNormals ? uint32_t(ix.normal_index) : 0u;
                    const uint64_t key = uint64_t(vi) << 32 | ni;
                    auto [it, inserted] = remap.try_emplace(key, uint32_t(mesh.positions.size()));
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
                    }
                    mesh.indices.push_back(it->second);
                }
                if (mirrored) std::swap(mesh.indices[mesh.indices.size() - 2], mesh.indices.back());
            }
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
