#include "framework/scene/scene.h"

namespace shadowlab::scene {

size_t Scene::triangleCount() const {
    size_t n = 0;
    for (const Mesh& m : meshes) n += m.indices.size() / 3;
    return n;
}

size_t Scene::vertexCount() const {
    size_t n = 0;
    for (const Mesh& m : meshes) n += m.positions.size();
    return n;
}

Bounds Scene::bounds() const {
    Bounds b;
    for (const Mesh& m : meshes)
        for (uint32_t i : m.indices) b.extend(m.positions[i]);  // referenced vertices only
    return b;
}

bool Scene::hasAlphaMasked() const {
    for (const Mesh& m : meshes)
        if (m.material < materials.size() && alphaTested(materials[m.material]))
            return true;
    return false;
}

}  // namespace shadowlab::scene
