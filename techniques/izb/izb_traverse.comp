#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#extension GL_KHR_shader_subgroup_basic : require
// izb.traverse = compute: the traversal without the rasteriser. Every (triangle, layer) pair
// takes the texel box the raster path's `bbox` cover takes (izb_traverse.geom, the straddling
// triangles' box included), tests each texel's farthest sample depth against the triangle's
// conservative depth plane there (the raster path's early depth test, izb.cull) and walks the
// texel's list with the raster path's code (izbWalk, with its exact texel-overlap test), so both
// paths shadow exactly the same samples.
//
// Two dispatches, each its own variant (IZB_PHASE; one copy of the walk each):
// 0: one invocation per (triangle, layer). Of the box's coarse tiles the triangle can touch
//    and reach (its depth against the tile's farthest sample depth, izb_traverse_tiles.comp),
//    one with at most kLaneTexels texels to test is walked by the invocation, a larger one
//    queued for phase 1: a lane walking a large tile alone would hold its whole subgroup
//    (lavapipe runs 8 lanes in step). A tile the queue cannot hold is walked where it is
//    (correct, only slower; counted, and the next frame's queue is larger).
// 1: persistent subgroups take queued coarse tiles (a subgroup's lanes set the triangle up once,
//    where a workgroup's would set it up once per subgroup: 8 times on lavapipe); for each fine
//    tile in it that the triangle can touch and reach, the lanes take its rows.
// Variants (CMake): IZB_PHASE; IZB_WALK 0 linked, 1 compact, 2 32 spp, 3 32 spp with the
// coverage table; IZB_ALPHA as the fragment shaders. izb.work has no compute variant (its warp
// model counts fragments of the rasteriser).
#define IZB_COMPUTE 1
layout(local_size_x = 64) in;

#if IZB_WALK == 0
#include "izb_walk_linked.glsl"
#elif IZB_WALK == 1
#include "izb_walk_compact.glsl"
#elif IZB_WALK == 2
#define IZB_LUT 0
#include "izb_walk32.glsl"
#else
#define IZB_LUT 1
#include "izb_walk32.glsl"
#endif
#include "izb_depth_plane.glsl"
#include "izb_light_plane.glsl"

#if IZB_ALPHA
layout(std430, set = 0, binding = 13) readonly buffer AlphaVertices { AlphaVertex alphaVertices[]; };
#endif
layout(std430, set = 0, binding = 14) readonly buffer Indices { uint indices[]; };
layout(std430, set = 0, binding = 15) readonly buffer Vertices { float vertexData[]; };  // 6 floats
layout(std430, set = 0, binding = 16) readonly buffer MaxDepth { uint maxDepth[]; };  // float bits
// The scene's draws (IzbComputeDraws, izb_compute_traversal.h): a header, then per draw its
// first index, triangles, vertex offset and first triangle in the frame's numbering.
layout(std430, set = 0, binding = 17) readonly buffer Draws {
    IZB_COMPUTE_DRAWS_MEMBERS
    uvec4 draws[];
} table;
layout(std430, set = 0, binding = 18) buffer Queue {
    IZB_COMPUTE_QUEUE_MEMBERS
    uvec2 items[];  // (triangle, layer << 24 | chunk)
} queue;
layout(std430, set = 0, binding = 19) readonly buffer Active { uint layerActive[]; };  // per layer
// Farthest sample depth per fine and coarse tile of each layer (izb_traverse_tiles.comp).
layout(std430, set = 0, binding = 20) readonly buffer Fine { uint fineMax[]; };
layout(std430, set = 0, binding = 21) readonly buffer Coarse { uint coarseMax[]; };

const uint kLaneTexels = IZB_COMPUTE_LANE_TEXELS;
const uint kFine = IZB_COMPUTE_FINE, kCoarse = IZB_COMPUTE_COARSE;

