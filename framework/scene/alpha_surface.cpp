#include "framework/scene/alpha_surface.h"

#include "framework/shadow/alpha.h"

namespace shadowlab::scene {

float textureAlpha(const AlphaTexture& t, glm::vec2 uv, AlphaWrap wrapU, AlphaWrap wrapV) {
    glm::vec2 weight;
    const glm::ivec4 c = shadow::alphaBilinearTexels(uv, int(t.width), int(t.height),
                                                     uint32_t(wrapU), uint32_t(wrapV), weight);
    auto texel = [&](int x, int y) { return float(t.alpha[size_t(y) * t.width + size_t(x)]); };
    return shadow::alphaBilinear(texel(c.x, c.y), texel(c.z, c.y), texel(c.x, c.w), texel(c.z, c.w),
                                 weight);
}

float AlphaSurface::alpha(uint32_t triangle, glm::vec3 b) const {
    if (!texture) return baseAlpha;
    const uint32_t* v = indices->data() + 3 * size_t(triangle);
    const glm::vec2 uv = b.x * (*uvs)[v[0]] + b.y * (*uvs)[v[1]] + b.z * (*uvs)[v[2]];
    return baseAlpha * textureAlpha(*texture, uv, wrapU, wrapV);
}

bool AlphaSurface::opaque(uint32_t triangle, glm::vec3 barycentrics) const {
    return shadow::alphaOpaque(alpha(triangle, barycentrics), cutoff);
}

std::optional<AlphaSurface> alphaSurface(const Scene& scene, const Mesh& mesh) {
    if (mesh.material >= scene.materials.size()) return std::nullopt;
    const Material& m = scene.materials[mesh.material];
    if (!alphaTested(m)) return std::nullopt;
    AlphaSurface s;
    s.indices = &mesh.indices;
    s.baseAlpha = m.baseAlpha;
    s.cutoff = alphaCutoffOf(m);
    s.wrapU = m.wrapU;
    s.wrapV = m.wrapV;
    const bool textured =
        m.alphaTexture >= 0 && size_t(m.alphaTexture) < scene.alphaTextures.size();
    if (textured && !scene.alphaTextures[size_t(m.alphaTexture)].alpha.empty() &&
        mesh.uvs.size() == mesh.positions.size()) {
        s.texture = &scene.alphaTextures[size_t(m.alphaTexture)];
        s.uvs = &mesh.uvs;
    }
    return s;
}

}  // namespace shadowlab::scene
