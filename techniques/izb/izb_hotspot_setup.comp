#version 450
#extension GL_GOOGLE_include_directive : require
// Hot-spot reprojection, step 2 of 2 (one workgroup): a tile whose longest list reaches the
// threshold is hot; layer 1 is layer 0's projection cropped to the square around the hot
// tiles' box (plus a margin), so the same grid resolution spreads over a smaller area and each
// texel holds fewer samples (zoom^2 times fewer). Writes the routing header (the build sends the samples of hot
// tiles to layer 1), both layers' transforms, the layers' activity for caster culling, and
// what was found. No hot tile: layer 1 is inactive and receives nothing.
#include "izb_common.glsl"

layout(local_size_x = 256) in;
layout(std430, set = 0, binding = 0) readonly buffer Base { LightXform base; };
layout(std430, set = 0, binding = 1) buffer Route {
    IZB_ROUTE_HEADER_MEMBERS
    uint tileLongest[];
} route;
layout(std430, set = 0, binding = 2) writeonly buffer Layers { LightXform layers[2]; };
// active[2] (render::CasterCulling's per-view gate), then hot tiles, then the zoom (float
// bits): layer 0's texel size over layer 1's.
layout(std430, set = 0, binding = 3) writeonly buffer Found { uint found[4]; };

// Thresholds tried: pc.layer.z samples in one list times 1, 2, 4 .. 128. The lowest whose hot
// tiles fit in a square at most 1/IZB_MIN_ZOOM of the grid's side wins: where hot tiles are
// everywhere (a sun grazing the whole view), a crop of all of them would be no tighter, but
// the hottest of them still get one. None fits: layer 1 stays inactive.
#define IZB_LEVELS 8
#define IZB_MIN_ZOOM 2.0

shared uint sLo[IZB_LEVELS][2], sHi[IZB_LEVELS][2], sCount[IZB_LEVELS];

void main() {
    uint lid = gl_LocalInvocationIndex;
    if (lid < IZB_LEVELS) {
        sLo[lid][0] = sLo[lid][1] = 0xffffffffu;
        sHi[lid][0] = sHi[lid][1] = 0u;
        sCount[lid] = 0u;
    }
    barrier();
    uint side = uint(pc.layer.x), perRow = uint(pc.layer.y);
    float grid = float(pc.size.x), margin = pc.layer.w;
    // At least one sample: an empty tile is never hot.
    uint hot0 = max(1u, uint(ceil(pc.layer.z)));
    for (uint t = lid; t < perRow * perRow; t += 256u) {
        uint n = route.tileLongest[t];
        uint x = t % perRow, y = t / perRow;
        for (uint k = 0u; k < IZB_LEVELS && n >= (hot0 << k); ++k) {
            atomicMin(sLo[k][0], x);
            atomicMin(sLo[k][1], y);
            atomicMax(sHi[k][0], x);
            atomicMax(sHi[k][1], y);
            atomicAdd(sCount[k], 1u);
        }
    }
    barrier();
    if (lid != 0u) return;
    int level = -1;
    vec2 lo = vec2(0.0), hi = vec2(0.0);
    for (int k = 0; k < IZB_LEVELS && level < 0; ++k) {
        if (sCount[k] == 0u) break;
        // The hot tiles' box in layer 0's texels, grown by the margin (pc.layer.w texels: the
        // shadow-ray origins of routed samples, and their 32 spp footprints, stay inside).
        lo = vec2(sLo[k][0], sLo[k][1]) * float(side) - margin;
        hi = min(vec2(sHi[k][0] + 1u, sHi[k][1] + 1u) * float(side), vec2(grid)) + margin;
        if (grid / max(hi.x - lo.x, hi.y - lo.y) >= IZB_MIN_ZOOM) level = k;
    }
    uint hotSamples = level >= 0 ? hot0 << uint(level) : 0xffffffffu;
    uint hotTiles = level >= 0 ? sCount[level] : 0u;
    route.info = uvec4(IZB_ROUTE_HOTSPOT, 2u, side, perRow);
    route.hot = uvec4(hotSamples, hotTiles, 0u, 0u);
    layers[0] = base;
    LightXform cropped = base;
    float zoom = 1.0;
    if (level >= 0) {
        // A square: layer 1's texels stay square.
        float extent = max(hi.x - lo.x, hi.y - lo.y);
        vec2 centre = 0.5 * (lo + hi);
        zoom = grid / extent;
        // NDC of layer 0 -> NDC of layer 1: x' = zoom * (x - c), in clip space (w-scaled), so
        // it holds for a spot light's perspective as well.
        vec2 c = centre / grid * 2.0 - 1.0;
        mat4 crop = mat4(1.0);
        crop[0][0] = zoom;
        crop[1][1] = zoom;
        crop[3][0] = -zoom * c.x;
        crop[3][1] = -zoom * c.y;
        cropped.viewProj = crop * base.viewProj;
    }
    layers[1] = cropped;
    found[0] = 1u;
    found[1] = level >= 0 ? 1u : 0u;
    found[2] = hotTiles;
    found[3] = floatBitsToUint(zoom);
}
