#version 450
#extension GL_GOOGLE_include_directive : require
// vsm.stats: the texel_density debug image, as the shadow maps' (texel_density.comp): mode 0
// adds every visible sample to the texel of its level's page it falls in (at its G-buffer
// position, as the maps count), mode 1 reads each pixel's count. Eye samples per VSM texel:
// the twin of an IZB list length, which the report's duality plot pairs with it.
#define VSM_LEVELS_BINDING 0
#include "techniques/vsm/vsm_common.glsl"
#include "framework/render/light_xform.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D gPosition;
layout(set = 0, binding = 2) uniform sampler2D gGeoNormal;
layout(std430, set = 0, binding = 4) readonly buffer Light { LightXform xform; };
layout(std430, set = 0, binding = 5) readonly buffer Table { uvec4 table[]; };
layout(std430, set = 0, binding = 6) readonly buffer State {
    VSM_STATE_MEMBERS
} state;
layout(std430, set = 0, binding = 18) buffer Counts { uint counts[]; };  // per atlas texel
layout(set = 0, binding = 19, r32f) uniform writeonly image2D density;

void main() {
    uvec2 px = gl_GlobalInvocationID.xy;
    if (px.x >= pc.size.x || px.y >= pc.size.y) return;
    bool count = pc.frame.z == 0u;
    vec4 p = texelFetch(gPosition, ivec2(px), 0);
    float value = 0.0;
    // The level the marking and the lookup choose (vsm_mark.comp, vsm_apply.comp).
    vec3 ng = normalize(texelFetch(gGeoNormal, ivec2(px), 0).xyz);
    uint first = p.w > 0.0 ? vsmLevelFor(p.w, p.xyz, vsmTilt(ng, toLightFrom(xform, p.xyz), p.xyz),
                                         state.fitStep)
                           : vsmLevelCount();
    for (uint k = first; k < vsmLevelCount(); ++k) {
        vec3 t = vsmLevelTexel(k, p.xyz);
        if (!vsmInsideWindow(t.xy)) continue;
        ivec2 texel = ivec2(floor(t.xy));
        int page = int(pc.size.w);
        ivec2 abs = levels[k].window.xy + texel / page;
        uvec4 e = table[vsmSlot(k, abs)];
        if (e.x == 0u || ivec2(e.yz) != abs) continue;  // not resident: a coarser level's
        uint phys = e.x - 1u;
        uvec2 a = uvec2(phys % pc.pages.w, phys / pc.pages.w) * uint(page) + uvec2(texel % page);
        uint i = a.y * pc.pages.w * uint(page) + a.x;
        if (count) atomicAdd(counts[i], 1u);
        else value = float(counts[i]);
        break;
    }
    if (!count) imageStore(density, ivec2(px), vec4(value));
}