// The draw holding triangle tri (draws are in triangle order): a binary search over the few
// draws of a scene, the same for neighbouring triangles.
uvec4 drawOf(uint tri) {
    uint lo = 0u, hi = table.info.x;  // draws[lo].w <= tri < draws[hi].w
    while (hi - lo > 1u) {
        uint mid = (lo + hi) >> 1u;
        if (table.draws[mid].w <= tri) lo = mid;
        else hi = mid;
    }
    return table.draws[lo];
}

// Loads triangle tri as the traversal's inputs (izb_traverse_inputs.glsl), camera-relative.
void loadTriangle(uint tri, uint layer) {
    uvec4 d = drawOf(tri);
    uint first = d.x + 3u * (tri - d.w);
    uint idx[3];
    vec3 v[3];
    for (int i = 0; i < 3; ++i) {
        idx[i] = uint(int(indices[first + uint(i)]) + int(d.z));
        uint o = 6u * idx[i];
        v[i] = vec3(vertexData[o], vertexData[o + 1u], vertexData[o + 2u]) + pc.sceneOffset.xyz;
    }
    inV0 = v[0];
    inV1 = v[1];
    inV2 = v[2];
    inLayer = layer;
    izbUseLayer(layer);
#if IZB_ALPHA
    inUv0 = alphaVertices[idx[0]].uv;
    inUv1 = alphaVertices[idx[1]].uv;
    inUv2 = alphaVertices[idx[2]].uv;
    inMaterial = alphaVertices[idx[0]].material;
#endif
}

// The texel box [lo, hi) of the raster path's bbox cover and its conservative depth plane
// (izb_traverse.geom's rules); false when it misses the grid or cannot shadow.
bool cover(out uvec2 lo, out uvec2 hi, out DepthPlane z) {
    vec3 v[3] = vec3[](inV0, inV1, inV2);
    float grid = float(pc.size.x);
    vec2 tLo, tHi;
    if (izbStraddles(v)) {  // at depth 0: every texel of the box is walked
        if (!izbStraddleBox(v, grid, pc.misc.z, tLo, tHi)) return false;
        z.usePlane = false;
        z.nearest = 0.0;
    } else {
        vec2 ndcLo = vec2(1e30), ndcHi = vec2(-1e30);
        vec2 t[3];
        float zs[3];
        for (int i = 0; i < 3; ++i) {
            vec4 c = xform.viewProj * vec4(v[i], 1.0);
            vec3 ndc = c.xyz / c.w;
            ndcLo = min(ndcLo, ndc.xy);
            ndcHi = max(ndcHi, ndc.xy);
            t[i] = (ndc.xy * 0.5 + 0.5) * grid;
            zs[i] = ndc.z;
        }
        tLo = clamp(floor((ndcLo * 0.5 + 0.5) * grid) - pc.misc.z, vec2(0.0), vec2(grid));
        tHi = clamp(ceil((ndcHi * 0.5 + 0.5) * grid) + pc.misc.z, vec2(0.0), vec2(grid));
        z = makeDepthPlane(t, zs);
    }
    if (any(greaterThanEqual(tLo, tHi))) return false;
    lo = uvec2(tLo);
    hi = uvec2(tHi);
    return true;
}

bool culling() { return (pc.size.w & IZB_FLAG_CULL) != 0u; }

// The raster path's early depth test at texel t, then its walk.
void walkTexel(ShadowVolume sv, DepthPlane z, uvec2 t) {
    if (culling()) {
        // The rasteriser's depth at the texel centre, clamped (depth clamp), must be less than
        // the farthest sample depth (0 in an empty texel: never).
        float d = clamp(depthAt(z, vec2(t) + 0.5), 0.0, 1.0);
        if (!(d < uintBitsToFloat(maxDepth[izbTexelBase() + t.y * pc.size.x + t.x]))) return;
    }
    izbWalk(sv, t);
}

