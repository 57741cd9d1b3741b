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

#include "techniques/izb/izb_interface.h"  // flags, push constants, counters (C++ too)

#define IZB_FULL_MASK 0xffffffffu

struct IzbCounters {
    IZB_COUNTERS_MEMBERS
};

layout(push_constant) uniform IzbPush {
    IZB_PUSH_MEMBERS
} pc;

// The shadow-ray origin the reference traces from (sampling.h), with izb.epsilon.
vec3 izbRayOrigin(vec3 position, vec3 geoNormal) {
    return shadowRayOrigin(position, geoNormal,
                           selfShadowEpsilonWith(position, pc.misc.x, pc.misc.y));
}
