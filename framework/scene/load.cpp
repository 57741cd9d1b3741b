#include "framework/scene/load.h"

#include <algorithm>
#include <cctype>

#include "framework/scene/gltf_loader.h"
#include "framework/scene/obj_loader.h"
#include "framework/scene/scene_error.h"
#include "framework/scene/scene_file.h"
#include "framework/scene/spatial_sort.h"

namespace shadowlab::scene {

namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const fs::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

}  // namespace

bool isModelFile(const fs::path& file) {
    const std::string ext = lowerExtension(file);
    return ext == ".gltf" || ext == ".glb" || ext == ".obj";
}

uint32_t colorTextureSideFor(uint32_t imageSide) {
    uint32_t side = 64;
    while (side < imageSide && side < 2048) side *= 2;
    return side;
}

Scene loadModel(const fs::path& file, const ModelPlacement& placement, const LoadOptions& options) {
    const std::string ext = lowerExtension(file);
    Scene scene;
    if (ext == ".gltf" || ext == ".glb") {
        scene = loadGltf(file, placement, options);
    } else if (ext == ".obj") {
        scene = loadObj(file, placement, options);
    } else {
        refuse(file, "the extension '" + ext + "' is not a model format (.gltf, .glb, .obj)");
    }
    for (Mesh& m : scene.meshes) spatialSort(m);
    return scene;
}

Scene loadScene(const fs::path& file, const LoadOptions& options) {
    // Before the extension: a folder or a typo is not "an unsupported extension". The whole
    // path is named, as the file name of a folder ("/tmp/") can be empty.
    std::error_code ec;
    if (fs::is_directory(file, ec))
        throw SceneError("'" + file.string() +
                         "' is a folder, not a scene file (.json, .gltf, .glb, .obj).");
    if (!fs::exists(file, ec)) refuse(file, "the file does not exist (" + file.string() + ")");
    if (lowerExtension(file) == ".json") {
        Scene s = loadSceneFile(file, options);
        fitColorTextures(s);
        return s;
    }
    if (!isModelFile(file))
        refuse(file, "the extension '" + file.extension().string() +
                         "' is not supported (.gltf, .glb, .obj, .json)");
    Scene s = loadModel(file, {}, options);
    fitColorTextures(s);
    return s;
}

void appendScene(Scene& scene, Scene&& part) {
    if (scene.materials.empty()) scene.materials.assign(1, defaultMaterial());
    const uint32_t materialBase = uint32_t(scene.materials.size());
    const int textureBase = int(scene.alphaTextures.size());
    const int colorBase = int(scene.colorTextures.size());
    for (Material& m : part.materials) {
        if (m.alphaTexture >= 0) m.alphaTexture += textureBase;
        if (m.colorTexture >= 0) m.colorTexture += colorBase;
        scene.materials.push_back(std::move(m));
    }
    for (AlphaTexture& t : part.alphaTextures) scene.alphaTextures.push_back(std::move(t));
    for (ColorTexture& t : part.colorTextures) scene.colorTextures.push_back(std::move(t));
    for (Mesh& m : part.meshes) {
        // An empty part material list means every mesh uses the default (index 0).
        m.material = part.materials.empty() ? 0 : m.material + materialBase;
        scene.meshes.push_back(std::move(m));
    }
    scene.stats.degenerateDropped += part.stats.degenerateDropped;
    scene.stats.nonFiniteDropped += part.stats.nonFiniteDropped;
    scene.stats.meshesLoaded += part.stats.meshesLoaded;
    scene.stats.materialsLoaded += part.stats.materialsLoaded;
    scene.stats.primitivesSkipped += part.stats.primitivesSkipped;
    scene.stats.texturesMissing += part.stats.texturesMissing;
    scene.stats.colorTexturesMissing += part.stats.colorTexturesMissing;
}

}  // namespace shadowlab::scene
