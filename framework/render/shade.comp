#version 450
#extension GL_GOOGLE_include_directive : require
// Simple lighting with a visibility image (1 = lit): hemisphere ambient + Lambert * visibility.
// The ambient is a sky and a ground colour blended by the shading normal's up component (world
// +Y), so shadowed regions keep their shape instead of one flat grey. Output is display-referred
// sRGB in an RGBA8 storage image.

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

// Linear radiance of the ambient's two hemispheres (per unit albedo): a blue sky above, a dim
// warm ground below; a normal facing straight up gets all sky, straight down all ground.
const vec3 kSkyAmbient = vec3(0.15, 0.18, 0.23);
const vec3 kGroundAmbient = vec3(0.06, 0.05, 0.04);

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
        vec3 ambient = mix(kGroundAmbient, kSkyAmbient, 0.5 + 0.5 * clamp(n.y, -1.0, 1.0));
        color = albedo * (ambient + pc.radiance.rgb * lambert * v * (1.0 / 3.14159265));
        color = color / (1.0 + color);  // Reinhard: keeps bright sun from clipping
    }
    imageStore(lit, px, vec4(srgb(color.r), srgb(color.g), srgb(color.b), 1.0));
}
