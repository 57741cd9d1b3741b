#version 450
#extension GL_GOOGLE_include_directive : require
// One axis of the separable box blur of the moments (EVSM's or MSM's): each texel averages the
// 2 r + 1 texels along the axis (clamped at the borders), so a blur of the moments is a filter
// of the shadow (what makes the map filterable). Variants as moments.comp (the format, arrays).
layout(local_size_x = 8, local_size_y = 8) in;
#if SM_MOMENTS_ARRAY
layout(set = 0, binding = 0) uniform sampler2DArray src;
#define SM_MOMENTS_TARGET image2DArray
#define SM_MOMENTS_AT(t) ivec3(t, gl_GlobalInvocationID.z)
#else
layout(set = 0, binding = 0) uniform sampler2D src;
#define SM_MOMENTS_TARGET image2D
#define SM_MOMENTS_AT(t) (t)
#endif
#if SM_MOMENTS == 1
layout(set = 0, binding = 1, rgba16) uniform writeonly SM_MOMENTS_TARGET dst;
#else
layout(set = 0, binding = 1, rgba32f) uniform writeonly SM_MOMENTS_TARGET dst;
#endif

#include "techniques/shadowmap/map_interface.h"
layout(push_constant) uniform Push {
    SM_MOMENTS_PUSH_MEMBERS
} pc;

void main() {
    ivec2 t = ivec2(gl_GlobalInvocationID.xy);
    int res = int(pc.size.x), r = int(pc.size.y);
    if (t.x >= res || t.y >= res) return;
    ivec2 axis = pc.size.z == 0u ? ivec2(1, 0) : ivec2(0, 1);
    vec4 sum = vec4(0.0);
    for (int k = -r; k <= r; ++k)
        sum += texelFetch(src, SM_MOMENTS_AT(clamp(t + k * axis, ivec2(0), ivec2(res - 1))), 0);
    imageStore(dst, SM_MOMENTS_AT(t), sum / float(2 * r + 1));
}
