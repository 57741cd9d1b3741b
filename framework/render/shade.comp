#version 450
#extension GL_GOOGLE_include_directive : require
// Simple lighting with a visibility image (1 = lit): ambient + Lambert * visibility.
// Output is display-referred sRGB in an RGBA8 storage image.

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D gPosition;
layout(set = 0, binding = 1) uniform sampler2D gNormal;
layout(set = 0, binding = 2) uniform sampler2D gAlbedo;
layout(set = 0, binding = 3) uniform sampler2D visibility;
layout(set = 0, binding = 4, rgba8) uniform writeonly image2D lit;

#include "framework/render/render_interface.h"
layout(push_constant) uniform ShadePush {
    SHADE_PUSH_MEMBERS
} pc;

float srgb(float c) {
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

void main() {
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(uvec2(px), pc.size.xy))) return;
    vec4 pos = texelFetch(gPosition, px, 0);
    vec3 color;
    if (pos.w <= 0.0) {
        color = vec3(0.55, 0.65, 0.8);  // background: nothing was drawn here
    } else {
        vec3 n = texelFetch(gNormal, px, 0).xyz;
        vec3 albedo = texelFetch(gAlbedo, px, 0).rgb;
        float v = texelFetch(visibility, px, 0).r;
        vec3 toLight;
        float inCone = 1.0;
        if (pc.light.w < 0.5) {
            toLight = -normalize(pc.light.xyz);
        } else {
            toLight = normalize(pc.light.xyz - pos.xyz);
            inCone = dot(-toLight, normalize(pc.spotAxis.xyz)) >= pc.spotAxis.w ? 1.0 : 0.0;
        }
        float lambert = max(dot(n, toLight), 0.0) * inCone;
        color = albedo * (0.08 + pc.radiance.rgb * lambert * v * (1.0 / 3.14159265));
        color = color / (1.0 + color);  // Reinhard: keeps bright sun from clipping
    }
    imageStore(lit, px, vec4(srgb(color.r), srgb(color.g), srgb(color.b), 1.0));
}
