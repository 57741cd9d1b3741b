#version 450
#extension GL_GOOGLE_include_directive : require
// The duality view (izb.stats): per eye pixel, the length of the light-texel list its sample
// joined, 0 when it joined none. Long lists are where a shadow map of this grid aliases worst,
// and where the traversal spends its time. It walks the lists itself, before the traversal
// unlinks anything, in the pixel's own layer (izbRoutePixel, as the build routed it).
#include "izb_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) readonly buffer Heads { uint head[]; };
layout(std430, set = 0, binding = 4) readonly buffer Nodes { uint next[]; };
layout(set = 0, binding = 5, r32f) uniform writeonly image2D pixelListLength;
#define IZB_ROUTE_BINDING 6
#include "izb_layers.glsl"

#include "izb_insert.glsl"
#include "izb_list_length.glsl"

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.y || px.y >= pc.size.z) return;
    izbUseLayer(izbRoutePixel(ivec2(px)));
    IzbSample s = izbClassify(ivec2(px));
    float length = s.inserted ? float(listLengthOf(izbTexelBase() + s.texel)) : 0.0;
    imageStore(pixelListLength, ivec2(px), vec4(length));
}
