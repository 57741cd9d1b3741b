#version 450
#extension GL_GOOGLE_include_directive : require
// Build at 32 spp (linked layout): the pixel's 32 footprint samples; those that face the light
// (and lie in a spot cone) are projected to the light grid at their shadow-ray origins, and
// the pixel joins the list of each distinct texel they fall in, with nodes {pixel, next} from
// a pool (one global atomic per workgroup allocates the group's nodes). Inserting at the
// samples' own texels is exact: a triangle that covers a sample's origin touches that texel.
// Samples shadowed by the facing rule start set in the mask. A full pool is counted
// (counters.overflows), never silent.
#include "izb_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 0) readonly buffer Xform { LightXform xform; };
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 4) buffer Nodes { uvec2 nodes[]; };  // pixel, next
layout(std430, set = 0, binding = 5) buffer MaxDepth { uint maxDepth[]; };
layout(std430, set = 0, binding = 6) buffer Masks { uint masks[]; };
layout(std430, set = 0, binding = 7) buffer Counters { IzbCounters counters; };

#include "izb_footprint.glsl"

shared uint sNodes;
shared uint sBase;

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    uint width = pc.size.y, height = pc.size.z, grid = pc.size.x;
    uint texels[32];
    float depths[32];
    uint count = 0u;
    uint idx = px.y * width + px.x;
    if (px.x < width && px.y < height) {
        vec4 p = texelFetch(gPosition, ivec2(px), 0);
        uint mask = 0u;
        if (p.w > 0.0) {
            vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
            IzbFootprint f = izbFootprint(px, p.xyz, ng);
            bool isSpot = xform.light.w > 0.5;
            for (int k = 0; k < 32; ++k) {
                vec3 q = izbSamplePosition(f, k);
                vec3 toLight = toLightFrom(xform, q);
                bool lit = mayBeLit(ng, toLight, isSpot, xform.spot.xyz, xform.spot.w);
                if (!lit) mask |= 1u << uint(k);
                bool outsideCone = isSpot && !insideSpotCone(toLight, xform.spot.xyz, xform.spot.w);
                if (outsideCone || (!lit && (pc.size.w & IZB_FLAG_NL_CULL) != 0u)) continue;
                vec4 c = xform.viewProj * vec4(shadowRayOrigin(q, ng, f.epsilon), 1.0);
                if (c.w <= 0.0) continue;  // behind a spot light
                vec3 ndc = c.xyz / c.w;
                ivec2 t = clamp(ivec2(floor((ndc.xy * 0.5 + 0.5) * float(grid))), ivec2(0),
                                ivec2(grid - 1u));
                uint texel = uint(t.y) * grid + uint(t.x);
                float depth = clamp(ndc.z, 1e-7, 1.0);
                bool found = false;
                for (uint j = 0u; j < count; ++j) {
                    if (texels[j] == texel) {
                        depths[j] = max(depths[j], depth);
                        found = true;
                    }
                }
                if (!found) {
                    texels[count] = texel;
                    depths[count] = depth;
                    ++count;
                }
            }
        }
        masks[idx] = mask;
    }
    // Allocate the group's nodes with one global atomic.
    if (gl_LocalInvocationIndex == 0u) sNodes = 0u;
    barrier();
    uint local = count > 0u ? atomicAdd(sNodes, count) : 0u;
    barrier();
    if (gl_LocalInvocationIndex == 0u && sNodes > 0u)
        sBase = atomicAdd(counters.samplesInserted, sNodes);
    barrier();
    if (count == 0u) return;
    uint first = sBase + local;
    uint pool = width * height * IZB_POOL_PER_PIXEL;
    if (first + count > pool) {
        atomicAdd(counters.overflows, 1u);
        return;
    }
    for (uint j = 0u; j < count; ++j) {
        atomicMax(maxDepth[texels[j]], floatBitsToUint(depths[j]));
        uint node = first + j;
        nodes[node] = uvec2(idx, atomicExchange(head[texels[j]], node + 1u));
    }
}
