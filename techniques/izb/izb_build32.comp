#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
// Build at 32 spp (linked layout): the pixel's 32 footprint samples; those that face the light
// (and lie in a spot cone) are projected to the light grid at their shadow-ray origins, and
// the pixel joins the list of each distinct texel they fall in (or, for a footprint spread over
// more than 32 texels of bounding box, every texel of the box), with nodes {pixel, next} from
// a pool (one global atomic per subgroup allocates the subgroup's nodes). Inserting at the
// samples' own texels is exact: a triangle that covers a sample's origin touches that texel.
// Samples shadowed by the facing rule start set in the mask. A full pool is counted
// (counters.overflows), never silent.
#include "izb_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 4) buffer Nodes { uvec2 nodes[]; };  // pixel, next
layout(std430, set = 0, binding = 5) buffer MaxDepth { uint maxDepth[]; };
layout(std430, set = 0, binding = 6) buffer Masks { uint masks[]; };
layout(std430, set = 0, binding = 7) buffer Counters { IzbCounters counters; };
#define IZB_ROUTE_BINDING 8
#define IZB_LAYERED ((IZB_VARIANT >> 1) & 1)
#include "izb_layers.glsl"

#include "izb_footprint.glsl"

// One pipeline per insertion mode (IZB_APPROX 0 or 1, defined by CMake): the exact build then
// carries no approximate-insertion code (lavapipe's cost grows with shader size).
// IZB_VARIANT (CMake) = approx + 2 * layered: one grid or layers (izb_layers.glsl).
#ifndef IZB_VARIANT
#error "compile with -DIZB_VARIANT=0..3"
#endif
#define IZB_APPROX (IZB_VARIANT & 1)

// sampling.h's creaseLevel against the neighbour at px + d (reference_tracer.cpp's twin). The
// neighbour's normal is fetched only when its sample is off p's plane (most pixels: none).
int creaseToward(uvec2 px, ivec2 d, vec3 p, vec3 ng, vec3 halfAxis) {
    ivec2 n = ivec2(px) + d;
    bool inside = all(greaterThanEqual(n, ivec2(0))) && all(lessThan(n, ivec2(pc.size.yz)));
    vec4 q = inside ? texelFetch(gPosition, n, 0) : vec4(0.0);
    if (!(inside && q.w > 0.0) || neighbourOnPlane(p, ng, halfAxis, q.xyz)) return kCreaseSteps;
    return creaseLevel(p, ng, halfAxis, true, q.xyz, texelFetch(gGeoNormal, n, 0).xyz);
}


