#version 450
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_basic : require
// The per-sample floor (`bench --floor`): every pixel's G-buffer position and geometric normal
// fetched once, which every per-sample pass of a technique (sample bounds, an IZB build, a
// shadow-map apply) pays at least. The covered pixels are counted (a subgroup sum, one atomic
// per subgroup) so that no fetch can be dropped by the compiler.

// 4 pixels of a row per invocation: the cheapest fetch order measured on lavapipe (fewer
// invocations for the same fetches; the sample-bounds pass reads 4x4 per invocation).
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D gPosition;
layout(set = 0, binding = 1) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 2) buffer Count { uint covered; uint facing; };

layout(push_constant) uniform Push { uvec4 size; } pc;

void main() {
    uvec2 q = gl_GlobalInvocationID.xy;
    uint n = 0u, up = 0u;
    for (uint i = 0u; i < 4u; ++i) {
        ivec2 px = ivec2(q.x * 4u + i, q.y);
        if (any(greaterThanEqual(uvec2(px), pc.size.xy))) break;
        vec4 p = texelFetch(gPosition, px, 0);
        vec3 g = texelFetch(gGeoNormal, px, 0).xyz;
        n += p.w > 0.0 ? 1u : 0u;
        up += dot(g, p.xyz) < 0.0 ? 1u : 0u;  // uses the normal, so its fetch stays
    }
    uint sumN = subgroupAdd(n), sumUp = subgroupAdd(up);
    if (subgroupElect()) {
        if (sumN > 0u) atomicAdd(covered, sumN);
        if (sumUp > 0u) atomicAdd(facing, sumUp);
    }
}
