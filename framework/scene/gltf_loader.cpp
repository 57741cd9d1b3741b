#include "framework/scene/gltf_loader.h"

#include <cmath>
#include <cstring>

#include <tiny_gltf.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "framework/scene/color_texture.h"
#include "framework/scene/gltf_accessor.h"
#include "framework/scene/gltf_document.h"
#include "framework/scene/mesh_validation.h"
#include "framework/scene/scene_error.h"

namespace shadowlab::scene {

namespace fs = std::filesystem;

namespace {

// A DAG whose nodes are shared by many parents can expand exponentially; stop well before a
// hostile file could make traversal hang.
constexpr size_t kMaxNodeInstances = 1u << 20;

glm::dmat4 localMatrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());  // column-major, as glm
    glm::dmat4 m(1.0);
    if (n.translation.size() == 3)
        m[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
    if (n.rotation.size() == 4) {
        const glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // w,x,y,z
        const double len = glm::length(q);
        if (len > 0.0) m = m * glm::dmat4(glm::mat3_cast(q / len));
    }
    if (n.scale.size() == 3)
        m = m * glm::dmat4(glm::dmat3(glm::dvec3(1, 0, 0) * n.scale[0],
                                      glm::dvec3(0, 1, 0) * n.scale[1],
                                      glm::dvec3(0, 0, 1) * n.scale[2]));
    return m;
}

// glTF sampler wrap modes (GL enums) as the alpha rule's.
AlphaWrap alphaWrap(int glWrap) {
    constexpr int kClampToEdge = 33071, kMirroredRepeat = 33648;  // else REPEAT (10497, default)
    return glWrap == kClampToEdge      ? AlphaWrap::Clamp
           : glWrap == kMirroredRepeat ? AlphaWrap::Mirror
                                       : AlphaWrap::Repeat;
}

AlphaMode alphaMode(const fs::path& file, const tinygltf::Material& m, size_t index) {
    if (m.alphaMode.empty() || m.alphaMode == "OPAQUE") return AlphaMode::Opaque;
    if (m.alphaMode == "MASK") return AlphaMode::Mask;
    if (m.alphaMode == "BLEND") return AlphaMode::Blend;
    refuse(file,
           "material " + std::to_string(index) + " has unknown alphaMode '" + m.alphaMode + "'");
}

class GltfFlattener {
  public:
    GltfFlattener(const GltfDocument& doc, const ModelPlacement& placement,
                  const LoadOptions& options, Scene& scene)
        : m_doc(doc),
          m_model(*doc.model),
          m_file(doc.file),
          m_placement(placement),
          m_options(options),
          m_scene(scene) {}

    // Each base-colour image is decoded once, for whatever its materials need of it: the
    // alpha of alpha-tested ones, the colour (resized to LoadOptions) of all when asked for.
    void loadMaterials() {
        m_scene.materials.assign(1, defaultMaterial());
        const size_t images = m_model.images.size();
        std::vector<uint8_t> needAlpha(images, 0), needColor(images, 0);
        for (const tinygltf::Material& g : m_model.materials) {
            const int image = baseColorImage(g);
            if (image < 0) continue;
            needAlpha[size_t(image)] |= g.alphaMode == "MASK" || g.alphaMode == "BLEND";
            needColor[size_t(image)] |= m_options.colorTextureSide > 0;
        }
        std::vector<int> alphaOf(images, -1), colorOf(images, -1);
        for (size_t i = 0; i < images; ++i) {
            if (!needAlpha[i] && !needColor[i]) continue;
            DecodedImage decoded;
            if (!decodeImage(m_doc, int(i), decoded)) {
                m_scene.stats.texturesMissing += needAlpha[i];
                m_scene.stats.colorTexturesMissing += needColor[i];
                continue;
            }
            if (needAlpha[i]) {
                AlphaTexture t{decoded.width, decoded.height, {}};
                t.alpha.resize(size_t(t.width) * t.height);
                for (size_t k = 0; k < t.alpha.size(); ++k) t.alpha[k] = decoded.rgba[4 * k + 3];
                alphaOf[i] = int(m_scene.alphaTextures.size());
                m_scene.alphaTextures.push_back(std::move(t));
            }
            if (needColor[i]) {
                colorOf[i] = int(m_scene.colorTextures.size());
                m_scene.colorTextures.push_back(resizedColorTexture(decoded.rgba.data(),
                                                                    decoded.width, decoded.height,
                                                                    m_options.colorTextureSide));
            }
        }
        for (size_t i = 0; i < m_model.materials.size(); ++i) {
            const tinygltf::Material& g = m_model.materials[i];
            Material m;
            m.name = g.name;
            m.alphaMode = alphaMode(m_file, g, i);
            m.alphaCutoff = float(g.alphaCutoff);
            const std::vector<double>& f = g.pbrMetallicRoughness.baseColorFactor;
            if (f.size() == 4) {
                m.baseColor = glm::vec3(float(f[0]), float(f[1]), float(f[2]));
                m.baseAlpha = float(f[3]);
            }
            if (const int image = baseColorImage(g); image >= 0) {
                if (alphaTested(m)) m.alphaTexture = alphaOf[size_t(image)];
                m.colorTexture = colorOf[size_t(image)];
                const int sampler =
                    m_model.textures[size_t(g.pbrMetallicRoughness.baseColorTexture.index)].sampler;
                if (sampler >= 0 && size_t(sampler) < m_model.samplers.size()) {
                    m.wrapU = alphaWrap(m_model.samplers[size_t(sampler)].wrapS);
                    m.wrapV = alphaWrap(m_model.samplers[size_t(sampler)].wrapT);
                }
            }
            m_scene.materials.push_back(std::move(m));
        }
        m_scene.stats.materialsLoaded += m_model.materials.size();
    }

