#version 450
#extension GL_GOOGLE_include_directive : require
// Build, layout `compact`, step 3 of 3 (after the prefix sum of the counts): each sample is
// written at offset[texel] + rank with its shadow-ray origin inline, so a traversal walks a
// texel's samples contiguously and never touches the G-buffer.
#include "izb_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 3) readonly buffer Offsets { uint offset[]; };
layout(std430, set = 0, binding = 4) readonly buffer Slots { uvec2 slot[]; };  // texel, rank
layout(std430, set = 0, binding = 5) writeonly buffer Nodes { IzbNode nodes[]; };

#define IZB_LAYERED 0  // one grid: the compact layout has no layers
#include "izb_layers.glsl"

void main() {
    izbUseLayer(0u);
    uvec2 px = gl_GlobalInvocationID.xy;
    uint width = pc.size.y, height = pc.size.z;
    if (px.x >= width || px.y >= height) return;
    uint idx = px.y * width + px.x;
    uvec2 sl = slot[idx];
    if (sl.x == IZB_NOT_INSERTED) return;
    vec3 p = texelFetch(gPosition, ivec2(px), 0).xyz;
    vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
    nodes[offset[sl.x] + sl.y] = IzbNode(izbRayOrigin(p, ng), idx);
}
