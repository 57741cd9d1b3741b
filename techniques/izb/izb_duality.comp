#version 450
#extension GL_GOOGLE_include_directive : require
// The duality view (izb.stats): per eye pixel, the length of the light-texel list its sample
// joined, 0 when it joined none. Long lists are where a shadow map of this grid aliases worst,
// and where the traversal spends its time. It walks the lists itself, before the traversal
// unlinks anything, once per layer (fit = cascades) with that layer's heads bound: every pixel
// belongs to exactly one layer (izbInLayer), so the dispatches never write one pixel twice.
#include "izb_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 0) readonly buffer Xform { LightXform xform; };
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) readonly buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 4) readonly buffer Nodes { uint next[]; };
layout(set = 0, binding = 5, r32f) uniform writeonly image2D pixelListLength;

#include "izb_insert.glsl"
#include "izb_list_length.glsl"

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.y || px.y >= pc.size.z) return;
    if (!izbInLayer(texelFetch(gPosition, ivec2(px), 0).w)) return;  // another layer's pass
    IzbSample s = izbClassify(ivec2(px));
    imageStore(pixelListLength, ivec2(px), vec4(s.inserted ? float(listLengthOf(s.texel)) : 0.0));
}
