#version 450
#extension GL_GOOGLE_include_directive : require
// Build: every G-buffer sample that may be lit is pushed onto its light texel's list (atomic
// head exchange; the node index is the pixel index, so a node stores only its next pointer),
// and the texel keeps its farthest sample depth for the culling prepass. Samples that do not
// face the light, or lie outside a spot cone, are shadowed by definition (sampling.h).
#include "izb_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 0) readonly buffer Xform { LightXform xform; };
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 4) buffer Nodes { uint next[]; };
layout(std430, set = 0, binding = 5) buffer MaxDepth { uint maxDepth[]; };
layout(std430, set = 0, binding = 6) buffer Shadowed { uint shadowed[]; };

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    uint width = pc.size.y, height = pc.size.z, grid = pc.size.x;
    if (px.x >= width || px.y >= height) return;
    uint idx = px.y * width + px.x;
    next[idx] = IZB_EMPTY;
    vec4 p = texelFetch(gPosition, ivec2(px), 0);
    if (p.w <= 0.0) {  // nothing drawn: lit, never inserted
        shadowed[idx] = 0u;
        return;
    }
    vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
    bool isSpot = xform.light.w > 0.5;
    vec3 toLight = toLightFrom(xform, p.xyz);
    bool mayLit = mayBeLit(ng, toLight, isSpot, xform.spot.xyz, xform.spot.w);
    shadowed[idx] = mayLit ? 0u : 1u;
    bool outsideCone = isSpot && !insideSpotCone(toLight, xform.spot.xyz, xform.spot.w);
    // With N.L culling off the samples are inserted and tested anyway (cost only): the facing
    // rule above already fixed their result.
    if (outsideCone || (!mayLit && (pc.size.w & IZB_FLAG_NL_CULL) != 0u)) return;

    vec4 c = xform.viewProj * vec4(p.xyz, 1.0);
    if (c.w <= 0.0) return;  // behind a spot light: cannot be lit through the cone
    vec3 ndc = c.xyz / c.w;
    // Samples on the fitted frustum's boundary round to the edge texels (clamped).
    ivec2 t = clamp(ivec2(floor((ndc.xy * 0.5 + 0.5) * float(grid))), ivec2(0), ivec2(grid - 1u));
    uint texel = uint(t.y) * grid + uint(t.x);
    // Positive floats order like their bits; > 0 keeps "non-empty" distinct from empty (0).
    atomicMax(maxDepth[texel], floatBitsToUint(clamp(ndc.z, 1e-7, 1.0)));
    next[idx] = atomicExchange(head[texel], idx + 1u);
}
