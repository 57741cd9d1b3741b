#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// Traversal at 32 spp (izb_walk32.glsl) in the raster path: one fragment per light texel the
// conservatively rasterised triangle covers. Early fragment tests are declared so the culling
// prepass really culls (without them lavapipe runs the depth test late and every fragment
// would walk its list).
layout(early_fragment_tests) in;

#include "izb_walk32.glsl"

void main() {
    izbUseLayer(inLayer);
    ShadowVolume sv;
    if (!makeShadowVolume(sv)) return;
    izbWalk(sv, uvec2(gl_FragCoord.xy));
}
