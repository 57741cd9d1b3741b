// The cascades of one frame as every cascades pass reads them (CascadeSet in cascade_set.h):
// the host writes the split depths and the light transforms it fits (stable, tight) and resets
// the per-cascade sample statistics; GPU passes compute SDSM splits, count each partition's
// samples and their light-view bounds, and fit transforms to them (fit = samples).
#ifndef SHADOWLAB_CASCADE_SET_GLSL
#define SHADOWLAB_CASCADE_SET_GLSL
#include "framework/render/light_xform.glsl"

#define CASCADE_MAX 8
#define CASCADE_FIT_HOST 0u
#define CASCADE_FIT_SAMPLES 1u

struct CascadeSet {
    LightXform xforms[CASCADE_MAX];  // first: the depth pass and the culling read them as an array
    vec4 splits[3];       // view depths d0 .. dN (N + 1 <= 9): cascade k covers [dk, dk+1]
    uvec4 info;           // x: cascade count N, y: fit (CASCADE_FIT_*), z: SDSM (0 / 1), w: map resolution
    vec4 params;          // x: PSSM lambda, y: blend band (fraction of a cascade), z: margin texels
    vec4 forward;         // xyz: camera forward; w: 0 (passes take view depth from the G-buffer's w)
    mat4 lightView;       // camera-relative world -> light view (one rotation for all cascades)
    vec4 sceneDepth;      // x, y: the scene's light-view z range (fits keep every caster)
    uint samples[CASCADE_MAX];            // GPU: samples per partition
    uint boundsMin[3 * CASCADE_MAX];      // GPU: light-view bounds per partition, ordered bits
    uint boundsMax[3 * CASCADE_MAX];
};

float cascadeSplit(CascadeSet s, int i) {
    return s.splits[i >> 2][i & 3];
}

// The cascade holding view depth d (the last one beyond it).
int cascadeOf(CascadeSet s, float d) {
    int n = int(s.info.x);
    int c = 0;
    for (int k = 1; k < n; ++k)
        if (d > cascadeSplit(s, k)) c = k;
    return c;
}

// How far into cascade c's blend band depth d lies: 0 before the band, rising to 1 at the
// cascade's far end; always 0 in the last cascade. A sample in the band is filtered in cascade
// c + 1 too, so it counts as one of c + 1's samples (its activity and its fit).
float blendWeight(CascadeSet s, int c, float d) {
    if (c + 1 >= int(s.info.x)) return 0.0;
    float d0 = cascadeSplit(s, c), d1 = cascadeSplit(s, c + 1);
    float band = s.params.y * (d1 - d0);
    if (!(band > 0.0) || d <= d1 - band) return 0.0;
    return clamp((d - (d1 - band)) / band, 0.0, 1.0);
}

uint orderedBits(float v) {
    uint u = floatBitsToUint(v);
    return (u & 0x80000000u) != 0u ? ~u : (u | 0x80000000u);
}

float fromOrderedBits(uint bits) {
    return uintBitsToFloat((bits & 0x80000000u) != 0u ? (bits & 0x7fffffffu) : ~bits);
}

#endif
