// Shared by the IZB passes (GLSL only). The light transform lives in a small storage buffer so
// that fitting can write it on the GPU (fit = samples) or the host can upload it (fit = scene).
#include "framework/shadow/sampling.h"

// Lists hold node ids = pixel index + 1, so that 0 ends a list. Not ~0: llvmpipe runs a loop for
// every SIMD lane until all lanes exit (up to 65535 iterations), and masked-off lanes read 0
// from storage buffers; with 0 as the terminator they exit at once. (Measured: a 160x90 frame's
// traversal took 7 s with ~0 as the terminator, for lists at most 5 long.)
#define IZB_EMPTY 0u

#include "framework/render/light_xform.glsl"

// A node of the compact layout: the sample's shadow-ray origin inline (camera-relative world,
// what the plane tests use) and its pixel; the top bit marks a sample already shadowed
// (early-out: contiguous lists cannot be unlinked, so later fragments skip marked nodes).
struct IzbNode {
    vec3 origin;
    uint pixel;
};
#define IZB_NODE_SHADOWED 0x80000000u
#define IZB_NOT_INSERTED 0xffffffffu  // compact build: slot of a sample in no list

// Flags in IzbPush.flags
#define IZB_FLAG_NL_CULL 1u
#define IZB_FLAG_EARLY_OUT 2u
#define IZB_FLAG_EXPAND 4u        // geometry path: expand triangles in the geometry stage
#define IZB_FLAG_EXACT_TEXEL 8u   // discard fragments whose texel the triangle does not touch
#define IZB_FLAG_COUNT 16u        // heavy counters (izb.stats): node tests, fragments, unlinks
#define IZB_FLAG_COMPACT 32u      // list layout compact (else linked)
#define IZB_FLAG_SPP32 64u        // 32 samples per pixel: 32-bit masks
#define IZB_FLAG_LUT 128u         // 32 spp coverage from the paper's table (else every sample)
#define IZB_FLAG_APPROX 256u      // 32 spp: the paper's approximate insertion (1-8 points)
#define IZB_FLAG_WORK 512u        // izb.work: the builds count their atomics (buildAtomics)

// 32 spp: a pixel joins the list of every distinct light texel its samples' shadow-ray origins
// fall in (1 to 32); nodes {pixel, next} come from a pool of IZB_POOL_PER_PIXEL nodes per pixel
// on average (node id = pool index + 1). Measured: 1.0-1.5 nodes per covered pixel.
#define IZB_POOL_PER_PIXEL 4u
#define IZB_FULL_MASK 0xffffffffu

// Per-frame counters (cleared by izb.clear, read back every frame). samplesInserted (list nodes)
// and overflows are always counted (one atomic per build workgroup; overflows are rare); the
// others only with IZB_FLAG_COUNT.
struct IzbCounters {
    uint samplesInserted;
    uint fragments;      // traversal fragments that passed the early depth test
    uint texelRejects;   // ... and were discarded by the exact texel-overlap test
    uint nodeTests;      // samples tested against a triangle
    uint unlinked;       // samples unlinked (early-out) after being shadowed
    uint overflows;      // 32 spp: pixels left out because the node pool was full
    uint approxFallbacks;  // 32 spp approximate insertion: pixels inserted exactly instead
    uint buildAtomics;   // izb.work: global atomics of the builds (this counter's own too)
};

layout(push_constant) uniform IzbPush {
    vec4 sceneOffset;  // xyz: scene origin - camera position (vertices are local)
    uvec4 size;        // x: grid resolution, y: width, z: height, w: flags
    vec4 misc;         // x: scene radius (epsilon scale), y: relative self-shadow epsilon,
                       // z: extra dilation of the conservative raster, texels (0 or 1)
    mat4 invViewProj;  // camera: clip -> camera-relative world (32 spp pixel footprints)
    vec4 layer;        // z: the layer (per-layer passes: izb.stats), w: layer count (every pass)
} pc;

// The shadow-ray origin the reference traces from (sampling.h), with izb.epsilon.
vec3 izbRayOrigin(vec3 position, vec3 geoNormal) {
    return shadowRayOrigin(position, geoNormal,
                           selfShadowEpsilonWith(position, pc.misc.x, pc.misc.y));
}
