#include "framework/render/cascade_layout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shadowlab::render {

std::vector<float> splitDistances(SplitScheme scheme, int count, float near, float far,
                                  float lambda) {
    if (count < 1 || count > kMaxCascades) {
        throw std::invalid_argument("cascade count " + std::to_string(count) + " is outside [1, " +
                                    std::to_string(kMaxCascades) + "]");
    }
    if (!(lambda >= 0.0f && lambda <= 1.0f))
        throw std::invalid_argument("the practical split lambda must be in [0, 1]");
    if (!(near > 0.0f && far > near && std::isfinite(far)))
        throw std::invalid_argument("cascade splits need 0 < near < far, finite");
    std::vector<float> d(size_t(count) + 1);
    for (int i = 0; i <= count; ++i) {
        const double t = double(i) / count;
        const double uniform = near + (double(far) - near) * t;
        const double logarithmic = near * std::pow(double(far) / near, t);
        double v = uniform;
        if (scheme == SplitScheme::Logarithmic) v = logarithmic;
        if (scheme == SplitScheme::Practical || scheme == SplitScheme::Sdsm)
            v = lambda * logarithmic + (1.0 - lambda) * uniform;
        d[size_t(i)] = float(v);
    }
    d.front() = near;  // exact ends: no sample falls outside the first or the last cascade
    d.back() = far;
    return d;
}

glm::vec2 sceneDepthRange(const render::FrameView& view, const scene::Bounds& localBounds) {
    const float camNear = view.camera.nearPlane, camFar = view.camera.farPlane;
    if (localBounds.empty()) return {camNear, camFar};
    const glm::vec3 f = glm::normalize(view.camera.forward);
    float lo = 1e30f, hi = -1e30f;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 c((i & 1) ? localBounds.max.x : localBounds.min.x,
                    (i & 2) ? localBounds.max.y : localBounds.min.y,
                    (i & 4) ? localBounds.max.z : localBounds.min.z);
        const float d = glm::dot(c + view.sceneOffset, f);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    const float near = std::clamp(lo, camNear, camFar);
    const float far = std::clamp(hi, camNear, camFar);
    // A scene entirely behind the camera or before its near plane: keep the camera's range.
    if (!(far > near * 1.0001f)) return {camNear, camFar};
    return {near, far};
}

std::array<glm::vec3, 8> sliceCorners(const render::FrameView& view, float d0, float d1) {
    const glm::mat4 inv = glm::inverse(view.viewProj);
    const glm::vec3 f = glm::normalize(view.camera.forward);
    std::array<glm::vec3, 8> out{};
    for (int i = 0; i < 4; ++i) {
        const glm::vec2 ndc((i & 1) ? 1.0f : -1.0f, (i & 2) ? 1.0f : -1.0f);
        glm::vec4 h = inv * glm::vec4(ndc, 1.0f, 1.0f);
        glm::vec3 dir = glm::vec3(h) / h.w;  // a point on the far plane along the corner ray
        const float along = glm::dot(dir, f);
        dir /= along;  // one unit of view depth
        out[size_t(i)] = dir * d0;
        out[size_t(i) + 4] = dir * d1;
    }
    return out;
}

view::LightSpace fitCascade(CascadeFit fit, const render::FrameView& view,
                            const std::array<glm::vec3, 8>& corners,
                            const scene::Bounds& localBounds, uint32_t resolution) {
    const view::Light& light = view.light;
    const glm::mat4 lv = view::lightView(light, view.camera.position);
    // The scene's light-space depth: the near side must hold every caster towards the light.
    view::Box sceneBox;
    sceneBox.extend(localBounds.min + view.sceneOffset);
    sceneBox.extend(localBounds.max + view.sceneOffset);
    const view::Box sceneLs = view::lightSpaceBounds(lv, sceneBox);
    glm::vec3 lo, hi;
    if (fit == CascadeFit::Stable) {
        glm::vec3 centre(0.0f);
        for (const glm::vec3& c : corners) centre += c / 8.0f;
        float radius = 0.0f;
        for (const glm::vec3& c : corners) radius = std::max(radius, glm::length(c - centre));
        // Rounded up to a fixed step so that float noise never changes the extent (which
        // would rescale the texel grid).
        radius = std::ceil(radius * 16.0f) / 16.0f;
        const glm::vec3 cl = glm::vec3(lv * glm::vec4(centre, 1.0f));
        lo = glm::vec3(cl.x - radius, cl.y - radius, 0.0f);
        hi = glm::vec3(cl.x + radius, cl.y + radius, 0.0f);
    } else {
        view::Box b;
        for (const glm::vec3& c : corners) b.extend(glm::vec3(lv * glm::vec4(c, 1.0f)));
        lo = b.min;
        hi = b.max;
        // Nothing outside the scene casts or receives: clip x, y to it where it is smaller.
        if (!sceneLs.empty()) {
            lo = glm::max(lo, sceneLs.min);
            hi = glm::min(hi, sceneLs.max);
            if (hi.x <= lo.x || hi.y <= lo.y) {
                lo = b.min;
                hi = b.max;
            }
        }
    }
    if (!sceneLs.empty()) {
        lo.z = sceneLs.min.z;
        hi.z = sceneLs.max.z;
    } else {
        lo.z = -1.0f;
        hi.z = 1.0f;
    }
    view::LightSpace ls = view::fitToBounds(light, view.camera.position, lo, hi);
    if (fit == CascadeFit::Stable) view::snapToTexels(ls, resolution, view.camera.position);
    return ls;
}

}  // namespace shadowlab::render
