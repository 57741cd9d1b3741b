#version 450
#extension GL_GOOGLE_include_directive : require
// Build, layout `compact`, step 1 of 3: count the samples per light texel. Each sample keeps
// its texel and its rank within it (the atomic's return value), so the scatter after the prefix
// sum needs no second atomic and cannot classify a sample differently (a separately compiled
// shader may round differently near texel borders).
#include "izb_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) buffer Counts { uint count[]; };
layout(std430, set = 0, binding = 4) writeonly buffer Slots { uvec2 slot[]; };  // texel, rank
layout(std430, set = 0, binding = 5) buffer MaxDepth { uint maxDepth[]; };
layout(std430, set = 0, binding = 6) buffer Shadowed { uint shadowed[]; };
layout(std430, set = 0, binding = 7) buffer Counters { IzbCounters counters; };

#define IZB_LAYERED 0  // one grid: the compact layout has no layers
#include "izb_layers.glsl"
#include "izb_insert.glsl"
#include "izb_count_inserted.glsl"


void main() {
    izbUseLayer(0u);
    uvec2 px = gl_GlobalInvocationID.xy;
    uint width = pc.size.y, height = pc.size.z;
    bool inserted = false;
    if (px.x < width && px.y < height) {
        uint idx = px.y * width + px.x;
        IzbSample s = izbClassify(ivec2(px));
        shadowed[idx] = s.covered && !s.mayBeLit ? 1u : 0u;
        uvec2 slotValue = uvec2(IZB_NOT_INSERTED, 0u);
        if (s.inserted) {
            atomicMax(maxDepth[s.texel], floatBitsToUint(s.depth));
            slotValue = uvec2(s.texel, atomicAdd(count[s.texel], 1u));
            inserted = true;
        }
        slot[idx] = slotValue;
    }
    // The farthest-depth max and the count.
    countInserted(inserted ? 1u : 0u, inserted ? 2u : 0u);
}
