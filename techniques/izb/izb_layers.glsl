// The IZB's grids (layers) as every pass sees them: binding 0 holds one light transform per
// layer, `xform` is the one in use, and each layer owns grid^2 consecutive entries of the
// per-texel buffers (heads, farthest depths). One grid without layers is layer 0 of 1.
// With IZB_ROUTE_BINDING defined, the includer also gets the routing: which layer a pixel's
// sample belongs to (izbRouteLayer), from the frame's IzbRoute buffer (izb_types.h). Every
// per-pixel pass routes with this one function, so the layers partition the pixels exactly as
// they were fitted.
#ifndef IZB_LAYERS_GLSL
#define IZB_LAYERS_GLSL

layout(std430, set = 0, binding = 0) readonly buffer Xforms { LightXform xforms[]; };

uint izbLayer = 0u;  // the layer in use (izbUseLayer)
// The layer's transform, read where it is used. A shader compiled with IZB_LAYERED 0 (the
// builds' one-grid variants) reads layer 0 at a constant index: lavapipe then loads it once
// for all lanes, where a per-invocation index is a gather per lane (+25 ms in a 1080p build).
#if defined(IZB_LAYERED) && IZB_LAYERED == 0
#define xform xforms[0]
#else
#define xform xforms[izbLayer]
#endif

void izbUseLayer(uint layer) {
    izbLayer = layer;
}

// Offset of the layer in use in the per-texel buffers.
uint izbTexelBase() {
#if defined(IZB_LAYERED) && IZB_LAYERED == 0
    return 0u;
#else
    return izbLayer * pc.size.x * pc.size.x;
#endif
}

// Hot-spot reprojection: the tile of layer 0's grid (tiles of info.z texels, info.w per row)
// holding the shadow-ray origin o, or -1 outside the grid. Unclamped, so that every sample
// routed to layer 1 lies inside the hot tiles' box that layer 1 is fitted to.
int izbHotTile(vec3 o, uint tileSide, uint tilesPerRow) {
    vec4 c = xforms[0].viewProj * vec4(o, 1.0);
    if (!(c.w > 0.0)) return -1;
    vec2 t = (c.xy / c.w * 0.5 + 0.5) * float(pc.size.x);
    if (!(all(greaterThanEqual(t, vec2(0.0))) && all(lessThan(t, vec2(float(pc.size.x))))))
        return -1;
    uvec2 tile = min(uvec2(t) / tileSide, uvec2(tilesPerRow - 1u));
    return int(tile.y * tilesPerRow + tile.x);
}

#ifdef IZB_ROUTE_BINDING
layout(std430, set = 0, binding = IZB_ROUTE_BINDING) readonly buffer Route {
    IZB_ROUTE_HEADER_MEMBERS
    uint tileLongest[];  // hot spot: the longest list per tile of layer 0
} route;

// The layer of the sample at view depth `viewDepth` (the G-buffer's w; <= 0: nothing drawn)
// whose shadow-ray origin is `origin`. Depth: render::cascadeOf's rule, as the partition.
uint izbRouteLayer(float viewDepth, vec3 origin) {
    uint mode = route.info.x;
    if (mode == IZB_ROUTE_SINGLE || !(viewDepth > 0.0)) return 0u;
    if (mode == IZB_ROUTE_DEPTH) {
        uint layer = 0u;
        for (uint k = 1u; k < route.info.y; ++k)
            if (viewDepth > route.splits[k >> 2u][k & 3u]) layer = k;
        return layer;
    }
    int tile = izbHotTile(origin, route.info.z, route.info.w);
    return tile >= 0 && route.tileLongest[tile] >= route.hot.x ? 1u : 0u;
}

// izbRouteLayer for the pixel px of the G-buffer (samplers gPosition, gGeoNormal); the origin is
// izbClassify's, and is only computed where the mode needs it.
uint izbRoutePixel(ivec2 px) {
#if defined(IZB_LAYERED) && IZB_LAYERED == 0
    return 0u;
#endif
    if (pc.layer.w <= 1.0) return 0u;  // one grid: no routing to read
    vec4 p = texelFetch(gPosition, px, 0);
    if (route.info.x != IZB_ROUTE_HOTSPOT || !(p.w > 0.0)) return izbRouteLayer(p.w, vec3(0.0));
    return izbRouteLayer(p.w, izbRayOrigin(p.xyz, normalize(texelFetch(gGeoNormal, px, 0).xyz)));
}
#endif

#endif
