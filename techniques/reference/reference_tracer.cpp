#include "techniques/reference/reference_tracer.h"

#include <bit>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

#include "framework/shadow/sampling.h"
#include "techniques/reference/parallel_rows.h"

namespace shadowlab::reference {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// Rays per Embree stream call in truth mode (primaries of several pixels); large enough for
// the stream API's coherence gains, small enough to stay in cache.
constexpr int kTruthBatchRays = 4096;

// Everything about the light a shadow ray needs, in both coordinate systems.
struct LightSetup {
    bool spot = false;
    glm::vec3 toLight{0.0f};     // directional: -direction, unit
    glm::vec3 lightRel{0.0f};    // spot: camera-relative position
    glm::vec3 lightLocal{0.0f};  // spot: local position
    glm::vec3 axis{0.0f, -1.0f, 0.0f};
    float cone = 0.0f;
    glm::vec3 sceneOffset{0.0f};  // local = cameraRelative - sceneOffset
    float radius = 0.0f;
};

LightSetup makeLightSetup(const EmbreeScene& scene, const render::FrameView& view) {
    LightSetup s;
    s.spot = view.light.type == view::LightType::Spot;
    s.toLight = -glm::normalize(view.light.direction);
    s.axis = glm::normalize(view.light.direction);
    s.cone = view.light.coneAngle;
    s.lightRel = glm::vec3(view.light.position - view.camera.position);
    s.lightLocal = glm::vec3(view.light.position - scene.origin());
    s.sceneOffset = view.sceneOffset;
    s.radius = scene.radius();
    return s;
}

enum class RayState { Shadowed, Lit, Trace };

void fillRay(RTCRay& r, const glm::vec3& o, const glm::vec3& d, float tnear, float tfar) {
    r.org_x = o.x;
    r.org_y = o.y;
    r.org_z = o.z;
    r.tnear = tnear;
    r.dir_x = d.x;
    r.dir_y = d.y;
    r.dir_z = d.z;
    r.time = 0.0f;
    r.tfar = tfar;
    r.mask = 0xFFFFFFFFu;
    r.id = 0;
    r.flags = 0;
}

// sampling.h's rules for the sample at camera-relative p with unit geometric normal ng, and the
// shadow ray when one must be traced. eps: the pixel's selfShadowEpsilon. start: 0 for the 1-spp
// sample; a footprint sample's ray starts at footprintRayStart (directional light) or at
// spotRayStartFraction of the way to a spot light.
RayState shadowRay(const LightSetup& L, const glm::vec3& p, const glm::vec3& ng, float eps,
                   RTCRay& ray, float start = 0.0f) {
    glm::vec3 toLight = L.spot ? glm::normalize(L.lightRel - p) : L.toLight;
    if (!shadow::mayBeLit(ng, toLight, L.spot, L.axis, L.cone)) return RayState::Shadowed;
    glm::vec3 o = shadow::shadowRayOrigin(p, ng, eps) - L.sceneOffset;
    if (!L.spot) {
        fillRay(ray, o, L.toLight, start, kInf);
        return RayState::Trace;
    }
    glm::vec3 to = L.lightLocal - o;
    float dist = glm::length(to);
    if (!(dist > eps)) return RayState::Lit;  // the sample touches the light
    fillRay(ray, o, to / dist, start * dist, dist - eps);
    return RayState::Trace;
}

bool occluded(const RTCRay& r) {
    return r.tfar == -kInf;  // Embree's mark for an occluded ray
}

RTCIntersectContext coherentContext() {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    return ctx;
}

// sampling.h's crease levels (-u, +u, -v, +v) of pixel (x, y) from its four neighbours.
glm::ivec4 creaseLevels(const HostGBuffer& g, uint32_t x, uint32_t y, const glm::vec3& p,
                        const glm::vec3& n, const glm::vec3& axisU, const glm::vec3& axisV) {
    auto level = [&](int dx, int dy, const glm::vec3& halfAxis) {
        const int nx = int(x) + dx, ny = int(y) + dy;
        const bool inside = nx >= 0 && ny >= 0 && nx < int(g.width) && ny < int(g.height);
        const size_t i = inside ? size_t(ny) * g.width + size_t(nx) : 0;
        const bool has = inside && g.position[i].w > 0.0f;
        return shadow::creaseLevel(p, n, halfAxis, has, has ? glm::vec3(g.position[i]) : p,
                                   has ? g.geoNormal[i] : glm::vec3(0, 0, 1));
    };
    return {level(-1, 0, -0.5f * axisU), level(1, 0, 0.5f * axisU), level(0, -1, -0.5f * axisV),
            level(0, 1, 0.5f * axisV)};
}

struct SameScratch {
    TraceStats stats;
    std::vector<RTCRay> rays;
    std::vector<uint32_t> target;  // per ray: x * 32 + sample bit
};

struct TruthScratch {
    TraceStats stats;
    std::vector<RTCRayHit> primary;
    std::vector<RTCRay> shadow;
    std::vector<uint32_t> target;  // per shadow ray: pixel x
    std::vector<uint32_t> lit;     // per pixel of the row
};

}  // namespace