void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    uint width = pc.size.y, height = pc.size.z, grid = pc.size.x;
    // Every loop over the 32 samples is unrolled: with a variable index, sampling.h's sample
    // table and per-sample arrays become per-lane gathers on lavapipe (36x slower traversal).
    ivec2 texelOf[32];
    bool inserted[32];
    float farthest = 0.0;  // one farthest depth for all the pixel's texels: conservative
    ivec2 lo = ivec2(1 << 30), hi = ivec2(-1);
    uint idx = px.y * width + px.x;
    bool any = false;
    vec4 p = px.x < width && px.y < height ? texelFetch(gPosition, ivec2(px), 0) : vec4(0.0);
    if (px.x < width && px.y < height) izbUseLayer(izbRoutePixel(ivec2(px)));
    if (px.x < width && px.y < height) {
        uint mask = 0u;
        uint crease = 0u;  // never read for empty pixels: they have no nodes
        if (p.w > 0.0) {
            vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
            IzbFootprint f = izbFullFootprint(px, p.xyz, ng);
            ivec4 levels = ivec4(creaseToward(px, ivec2(-1, 0), p.xyz, ng, -0.5 * f.axisU),
                                 creaseToward(px, ivec2(1, 0), p.xyz, ng, 0.5 * f.axisU),
                                 creaseToward(px, ivec2(0, -1), p.xyz, ng, -0.5 * f.axisV),
                                 creaseToward(px, ivec2(0, 1), p.xyz, ng, 0.5 * f.axisV));
            crease = izbPackCrease(levels);
            f = izbClippedFootprint(f, p.xyz, crease);
            bool isSpot = xform.light.w > 0.5;
            // The clip position is affine in the sample's footprint coordinates: three
            // transformed vectors per pixel, two multiply-adds per sample.
            vec4 cBase = xform.viewProj * vec4(f.origin + ng * f.epsilon, 1.0);
            vec4 cU = xform.viewProj * vec4(f.axisU, 0.0), cV = xform.viewProj * vec4(f.axisV, 0.0);
            // Directional light: one facing test for the whole pixel (same normal, same light).
            bool pixelLit = mayBeLit(ng, toLightFrom(xform, p.xyz), false, vec3(0.0), 0.0);
            bool nlCull = (pc.size.w & IZB_FLAG_NL_CULL) != 0u;
            // The paper's approximate insertion (directional lights): 1-8 points along the
            // footprint's longer light-space axis; with the traversal's raster dilated by one
            // texel, a triangle over any sample reaches one of their texels. Valid when every
            // sample lies within one texel (per axis) of a point; else exact insertion.
            uint points = 0u;
            vec2 center = vec2(0.0), longAxis = vec2(0.0);
#if IZB_APPROX
            if (!isSpot) {
                vec4 cc = cBase + 0.5 * cU + 0.5 * cV;
                center = (cc.xy * 0.5 + 0.5) * float(grid);
                vec2 tu = cU.xy * 0.5 * float(grid), tv = cV.xy * 0.5 * float(grid);
                bool uLonger = dot(tu, tu) >= dot(tv, tv);
                longAxis = uLonger ? tu : tv;
                vec2 shortAxis = uLonger ? tv : tu;
                float reach = 0.5 * max(abs(shortAxis.x), abs(shortAxis.y));
                float along = 0.5 * max(abs(longAxis.x), abs(longAxis.y));
                for (uint m = 1u; m <= 8u && points == 0u; ++m)
                    if (along / float(m) + reach < 1.0) points = m;
                if (points == 0u) {
                    atomicAdd(counters.approxFallbacks, 1u);
                    if ((pc.size.w & IZB_FLAG_WORK) != 0u) atomicAdd(counters.buildAtomics, 1u);
                }
            }
            if (points > 0u) {
                if (!pixelLit) mask = IZB_FULL_MASK;
                bool insert = pixelLit || !nlCull;
                // Farthest depth over the footprint: at one of its corners (affine).
                float zc = cBase.z + max(cU.z, 0.0) + max(cV.z, 0.0);
                farthest = clamp(zc, 1e-7, 1.0);
                [[unroll]] for (int k = 0; k < 32; ++k) {
                    inserted[k] = false;
                    texelOf[k] = ivec2(0);
                    if (k >= 8 || uint(k) >= points || !insert) continue;
                    vec2 q = center + ((float(k) + 0.5) / float(points) - 0.5) * longAxis;
                    ivec2 t = clamp(ivec2(floor(q)), ivec2(0), ivec2(grid - 1u));
                    texelOf[k] = t;
                    inserted[k] = true;
                    lo = min(lo, t);
                    hi = max(hi, t);
                    any = true;
                }
            } else {
#endif
                [[unroll]] for (int k = 0; k < 32; ++k) {
                    inserted[k] = false;
                    texelOf[k] = ivec2(0);
                    vec2 uv = samplePoint(k);
                    bool lit = pixelLit;
                    bool outsideCone = false;
                    if (isSpot) {
                        vec3 toLight = toLightFrom(xform, izbSamplePosition(f, k));
                        lit = mayBeLit(ng, toLight, true, xform.spot.xyz, xform.spot.w);
                        outsideCone = !insideSpotCone(toLight, xform.spot.xyz, xform.spot.w);
                    }
                    if (!lit) mask |= 1u << uint(k);
                    if (outsideCone || (!lit && nlCull)) continue;
                    vec4 c = cBase + uv.x * cU + uv.y * cV;
                    if (c.w <= 0.0) continue;  // behind a spot light
                    vec3 ndc = c.xyz / c.w;
                    ivec2 t = clamp(ivec2(floor((ndc.xy * 0.5 + 0.5) * float(grid))), ivec2(0),
                                    ivec2(grid - 1u));
                    texelOf[k] = t;
                    inserted[k] = true;
                    lo = min(lo, t);
                    hi = max(hi, t);
                    farthest = max(farthest, clamp(ndc.z, 1e-7, 1.0));
                    any = true;
                }
#if IZB_APPROX
            }
#endif
        }
        masks[2u * idx] = mask;
        masks[2u * idx + 1u] = crease;
    }
    // The distinct texels as bits of a window over their bounding box. A pixel whose samples
    // spread over more than 32 texels of box (seen at grazing light) joins every texel of
    // its box instead: a superset, so still exact, only more nodes.
    ivec2 size = hi - lo + 1;
    bool windowed = any && size.x * size.y <= 32;
    uint window = 0u;
    if (windowed) {
        [[unroll]] for (int k = 0; k < 32; ++k) {
            if (!inserted[k]) continue;
            ivec2 r = texelOf[k] - lo;
            window |= 1u << uint(r.y * size.x + r.x);
        }
    }
    uint count = !any ? 0u : windowed ? uint(bitCount(window)) : uint(size.x * size.y);
    // Allocate the subgroup's nodes with one global atomic: a subgroup scan, not a workgroup's
    // shared counter behind three barriers (every invocation of the subgroup is here).
    uint local = subgroupExclusiveAdd(count);
    uint total = subgroupAdd(count);
    bool work = (pc.size.w & IZB_FLAG_WORK) != 0u;
    uint base = 0u;
    if (subgroupElect() && total > 0u) {
        base = atomicAdd(counters.samplesInserted, total);
        if (work) atomicAdd(counters.buildAtomics, 1u);
    }
    base = subgroupBroadcastFirst(base);
    if (count == 0u) return;
    uint first = base + local;
    uint pool = uint(nodes.length());  // sized by the host (izb_lists.h, poolNodes)
    if (first + count > pool) {
        atomicAdd(counters.overflows, 1u);
        if (work) atomicAdd(counters.buildAtomics, 1u);
        return;
    }
    // Per node: the farthest-depth max and the head exchange.
    if (work) atomicAdd(counters.buildAtomics, 2u * count);
    uint depthBits = floatBitsToUint(farthest);
    for (uint j = 0u; j < count; ++j) {
        ivec2 t;
        if (windowed) {
            int bit = findLSB(window);
            window &= window - 1u;
            t = lo + ivec2(bit % size.x, bit / size.x);
        } else {
            t = lo + ivec2(int(j) % size.x, int(j) / size.x);
        }
        uint texel = izbTexelBase() + uint(t.y) * grid + uint(t.x);
        atomicMax(maxDepth[texel], depthBits);
        uint node = first + j;
        nodes[node] = uvec2(idx, atomicExchange(head[texel], node + 1u));
    }
}