// The texels [x0, x1) of row y within [lo.x, hi.x) that the projected triangle can touch: its
// extent within the row's band (its vertices there and its edges' crossings of the band's
// lines), grown by a texel and the dilation. Texels outside would fail the exact texel test,
// so skipping them changes nothing; a thin triangle's box is mostly such texels.
uvec2 rowSpan(uint y, uint loX, uint hiX) {
    if (!izbHasProjection) return uvec2(loX, hiX);
    float m = 1.0 / 256.0 + pc.misc.z;
    float y0 = float(y) - m, y1 = float(y) + 1.0 + m;
    float xMin = 1e30, xMax = -1e30;
    for (int i = 0; i < 3; ++i) {
        vec2 a = izbProjected[i], b = izbProjected[(i + 1) % 3];
        if (a.y >= y0 && a.y <= y1) {
            xMin = min(xMin, a.x);
            xMax = max(xMax, a.x);
        }
        if (a.y != b.y) {
            float slope = (b.x - a.x) / (b.y - a.y);
            for (int k = 0; k < 2; ++k) {
                float line = k == 0 ? y0 : y1;
                if ((line - a.y) * (line - b.y) <= 0.0) {
                    float x = a.x + (line - a.y) * slope;
                    xMin = min(xMin, x);
                    xMax = max(xMax, x);
                }
            }
        }
    }
    if (!(xMin <= xMax)) return uvec2(loX, loX);  // the triangle misses the band
    float first = floor(xMin - m) - 1.0, last = floor(xMax + m) + 2.0;
    uint x0 = uint(clamp(first, float(loX), float(hiX)));
    uint x1 = uint(clamp(last, float(loX), float(hiX)));
    return uvec2(x0, max(x0, x1));
}

// Every texel of the box [lo, hi) the triangle can touch, by one invocation.
void walkBox(ShadowVolume sv, DepthPlane z, uvec2 lo, uvec2 hi) {
    for (uint y = lo.y; y < hi.y; ++y) {
        uvec2 span = rowSpan(y, lo.x, hi.x);
        for (uint x = span.x; x < span.y; ++x) walkTexel(sv, z, uvec2(x, y));
    }
}

// The texels walkBox would test in [lo, hi) (its rows' spans), counted until more than
// kLaneTexels.
uint spanTexels(uvec2 lo, uvec2 hi) {
    uint n = 0u;
    for (uint y = lo.y; y < hi.y && n <= kLaneTexels; ++y) {
        uvec2 span = rowSpan(y, lo.x, hi.x);
        n += span.y - span.x;
    }
    return n;
}

// Can the triangle touch texels [a, b)? (Its projection against the rectangle.)
bool touchesTexels(uvec2 a, uvec2 b) {
    return !izbHasProjection || izbTouchesRect(izbProjected, vec2(a), vec2(b));
}

// Can the triangle reach a sample in texels [lo, hi) whose farthest sample depth is `far`
// (float bits)? Its least depth at those texel centres (the plane's minimum over the
// rectangle of centres, lowered by 1e-5 so rounding never makes it exceed a texel's own test)
// against the farthest depth. Without culling every tile is walked.
bool reaches(DepthPlane z, uvec2 lo, uvec2 hi, uint far) {
    if (!culling()) return true;
    float d = z.nearest;
    if (z.usePlane) {
        vec2 centre = (vec2(lo) + vec2(hi)) * 0.5;
        vec2 halfSpan = (vec2(hi - lo) - 1.0) * 0.5;
        d = dot(z.coefficients, vec3(centre, 1.0)) - abs(z.coefficients.x) * halfSpan.x -
            abs(z.coefficients.y) * halfSpan.y - z.margin;
    }
    return clamp(d, 0.0, 1.0) - 1e-5 < uintBitsToFloat(far);
}

uint tilesPerRow(uint side) { return (pc.size.x + side - 1u) / side; }

// Coarse tile c's texels within the box [lo, hi).
void coarseRect(uint c, uvec2 lo, uvec2 hi, out uvec2 a, out uvec2 b) {
    uint row = tilesPerRow(kCoarse);
    uvec2 origin = uvec2(c % row, c / row) * kCoarse;
    a = max(origin, lo);
    b = min(origin + kCoarse, hi);
}