glm::vec2 truthSampleOffset(int i, int n) {
    // Base-2 radical inverse of i, and the smallest power of two 2^m >= n.
    uint32_t v = uint32_t(i), reversed = 0;
    for (int b = 0; b < 32; ++b, v >>= 1) reversed = (reversed << 1) | (v & 1u);
    uint32_t strata = std::bit_ceil(uint32_t(std::max(n, 1)));
    float y = float(double(reversed) / 4294967296.0 + 0.5 / double(strata));
    return {(float(i) + 0.5f) / float(n), y};
}

SameSamplesResult traceSameSamples(const EmbreeScene& scene, const HostGBuffer& gbuffer,
                                   const render::FrameView& view, int spp,
                                   const TraceOptions& options) {
    if (spp != 1 && spp != shadow::kSampleCount) {
        throw std::invalid_argument("same-samples tracing takes 1 or 32 samples per pixel, not " +
                                    std::to_string(spp) + ".");
    }
    const uint32_t w = gbuffer.width, h = gbuffer.height;
    const size_t n = size_t(w) * h;
    if (w != view.width || h != view.height || gbuffer.position.size() != n ||
        gbuffer.geoNormal.size() != n) {
        throw std::invalid_argument("the G-buffer (" + std::to_string(w) + "x" + std::to_string(h) +
                                    ") does not match the view (" + std::to_string(view.width) +
                                    "x" + std::to_string(view.height) + ") or its own size.");
    }
    SameSamplesResult result;
    result.visibility = metrics::ImageF(w, h, 1, 1.0f);
    if (spp == shadow::kSampleCount) result.masks.assign(n, 0u);
    const LightSetup light = makeLightSetup(scene, view);
    const glm::mat4 inv = glm::inverse(view.viewProj);
    const glm::vec2 size{float(w), float(h)};

    auto row = [&](uint32_t y, SameScratch& s) {
        s.rays.clear();
        s.target.clear();
        uint32_t* masks = spp == 1 ? nullptr : result.masks.data() + size_t(y) * w;
        float* vis = result.visibility.pixel(0, y);
        RTCRay ray;
        for (uint32_t x = 0; x < w; ++x) {
            const glm::vec4& pw = gbuffer.position[size_t(y) * w + x];
            if (!(pw.w > 0.0f)) continue;  // empty: lit, mask 0
            const glm::vec3 p(pw);
            const glm::vec3 ng = glm::normalize(gbuffer.geoNormal[size_t(y) * w + x]);
            const float eps = shadow::selfShadowEpsilon(p, light.radius);
            if (spp == 1) {
                RayState st = shadowRay(light, p, ng, eps, ray);
                if (st == RayState::Shadowed) vis[x] = 0.0f;
                if (st != RayState::Trace) continue;
                s.rays.push_back(ray);
                s.target.push_back(x * 32u);
                continue;
            }
            const glm::vec2 px{float(x), float(y)};
            glm::vec3 origin, axisU, axisV;
            const glm::vec3 d00 = shadow::pixelCornerDirection(inv, px, size);
            const glm::vec3 d10 = shadow::pixelCornerDirection(inv, px + glm::vec2(1, 0), size);
            const glm::vec3 d01 = shadow::pixelCornerDirection(inv, px + glm::vec2(0, 1), size);
            shadow::pixelFootprint(p, ng, d00, d10, d01, origin, axisU, axisV);
            float start = shadow::footprintRayStart(p, d00, d10, d01);
            if (light.spot) start = shadow::spotRayStartFraction(p, light.lightRel, start);
            shadow::clipFootprint(p, creaseLevels(gbuffer, x, y, p, ng, axisU, axisV), origin,
                                  axisU, axisV);
            for (int k = 0; k < shadow::kSampleCount; ++k) {
                glm::vec3 q = shadow::footprintSample(origin, axisU, axisV, k);
                RayState st = shadowRay(light, q, ng, eps, ray, start);
                if (st == RayState::Shadowed) masks[x] |= 1u << k;
                if (st != RayState::Trace) continue;
                s.rays.push_back(ray);
                s.target.push_back(x * 32u + uint32_t(k));
            }
        }
        s.stats.shadowRays += s.rays.size();
        if (!s.rays.empty()) {
            RTCIntersectContext ctx = coherentContext();
            rtcOccluded1M(scene.handle(), &ctx, s.rays.data(), unsigned(s.rays.size()),
                          sizeof(RTCRay));
        }
        for (size_t i = 0; i < s.rays.size(); ++i) {
            if (!occluded(s.rays[i])) continue;
            uint32_t x = s.target[i] / 32u, k = s.target[i] % 32u;
            if (masks)
                masks[x] |= 1u << k;
            else
                vis[x] = 0.0f;
        }
        if (masks) {
            for (uint32_t x = 0; x < w; ++x)
                vis[x] = 1.0f - float(std::popcount(masks[x])) / float(shadow::kSampleCount);
        }
    };
    std::mutex statsMutex;
    TraceStats total;
    detail::parallelRows<SameScratch>(
        h, options.threads, options.progress, row,
        [&](const SameScratch& s) {
            scene.checkError("tracing shadow rays");
            std::lock_guard lock(statsMutex);
            total.shadowRays += s.stats.shadowRays;
        },
        options.rowsDone, options.cancel);
    if (options.stats) *options.stats = total;
    return result;
}

