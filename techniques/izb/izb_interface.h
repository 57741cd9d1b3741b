// The IZB's shader interface, one source for GLSL (#include "techniques/izb/izb_interface.h",
// through izb_common.glsl) and C++ (izb_types.h): the flags, the push constants, the frame's
// counters, the routing header and the list statistics, std430. Writing rules: sampling.h's
// (both languages must accept every line; an include guard, not #pragma once). A struct's
// members are a macro that both languages expand: GLSL needs them inside a block declaration,
// C++ inside a struct, and neither can include the other's.
#ifndef SHADOWLAB_IZB_INTERFACE_H
#define SHADOWLAB_IZB_INTERFACE_H

// Flags in IzbPush.size.w
#define IZB_FLAG_NL_CULL 1u
#define IZB_FLAG_EARLY_OUT 2u
#define IZB_FLAG_EXPAND 4u        // geometry path: expand triangles in the geometry stage
#define IZB_FLAG_EXACT_TEXEL 8u   // discard fragments whose texel the triangle does not touch
#define IZB_FLAG_COUNT 16u        // heavy counters (izb.stats, izb.work): node tests, fragments, unlinks
#define IZB_FLAG_COMPACT 32u      // list layout compact (else linked)
#define IZB_FLAG_SPP32 64u        // 32 samples per pixel: 32-bit masks
#define IZB_FLAG_LUT 128u         // 32 spp coverage from the paper's table (else every sample)
#define IZB_FLAG_APPROX 256u      // 32 spp: the paper's approximate insertion (1-8 points)
#define IZB_FLAG_WORK 512u        // izb.work: the builds count their atomics (buildAtomics)
#define IZB_FLAG_CULL 1024u       // compute traversal: test the farthest sample depths (izb.cull)

// 32 spp: a pixel joins the list of every distinct light texel its samples' shadow-ray origins
// fall in (1 to 32); nodes {pixel, next} come from a pool (node id = pool index + 1) whose size
// is the node buffer's length: the host sizes it (izb_lists.h's poolNodes).

// Routing modes (IzbRoute.info.x, izb_layers.glsl)
#define IZB_ROUTE_SINGLE 0u   // one grid
#define IZB_ROUTE_DEPTH 1u    // fit = cascades: by view depth against the split depths
#define IZB_ROUTE_HOTSPOT 2u  // hot-spot reprojection: layer 1 for samples in hot tiles

#define IZB_PUSH_MEMBERS                                                                         \
    vec4 sceneOffset; /* xyz: scene origin - camera position (vertices are local) */            \
    uvec4 size;       /* x: grid resolution, y: width, z: height, w: flags */                   \
    vec4 misc;        /* x: scene radius (epsilon scale), y: relative self-shadow epsilon, */   \
                      /* z: extra dilation of the conservative raster, texels (0 or 1) */       \
    mat4 invViewProj; /* camera: clip -> camera-relative world (32 spp pixel footprints) */     \
    vec4 layer;       /* z: the layer (per-layer passes: izb.stats), w: layer count (every pass) */

// Per-frame counters (cleared by izb.clear, read back every frame). samplesInserted (list nodes)
// and overflows are always counted (one atomic per build workgroup; overflows are rare); the
// others only with IZB_FLAG_COUNT (buildAtomics: IZB_FLAG_WORK).
#define IZB_COUNTERS_MEMBERS                                                                     \
    uint samplesInserted;                                                                        \
    uint fragments;       /* traversal fragments that passed the early depth test */            \
    uint texelRejects;    /* ... and were discarded by the exact texel-overlap test */          \
    uint nodeTests;       /* samples tested against a triangle */                               \
    uint unlinked;        /* samples unlinked (early-out) after being shadowed */               \
    uint overflows;       /* 32 spp: pixels left out because the node pool was full */          \
    uint approxFallbacks; /* 32 spp approximate insertion: pixels inserted exactly instead */   \
    uint buildAtomics;    /* izb.work: global atomics of the list build */

// The routing of pixels to layers (izb_layers.glsl's Route block): a header, then (hot-spot
// reprojection) the longest list per tile of layer 0's grid.
#define IZB_ROUTE_HEADER_MEMBERS                                                                 \
    uvec4 info;      /* x: mode (IZB_ROUTE_*), y: layers, z: tile side (texels), w: tiles per row */ \
    vec4 splits[3];  /* depth: view depths d0 .. dN (render::CascadeSet's) */                   \
    uvec4 hot;       /* hot spot: x: the list length that makes a tile hot, y: hot tiles */

// izb.traverse = compute (izb_traverse.comp). Each coarse tile (IZB_COMPUTE_COARSE texels
// square) of a triangle's box with at most IZB_COMPUTE_LANE_TEXELS texels to test is walked by
// the triangle's invocation; one with more is queued and walked by a subgroup, a fine tile
// (IZB_COMPUTE_FINE square, a row per lane) at a time. Tiles are skipped by their farthest
// sample depth (izb_traverse_tiles.comp). docs/BENCHMARKS.md has the measurements behind the
// sizes (64 texels at 720p: the hairball 1.3x faster than with 16, Sponza 1.13x faster than
// with 256).
#define IZB_COMPUTE_LANE_TEXELS 64u
#define IZB_COMPUTE_FINE 8u
#define IZB_COMPUTE_COARSE 32u
// The draw table's header: x draws, y triangles (all draws), z the tile queue's capacity;
// then per draw uvec4 (first index, triangles, vertex offset, first triangle).
#define IZB_COMPUTE_DRAWS_MEMBERS uvec4 info;
// The tile queue's header (cleared every frame), then uvec2 (triangle, layer << 24 | coarse tile).
#define IZB_COMPUTE_QUEUE_MEMBERS                                                                \
    uint count;     /* coarse tiles asked for (may exceed the capacity) */                      \
    uint overflows; /* coarse tiles walked in phase 0 because the queue was full */             \
    uint pad0;                                                                                   \
    uint pad1;

// izb.stats: list statistics over every texel (izb_stats.comp).
#define IZB_LIST_STATS_MEMBERS                                                                   \
    uint samples;        /* nodes in all lists = samples inserted */                            \
    uint nonEmpty;       /* texels with a list */                                               \
    uint maxLength;                                                                              \
    uint pad;                                                                                    \
    uint histogram[16];  /* bin b: lengths in [2^b, 2^(b+1)), bin 15 open-ended */

#endif
