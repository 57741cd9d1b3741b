#version 450
#extension GL_GOOGLE_include_directive : require
// Light-space depth raster of a scene with alpha-tested meshes: the fragment stage discards
// where alpha.h's rule makes the surface transparent, at the UV the rasteriser interpolates at
// the fragment's centre (the paper's cheap mode: one alpha lookup per light texel).
#include "framework/render/alpha_interface.h"
layout(std430, set = 0, binding = 1) readonly buffer AlphaMaterials {
    AlphaMaterial alphaMaterials[];
};
layout(std430, set = 0, binding = 2) readonly buffer AlphaTexels { uint alphaTexels[]; };
#define ALPHA_UV_ONLY
#include "framework/render/alpha_fetch.glsl"

layout(location = 0) in vec2 inUv;
layout(location = 1) flat in uint inMaterial;

void main() {
    if (!alphaOpaqueUv(inMaterial, inUv)) discard;
}