metrics::ImageF traceTruth(const EmbreeScene& scene, const render::FrameView& view,
                           int raysPerPixel, const TraceOptions& options) {
    if (raysPerPixel < 1 || raysPerPixel > 256) {
        throw std::invalid_argument("truth tracing takes 1 to 256 rays per pixel, not " +
                                    std::to_string(raysPerPixel) + ".");
    }
    const uint32_t w = view.width, h = view.height;
    const int N = raysPerPixel;
    metrics::ImageF out(w, h, 1, 1.0f);
    const LightSetup light = makeLightSetup(scene, view);
    const glm::mat4 inv = glm::inverse(view.viewProj);
    const glm::vec2 size{float(w), float(h)};
    const glm::vec3 forward = glm::normalize(view.camera.forward);
    const glm::vec3 eye = -view.sceneOffset;  // the camera in local coordinates
    std::vector<glm::vec2> offsets(N);
    for (int i = 0; i < N; ++i) offsets[i] = truthSampleOffset(i, N);
    const uint32_t pixelsPerBatch = std::max(1, kTruthBatchRays / N);

    auto row = [&](uint32_t y, TruthScratch& s) {
        s.lit.assign(w, 0u);
        for (uint32_t x0 = 0; x0 < w; x0 += pixelsPerBatch) {
            const uint32_t x1 = std::min(w, x0 + pixelsPerBatch);
            s.primary.clear();
            for (uint32_t x = x0; x < x1; ++x) {
                for (int i = 0; i < N; ++i) {
                    glm::vec3 d = shadow::pixelCornerDirection(
                        inv, glm::vec2(float(x), float(y)) + offsets[i], size);
                    // The rasteriser clips at the near and far planes (view depth).
                    float cosF = glm::dot(d, forward);
                    RTCRayHit rh;
                    fillRay(rh.ray, eye, d, view.camera.nearPlane / cosF,
                            view.camera.farPlane / cosF);
                    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                    s.primary.push_back(rh);
                }
            }
            s.stats.primaryRays += s.primary.size();
            RTCIntersectContext ctx = coherentContext();
            rtcIntersect1M(scene.handle(), &ctx, s.primary.data(), unsigned(s.primary.size()),
                           sizeof(RTCRayHit));
            s.shadow.clear();
            s.target.clear();
            RTCRay ray;
            for (size_t j = 0; j < s.primary.size(); ++j) {
                const RTCRayHit& rh = s.primary[j];
                const uint32_t x = x0 + uint32_t(j / N);
                if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
                    ++s.lit[x];  // misses are lit
                    continue;
                }
                const glm::vec3 d(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
                const glm::vec3 p = d * rh.ray.tfar;  // camera-relative hit
                glm::vec3 ng = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
                if (glm::dot(ng, p) > 0.0f) ng = -ng;  // face the camera, as the G-buffer does
                const float eps = shadow::selfShadowEpsilon(p, light.radius);
                RayState st = shadowRay(light, p, ng, eps, ray);
                if (st == RayState::Lit) ++s.lit[x];
                if (st != RayState::Trace) continue;
                s.shadow.push_back(ray);
                s.target.push_back(x);
            }
            s.stats.shadowRays += s.shadow.size();
            if (!s.shadow.empty()) {
                rtcOccluded1M(scene.handle(), &ctx, s.shadow.data(), unsigned(s.shadow.size()),
                              sizeof(RTCRay));
            }
            for (size_t j = 0; j < s.shadow.size(); ++j)
                if (!occluded(s.shadow[j])) ++s.lit[s.target[j]];
        }
        float* vis = out.pixel(0, y);
        for (uint32_t x = 0; x < w; ++x) vis[x] = float(s.lit[x]) / float(N);
    };
    std::mutex statsMutex;
    TraceStats total;
    detail::parallelRows<TruthScratch>(
        h, options.threads, options.progress, row,
        [&](const TruthScratch& s) {
            scene.checkError("tracing primary and shadow rays");
            std::lock_guard lock(statsMutex);
            total.primaryRays += s.stats.primaryRays;
            total.shadowRays += s.stats.shadowRays;
        },
        options.rowsDone, options.cancel);
    if (options.stats) *options.stats = total;
    return out;
}

}  // namespace shadowlab::reference
