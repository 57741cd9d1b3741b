// The triangle a traversal walks lists against: camera-relative world vertices and the layer
// (grid) whose texels it covers. The raster path's fragment stage gets them flat from the
// geometry stage; the compute path (IZB_COMPUTE, izb_traverse.comp) sets them per triangle.
#ifdef IZB_COMPUTE
vec3 inV0, inV1, inV2;
uint inLayer;
#else
layout(location = 0) flat in vec3 inV0;
layout(location = 1) flat in vec3 inV1;
layout(location = 2) flat in vec3 inV2;
layout(location = 3) flat in uint inLayer;  // the grid (layer) the geometry stage routed to
#endif