    void flatten() {
        const size_t nodeCount = m_model.nodes.size();
        for (size_t i = 0; i < nodeCount; ++i)
            for (int c : m_model.nodes[i].children)
                if (c < 0 || size_t(c) >= nodeCount)
                    refuse(m_file, "node " + std::to_string(i) + " has child " + std::to_string(c) +
                                       ", which does not exist");
        std::vector<int> roots;
        if (!m_model.scenes.empty()) {
            int s = m_model.defaultScene < 0 ? 0 : m_model.defaultScene;
            if (size_t(s) >= m_model.scenes.size())
                refuse(m_file, "the default scene " + std::to_string(s) + " does not exist");
            roots = m_model.scenes[size_t(s)].nodes;
        } else {
            std::vector<bool> isChild(nodeCount, false);
            for (const tinygltf::Node& n : m_model.nodes)
                for (int c : n.children) isChild[size_t(c)] = true;
            for (size_t i = 0; i < nodeCount; ++i)
                if (!isChild[i]) roots.push_back(int(i));
        }
        for (int r : roots) {
            if (r < 0 || size_t(r) >= nodeCount)
                refuse(m_file,
                       "the scene names node " + std::to_string(r) + ", which does not exist");
            visit(r);
        }
    }

  private:
    // The glTF image of a material's base-colour texture; -1 without one (or out of range).
    int baseColorImage(const tinygltf::Material& g) const {
        const int tex = g.pbrMetallicRoughness.baseColorTexture.index;
        if (tex < 0 || size_t(tex) >= m_model.textures.size()) return -1;
        const int image = m_model.textures[size_t(tex)].source;
        return image >= 0 && size_t(image) < m_model.images.size() ? image : -1;
    }

    // Iterative depth-first traversal (deep chains must not overflow the stack). A node that
    // is its own ancestor is a cycle and refused; shared subtrees (instancing) are allowed.
    void visit(int root) {
        struct Frame {
            int node;
            size_t nextChild;
            glm::dmat4 world;
        };
        std::vector<uint8_t> onPath(m_model.nodes.size(), 0);
        std::vector<Frame> stack;
        auto push = [&](int node, const glm::dmat4& parent) {
            if (onPath[size_t(node)])
                refuse(m_file, "the node graph is recursive (node " + std::to_string(node) +
                                   " is its own ancestor)");
            if (++m_instances > kMaxNodeInstances)
                refuse(m_file, "the node graph expands to more than " +
                                   std::to_string(kMaxNodeInstances) + " node instances");
            onPath[size_t(node)] = 1;
            const glm::dmat4 world = parent * localMatrix(m_model.nodes[size_t(node)]);
            stack.push_back({node, 0, world});
            addMeshInstance(node, world);
        };
        push(root, m_placement.transform);
        while (!stack.empty()) {
            Frame& f = stack.back();
            const std::vector<int>& children = m_model.nodes[size_t(f.node)].children;
            if (f.nextChild < children.size()) {
                const int child = children[f.nextChild++];
                const glm::dmat4 world = f.world;  // push may reallocate `stack`
                push(child, world);
            } else {
                onPath[size_t(f.node)] = 0;
                stack.pop_back();
            }
        }
    }

    void addMeshInstance(int nodeIndex, const glm::dmat4& world) {
        const tinygltf::Node& node = m_model.nodes[size_t(nodeIndex)];
        if (node.mesh < 0) return;
        if (size_t(node.mesh) >= m_model.meshes.size())
            refuse(m_file, "node " + std::to_string(nodeIndex) + " names mesh " +
                               std::to_string(node.mesh) + ", which does not exist");
        const tinygltf::Mesh& mesh = m_model.meshes[size_t(node.mesh)];
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            std::string name =
                (node.name.empty() ? mesh.name : node.name) + "#" + std::to_string(p);
            addPrimitive(mesh.primitives[p], world, std::move(name));
        }
    }

