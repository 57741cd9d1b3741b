// The light transform as GPU passes read it from a storage buffer (render::LightXform in
// light_xform.h): uploaded by the host (fit to the scene) or written by render::LightFitPass (fit
// to the visible samples), so that the same frame's passes use it with no readback.
#ifndef SHADOWLAB_RENDER_LIGHT_XFORM_GLSL
#define SHADOWLAB_RENDER_LIGHT_XFORM_GLSL

struct LightXform {
    mat4 viewProj;  // camera-relative world -> light clip (Vulkan depth 0..1)
    vec4 light;     // xyz: direction of travel (directional) or camera-relative position (spot); w: 0 / 1
    vec4 spot;      // xyz: spot axis; w: cone half-angle (radians)
};

// Unit direction from the camera-relative point p towards the light.
vec3 toLightFrom(LightXform x, vec3 p) {
    return x.light.w < 0.5 ? -normalize(x.light.xyz) : normalize(x.light.xyz - p);
}

#endif
