// izb.alpha = exact in the traversal's geometry stages (IZB_ALPHA=1): the triangle's UVs and
// material, from izb_traverse.vert, passed flat to every emitted vertex (izb_alpha.glsl reads
// them). IZB_SET_ALPHA() goes beside each EmitVertex.
#ifndef IZB_ALPHA
#define IZB_ALPHA 0
#endif
#if IZB_ALPHA
layout(location = 2) in vec2 inUv[];
layout(location = 3) flat in uint inMaterial[];
layout(location = 5) flat out vec2 outUv0;
layout(location = 6) flat out vec2 outUv1;
layout(location = 7) flat out vec2 outUv2;
layout(location = 8) flat out uint outMaterial;
#define IZB_SET_ALPHA()                                                                          \
    outUv0 = inUv[0];                                                                            \
    outUv1 = inUv[1];                                                                            \
    outUv2 = inUv[2];                                                                            \
    outMaterial = inMaterial[0]
#else
#define IZB_SET_ALPHA()
#endif