    void addPrimitive(const tinygltf::Primitive& prim, const glm::dmat4& world, std::string name) {
        const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode > TINYGLTF_MODE_TRIANGLE_FAN)
            refuse(m_file, "primitive mode " + std::to_string(mode) + " is not a glTF mode");
        auto posIt = prim.attributes.find("POSITION");
        if (mode < TINYGLTF_MODE_TRIANGLES || posIt == prim.attributes.end()) {
            ++m_scene.stats.primitivesSkipped;
            return;
        }
        Mesh mesh;
        mesh.name = std::move(name);
        if (prim.material >= 0 && size_t(prim.material) >= m_model.materials.size())
            refuse(m_file, "a primitive names material " + std::to_string(prim.material) +
                               ", which does not exist");
        mesh.material = uint32_t(prim.material + 1);
        std::vector<glm::vec3> pos = readVec3(m_file, m_model, posIt->second, "POSITION");
        const size_t n = pos.size();

        std::vector<uint32_t> raw;
        if (prim.indices >= 0) {
            raw = readIndices(m_file, m_model, prim.indices, n);
        } else {
            raw.resize(n);
            for (size_t i = 0; i < n; ++i) raw[i] = uint32_t(i);
        }
        mesh.indices = toTriangleList(raw, mode);

        std::vector<glm::vec3> normals;
        if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
            normals = readVec3(m_file, m_model, it->second, "NORMAL");
            if (normals.size() != n)
                refuse(m_file, "accessor " + std::to_string(it->second) + " (NORMAL) has " +
                                   std::to_string(normals.size()) + " elements but POSITION has " +
                                   std::to_string(n));
        }
        const Material& material = m_scene.materials[mesh.material];
        if (material.alphaTexture >= 0 || material.colorTexture >= 0) {
            const int set = m_model.materials[size_t(prim.material)]
                                .pbrMetallicRoughness.baseColorTexture.texCoord;
            const std::string semantic = "TEXCOORD_" + std::to_string(set);
            if (auto it = prim.attributes.find(semantic); it != prim.attributes.end()) {
                mesh.uvs = readVec2(m_file, m_model, it->second, semantic.c_str());
                // alpha.h's rule needs finite coordinates: a NaN or Inf one reads as 0.
                for (glm::vec2& uv : mesh.uvs)
                    for (int k = 0; k < 2; ++k)
                        if (!std::isfinite(uv[k])) uv[k] = 0.0f;
                if (mesh.uvs.size() != n)
                    refuse(m_file, "accessor " + std::to_string(it->second) + " (" + semantic +
                                       ") has " + std::to_string(mesh.uvs.size()) +
                                       " elements but POSITION has " + std::to_string(n));
            } else {
                mesh.uvs.assign(n, glm::vec2(0.0f));  // invariant: uvs present iff textured
            }
        }

        // To world space, relative to the scene origin, in double.
        mesh.positions.resize(n);
        for (size_t i = 0; i < n; ++i)
            mesh.positions[i] =
                glm::vec3(glm::dvec3(world * glm::dvec4(pos[i], 1.0)) - m_placement.origin);
        if (!normals.empty()) {
            const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
            mesh.normals.resize(n);
            for (size_t i = 0; i < n; ++i)
                mesh.normals[i] = glm::vec3(normalMatrix * glm::dvec3(normals[i]));
        }
        if (glm::determinant(glm::dmat3(world)) < 0.0)  // mirrored: keep front faces CCW
            for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
                std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);

        dropBadTriangles(mesh, m_scene.stats);
        if (mesh.indices.empty()) return;
        ensureNormals(mesh);
        m_scene.meshes.push_back(std::move(mesh));
    }

    static std::vector<uint32_t> toTriangleList(const std::vector<uint32_t>& v, int mode) {
        std::vector<uint32_t> out;
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            out.assign(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 3 * 3));
        } else if (v.size() >= 3) {
            out.reserve((v.size() - 2) * 3);
            for (size_t i = 0; i + 2 < v.size(); ++i) {
                if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {  // glTF 2.0 spec, section 3.7.2.1
                    const bool odd = i % 2 == 1;
                    out.insert(out.end(), {v[i], v[i + (odd ? 2 : 1)], v[i + (odd ? 1 : 2)]});
                } else {  // fan
                    out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
                }
            }
        }
        return out;
    }

    const GltfDocument& m_doc;
    const tinygltf::Model& m_model;
    const fs::path& m_file;
    const ModelPlacement& m_placement;
    const LoadOptions& m_options;
    Scene& m_scene;
    size_t m_instances = 0;
};

}  // namespace

Scene loadGltf(const fs::path& file, const ModelPlacement& placement, const LoadOptions& options) {
    const GltfDocument doc =
        readGltfDocument(file, options.colorTextureSide > 0 ? BaseColorImages::All
                                                            : BaseColorImages::AlphaTestedOnly);
    Scene scene;
    scene.name = file.stem().string();
    scene.origin = placement.origin;
    GltfFlattener flattener(doc, placement, options, scene);
    flattener.loadMaterials();
    flattener.flatten();
    scene.stats.meshesLoaded = scene.meshes.size();
    refuseIfNoTriangles(scene, file);
    return scene;
}

}  // namespace shadowlab::scene
