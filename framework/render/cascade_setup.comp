#version 450
#extension GL_GOOGLE_include_directive : require
// Per cascade: active (it holds samples; else the culling draws nothing into it) and, for
// fit = samples, its orthographic projection fitted to its partition's light-view bounds with
// a margin of whole texels (light_fit.comp's closed form), depth over the scene's range.
#include "framework/render/cascade_set.glsl"

layout(local_size_x = 8) in;
layout(std430, set = 0, binding = 0) buffer Set { CascadeSet set; };
layout(std430, set = 0, binding = 1) writeonly buffer Active { uint cascadeActive[]; };

void main() {
    uint c = gl_GlobalInvocationID.x;
    if (c >= CASCADE_MAX) return;
    uint n = set.info.x;
    bool on = c < n && set.samples[c] > 0u;
    cascadeActive[c] = on ? 1u : 0u;
    if (!on || set.info.y != CASCADE_FIT_SAMPLES) return;
    vec3 lo = vec3(fromOrderedBits(set.boundsMin[3u * c]), fromOrderedBits(set.boundsMin[3u * c + 1u]),
                   fromOrderedBits(set.boundsMin[3u * c + 2u]));
    vec3 hi = vec3(fromOrderedBits(set.boundsMax[3u * c]), fromOrderedBits(set.boundsMax[3u * c + 1u]),
                   fromOrderedBits(set.boundsMax[3u * c + 2u]));
    lo.z = min(lo.z, set.sceneDepth.x);
    hi.z = max(hi.z, set.sceneDepth.y);
    vec3 magnitude = max(vec3(1.0), max(abs(lo), abs(hi)));
    vec3 ext = max(hi - lo, 1e-5 * magnitude);  // view::kMinExtent
    vec3 mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * ext;
    hi = mid + 0.5 * ext;
    float r = float(set.info.w), m = min(set.params.z, 0.25 * r);
    vec2 margin = (hi.xy - lo.xy) * m / (r - 2.0 * m);
    lo.xy -= margin;
    hi.xy += margin;
    float nearD = -hi.z, farD = -lo.z;
    mat4 proj = mat4(1.0);
    proj[0][0] = 2.0 / (hi.x - lo.x);
    proj[1][1] = -2.0 / (hi.y - lo.y);
    proj[2][2] = -1.0 / (farD - nearD);
    proj[3][0] = -(hi.x + lo.x) / (hi.x - lo.x);
    proj[3][1] = (hi.y + lo.y) / (hi.y - lo.y);
    proj[3][2] = -nearD / (farD - nearD);
    set.xforms[c].viewProj = proj * set.lightView;
}
