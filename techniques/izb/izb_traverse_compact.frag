#version 450
#extension GL_GOOGLE_include_directive : require
// Traversal, layout compact (izb_walk_compact.glsl) in the raster path: one fragment per light texel the
// conservatively rasterised triangle covers. Early fragment tests are declared so the culling
// prepass really culls (without them lavapipe runs the depth test late and every fragment
// would walk its list).
layout(early_fragment_tests) in;

#include "izb_walk_compact.glsl"

void main() {
    izbUseLayer(inLayer);
    ShadowVolume sv;
    if (!makeShadowVolume(sv)) return;
    izbWalk(sv, uvec2(gl_FragCoord.xy));
}
