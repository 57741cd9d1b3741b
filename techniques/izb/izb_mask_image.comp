#version 450
#extension GL_GOOGLE_include_directive : require
// 32 spp masks as two debug images of exact small integers (bits 0-15 and 16-31), so a float
// image carries every bit to the tests and reports.
#include "izb_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, set = 0, binding = 0) readonly buffer Masks { uint masks[]; };
layout(set = 0, binding = 1, r32f) uniform writeonly image2D maskLow;
layout(set = 0, binding = 2, r32f) uniform writeonly image2D maskHigh;

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.y || px.y >= pc.size.z) return;
    uint word = masks[2u * (px.y * pc.size.y + px.x)];  // {mask, crease levels} per pixel
    imageStore(maskLow, ivec2(px), vec4(float(word & 0xffffu)));
    imageStore(maskHigh, ivec2(px), vec4(float(word >> 16)));
}