// Phase 0: each coarse tile of the box the triangle can touch and reach, queued for phase 1
// when it has more than kLaneTexels texels to test and the queue has room, else walked here
// (walking a texel twice changes no bit; a spilled tile is counted).
void walkOrQueue(uint tri, uint layer, ShadowVolume sv, DepthPlane z, uvec2 lo, uvec2 hi) {
    uint row = tilesPerRow(kCoarse);
    uint base = layer * row * row;
    uvec2 first = lo / kCoarse, last = (hi - 1u) / kCoarse;
    for (uint cy = first.y; cy <= last.y; ++cy) {
        for (uint cx = first.x; cx <= last.x; ++cx) {
            uint c = cy * row + cx;
            uvec2 a, b;
            coarseRect(c, lo, hi, a, b);
            if (!touchesTexels(a, b) || !reaches(z, a, b, coarseMax[base + c])) continue;
            uvec2 size = b - a;
            if (size.x * size.y > kLaneTexels && spanTexels(a, b) > kLaneTexels) {
                uint slot = atomicAdd(queue.count, 1u);
                if (slot < table.info.z) {
                    queue.items[slot] = uvec2(tri, layer << 24u | c);
                    continue;
                }
                atomicAdd(queue.overflows, 1u);
            }
            // One call site: lavapipe pays per invocation for every inlined copy of the walk.
            walkBox(sv, z, a, b);
        }
    }
}

// Phase 1: coarse tile c of the box, a fine tile at a time, its texels strided over the
// subgroup's lanes.
void walkCoarse(uint c, ShadowVolume sv, DepthPlane z, uvec2 lo, uvec2 hi) {
    uvec2 a, b;
    coarseRect(c, lo, hi, a, b);
    uint fineRow = tilesPerRow(kFine);
    uint base = izbLayer * fineRow * fineRow;
    for (uint fy = a.y / kFine; fy * kFine < b.y; ++fy) {
        for (uint fx = a.x / kFine; fx * kFine < b.x; ++fx) {
            uvec2 origin = uvec2(fx, fy) * kFine;
            uvec2 fa = max(origin, a), fb = min(origin + kFine, b);
            if (!reaches(z, fa, fb, fineMax[base + fy * fineRow + fx]) || !touchesTexels(fa, fb))
                continue;
            // A row per lane (8 lanes on lavapipe: the tile's 8 rows at once).
            for (uint y = fa.y + gl_SubgroupInvocationID; y < fb.y; y += gl_SubgroupSize) {
                uvec2 span = rowSpan(y, fa.x, fb.x);
                for (uint x = span.x; x < span.y; ++x) walkTexel(sv, z, uvec2(x, y));
            }
        }
    }
}

// The triangle's inputs, shadow volume, cover and (for touchesTexel) projection.
bool setUp(uint tri, uint layer, out ShadowVolume sv, out uvec2 lo, out uvec2 hi,
           out DepthPlane z) {
    loadTriangle(tri, layer);
    if (!makeShadowVolume(sv) || !cover(lo, hi, z)) return false;
    izbHasProjection = izbProjectTexels(izbProjected);
    return true;
}

void main() {
    ShadowVolume sv;
    uvec2 lo, hi;
    DepthPlane z;
#if IZB_PHASE == 1
    // A queued tile per subgroup (its set-up done once).
    uint items = min(queue.count, table.info.z);
    uint subgroups = gl_NumWorkGroups.x * gl_NumSubgroups;
    for (uint item = gl_WorkGroupID.x * gl_NumSubgroups + gl_SubgroupID; item < items;
         item += subgroups) {
        uvec2 q = queue.items[item];
        if (setUp(q.x, q.y >> 24u, sv, lo, hi, z)) walkCoarse(q.y & 0xffffffu, sv, z, lo, hi);
    }
#else
    uint tri = (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * 64u +
               gl_LocalInvocationIndex;
    uint layer = gl_WorkGroupID.z;
    if (tri >= table.info.y || layerActive[layer] == 0u) return;
    if (setUp(tri, layer, sv, lo, hi, z)) walkOrQueue(tri, layer, sv, z, lo, hi);
#endif
}
