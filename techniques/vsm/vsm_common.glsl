// What every VSM shader shares (GLSL only): the push constants, the levels, and the rules that
// must agree between the passes that mark pages and the pass that reads them: which level a
// sample uses, where it lands, and which slot holds a page. The includer declares the Levels
// buffer binding (VSM_LEVELS_BINDING) before including.
#include "techniques/vsm/vsm_interface.h"

layout(push_constant) uniform VsmPushBlock {
    VSM_PUSH_MEMBERS
} pc;

struct VsmLevel {
    VSM_LEVEL_MEMBERS
};
layout(std430, set = 0, binding = VSM_LEVELS_BINDING) readonly buffer Levels {
    VsmLevel levels[];
};

uint vsmPagesPerSide() { return pc.pages.x; }
uint vsmLevelCount() { return pc.pages.y; }

// Slot of absolute page `abs` of level k (toroidal within the level's P x P slots).
uint vsmSlot(uint k, ivec2 abs) {
    int p = int(pc.pages.x);
    ivec2 m = ((abs % p) + p) % p;
    return k * pc.pages.x * pc.pages.x + uint(m.y) * pc.pages.x + uint(m.x);
}

// The absolute page a slot stands for in the current window of its level.
ivec2 vsmSlotPage(uint slot) {
    uint p = pc.pages.x;
    uint k = slot / (p * p);
    uint r = slot - k * p * p;
    ivec2 m = ivec2(r % p, r / p);
    ivec2 w = levels[k].window.xy;
    ivec2 wm = ((w % int(p)) + int(p)) % int(p);
    return w + ((m - wm) % int(p) + int(p)) % int(p);
}

// The world size of one texel of level k at q (directional: the level's; spot: level 0's at
// q's depth, times 2^k, since level k is level 0's map at 1 / 2^k of the resolution).
float vsmWorldTexel(uint k, vec3 q) {
    if (levels[k].texel.x > 0.0) return levels[k].texel.x;
    mat4 m = levels[0].viewProj;
    vec4 c = m * vec4(q, 1.0);
    vec3 row = vec3(m[0][0], m[1][0], m[2][0]);
    return 2.0 * abs(c.w) / (float(pc.size.z) * max(length(row), 1e-30)) * exp2(float(k));
}

// The finest level whose texels at p are at least the pixel's footprint over vsm.density
// (viewDepth times pc.params.z) times `tilt` (vsmTilt; 1 where no normal is at hand), taken
// `step` half levels coarser (the pool fit, VSM_FIT_STEPS): each level's texel is twice the
// last's.
uint vsmLevelFor(float viewDepth, vec3 p, float tilt, uint step) {
    float footprint = viewDepth * pc.params.z * tilt;
    float k = ceil(log2(max(footprint / vsmWorldTexel(0u, p), 1e-30)) + 0.5 * float(step));
    return uint(clamp(k, 0.0, float(vsmLevelCount() - 1u)));
}

// How much finer than the pixel's footprint a receiver's texels must be: a surface tilted away
// from the light (|n.l| small) shrinks the footprint's light-space projection; one tilted
// away from the camera stretches it. Bounded to two levels finer.
float vsmTilt(vec3 n, vec3 toLight, vec3 p) {
    float nl = abs(dot(n, toLight)), nv = abs(dot(n, normalize(p)));
    return clamp(nl / max(nv, 1e-3), 0.25, 1.0);
}

// Where camera-relative q lands in level k: window texel coordinates and light depth.
vec3 vsmLevelTexel(uint k, vec3 q) {
    vec4 c = levels[k].viewProj * vec4(q, 1.0);
    vec3 ndc = c.xyz / c.w;
    return vec3((ndc.xy * 0.5 + 0.5) * float(pc.size.z), ndc.z);
}


// The receiver's lookup point: moved along its normal by the normal offset (in texels of the
// level, times the taps' reach), as shadowmap_apply.comp does.
vec3 vsmLookupPoint(uint k, vec3 p, vec3 ng) {
    return p + ng * (pc.params.x * vsmWorldTexel(k, p));
}

// The window pages [lo, hi] (inclusive) the taps around texel coordinates t reach.
void vsmTapPages(vec2 t, out ivec2 lo, out ivec2 hi) {
    float r = pc.params.w + 1.0;
    lo = ivec2(floor((t - r) / float(pc.size.w)));
    hi = ivec2(floor((t + r) / float(pc.size.w)));
    int last = int(pc.pages.x) - 1;
    lo = clamp(lo, ivec2(0), ivec2(last));
    hi = clamp(hi, ivec2(0), ivec2(last));
}

// Does t (window texel coordinates) lie inside level k's window?
bool vsmInsideWindow(vec2 t) {
    return all(greaterThanEqual(t, vec2(0.0))) && all(lessThan(t, vec2(float(pc.size.z))));
}
