#version 450
// Test kernel: data[i] = i * 3 + bias.
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) buffer Data { uint data[]; };
layout(push_constant) uniform Push { uint count; uint bias; } pc;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < pc.count) data[i] = i * 3u + pc.bias;
}
