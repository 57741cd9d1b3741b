#version 450
#extension GL_GOOGLE_include_directive : require
// Texel density, pass 1 (mode 0): every visible sample adds one to the texel of the map it falls
// in; pass 2 (mode 1): each pixel reads its texel's count. Eye samples per shadow texel: the
// shadow-map twin of an IZB list length (izb's pixel_list_length). Compiled twice:
// DENSITY_CASCADES=1 reads a render::CascadeSet (a map per cascade, chosen by view depth as the
// partition chooses), 0 a single render::LightXform (one map).
#if DENSITY_CASCADES
#include "framework/render/cascade_set.glsl"
#else
#include "framework/render/light_xform.glsl"
#endif

layout(local_size_x = 8, local_size_y = 8) in;
#if DENSITY_CASCADES
layout(std430, set = 0, binding = 0) readonly buffer Set { CascadeSet set; };
#else
layout(std430, set = 0, binding = 0) readonly buffer Xform { LightXform xform; };
#endif
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(std430, set = 0, binding = 2) buffer Counts { uint counts[]; };  // maps x res^2
layout(set = 0, binding = 3, r32f) uniform writeonly image2D density;

layout(push_constant) uniform Push {
    uvec4 size;  // width, height, map resolution, mode
} pc;

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.x || px.y >= pc.size.y) return;
    vec4 p = texelFetch(gPosition, ivec2(px), 0);
    uint res = pc.size.z;
    float value = 0.0;
    if (p.w > 0.0) {
#if DENSITY_CASCADES
        int c = cascadeOf(set, p.w);  // the G-buffer's view depth, as the partition
        vec4 h = set.xforms[c].viewProj * vec4(p.xyz, 1.0);
#else
        int c = 0;
        vec4 h = xform.viewProj * vec4(p.xyz, 1.0);
#endif
        ivec2 t = clamp(ivec2(floor((h.xy / h.w * 0.5 + 0.5) * float(res))), ivec2(0),
                        ivec2(int(res) - 1));
        uint i = uint(c) * res * res + uint(t.y) * res + uint(t.x);
        if (pc.size.w == 0u) atomicAdd(counts[i], 1u);
        else value = float(counts[i]);
    }
    if (pc.size.w == 1u) imageStore(density, ivec2(px), vec4(value));
}
