#version 450
// A shader of every descriptor type the project uses, for spirv_reflect_test.cpp.
layout(local_size_x = 8) in;
layout(std430, set = 0, binding = 0) buffer Data { uint data[]; };
layout(set = 0, binding = 1) uniform sampler2D image;
layout(std140, set = 0, binding = 2) uniform Params { vec4 scale; } params;
layout(set = 0, binding = 4, r32f) uniform writeonly image2D target;
layout(push_constant) uniform Push { vec4 offset; uint count; } pc;

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    const float v = texelFetch(image, ivec2(i, 0), 0).r * params.scale.x + pc.offset.x;
    data[i] = uint(v);
    imageStore(target, ivec2(i, 0), vec4(v));
}
