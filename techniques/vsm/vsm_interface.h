// The virtual shadow map's shader interface, one source for GLSL and C++ (the vsm_*.comp,
// vsm_*.vert shaders and vsm_technique.cpp). Writing rules: izb_interface.h's (members as
// macros both languages expand; an include guard, not #pragma once).
//
// Addressing: level k is a window of P x P pages (P = virtual / page) over an unbounded page
// grid fixed in world light space; the window follows the camera by whole pages, and virtual
// page (x, y) of the window lives in slot k * P^2 + (y mod P) * P + (x mod P) of the page table
// (toroidal), whose entry also holds the absolute page it caches. A camera move therefore keeps
// every page still inside the window where it is.
#ifndef SHADOWLAB_VSM_INTERFACE_H
#define SHADOWLAB_VSM_INTERFACE_H

#define VSM_MAX_LEVELS 16

// One level (a clipmap level, or a spot's mip): camera-relative world -> the level's clip space,
// whose x, y in [-1, 1] span the window's `virtual` texels and z in [0, 1] the light depth.
#define VSM_LEVEL_MEMBERS                                           \
    mat4 viewProj;                                                  \
    ivec4 window; /* xy: the window's first absolute page; zw: 0 */ \
    vec4 texel;   /* x: world size of one texel (directional; 0 for a spot), yzw: 0 */

#define VSM_PUSH_MEMBERS                                                                       \
    uvec4 size;  /* x: width, y: height, z: virtual texels per side, w: page texels */         \
    uvec4 pages; /* x: pages per side P, y: levels, z: pool pages, w: atlas tiles per row */   \
    uvec4 frame; /* x: frame stamp (> 0), y: invalidate every page (1), z: mode, w: level */   \
                 /* range end (alloc) or triangles (bin) */                                    \
    vec4 params; /* x: normal offset (texels), y: filter tap parameter, z: pixel angle */      \
    /* (radians of one pixel at the centre) over vsm.density, w: reach of the taps (texels) */ \
    vec4 sceneOffset; /* xyz: scene origin - camera position (vertices are local); w: */       \
                      /* receiver-plane depth bias on (1) */                                   \
    uvec4 fit;        /* x: half-level steps the pool fit may take (vsm.fit, <= */             \
                      /* VSM_FIT_STEPS - 1); yzw: 0 */

// The state kept between frames (counters cleared by the host's frame setup where marked).
#define VSM_STATE_MEMBERS                                                                       \
    uint freeCount;    /* pages on the free stack */                                            \
    uint popped;       /* pops asked of it by the running allocation (may exceed freeCount) */  \
    uint dirtyCount;   /* pages allocated this frame: cleared and rendered (per frame) */       \
    uint requested;    /* pages the samples asked for (per frame) */                            \
    uint cached;       /* of them, found rendered from an earlier frame (per frame) */          \
    uint poolShort;    /* asked for but not allocated: the pool was full (per frame) */         \
    uint pairs;        /* (triangle, page) pairs binned (per frame; may exceed the capacity) */ \
    uint unresolved;   /* samples no level could serve: shadowed as lit (per frame) */          \
    uint evicted;      /* cached pages given up for newly asked ones (per frame) */             \
    uint released;     /* pages freed as stale or invalidated (per frame) */                    \
    uint shortOfPages; /* the last grant ran out of pages: EVICT frees cached ones */           \
    uint requestCount; /* slots asked for this frame, listed by COMPACT (per frame) */          \
    uint fitStep;      /* half levels coarser than vsm.density the frame's pages are taken */   \
                       /* at, so that they fit the pool (set by SETTLE) */                      \
    uint fitPad[3];                                                                             \
    uvec4 stepPages;     /* pages asked for at each step (per frame) */                         \
    uvec4 clearDraw;     /* VkDrawIndirectCommand of the page clears: 6 vertices a page */      \
    uvec4 renderDraw;    /* VkDrawIndirectCommand of the casters: 3 vertices a pair */          \
    uvec4 grantDispatch; /* VkDispatchIndirectCommand over the listed requests */

// The per-frame counters' range in the state (uints 2..11), cleared at the start of a frame;
// stepPages (uints 16..19) likewise.
#define VSM_FRAME_COUNTERS_FIRST 2
#define VSM_FRAME_COUNTERS_COUNT 10
#define VSM_STEP_PAGES_FIRST 16

// The pool fit: a sample asks for its pages at its level for vsm.density and, for each step s
// of VSM_FIT_STEPS, at the level for vsm.density / 2^(s / 2) (request bit s); the frame takes
// the first step whose pages fit the pool, all samples together.
#define VSM_FIT_STEPS 4u

// vsm_alloc.comp's modes (frame.z). Per slot: COMPACT; per pool page: INIT, RELEASE, EVICT;
// per listed request: GRANT; one invocation: SETTLE.
#define VSM_ALLOC_INIT 0u     // the free stack holds every page; no page has an owner
#define VSM_ALLOC_RELEASE 1u  // stale or invalidated pages go back to the stack; hits counted
#define VSM_ALLOC_GRANT \
    2u                        // listed requests of levels [frame.w >> 8 & 255, frame.w & 255)
                              // get pages; bit 16 of frame.w: count what finds none
#define VSM_ALLOC_SETTLE 3u   // the stack's top after the grants, the indirect commands
#define VSM_ALLOC_EVICT 4u    // when pages ran short: cached pages nobody asked for are freed
#define VSM_ALLOC_COMPACT 5u  // the slots asked for, listed (requestCount)

#ifdef __cplusplus
#include <cstddef>

#include <glm/glm.hpp>
namespace shadowlab::vsm {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
struct VsmLevel {
    VSM_LEVEL_MEMBERS
};
static_assert(sizeof(VsmLevel) == 96, "std430 layout");
struct VsmPush {
    VSM_PUSH_MEMBERS
};
static_assert(sizeof(VsmPush) == 96, "push constants");
struct VsmState {
    VSM_STATE_MEMBERS
};
static_assert(sizeof(VsmState) == 128, "std430 layout");
static_assert(offsetof(VsmState, stepPages) == 4 * VSM_STEP_PAGES_FIRST, "counter range");
}  // namespace shadowlab::vsm
#endif

#endif
