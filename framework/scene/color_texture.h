#pragma once
// Base-colour textures sized to need (scene.h's ColorTexture): resized by area averaging in
// linear light (the bytes are sRGB-encoded, as in the file), so a downsampled texture keeps the
// brightness of its original where nearest or naive sRGB averaging would darken edges.

#include <cstdint>

#include "framework/scene/scene.h"

namespace shadowlab::scene {

// `rgba` (width * height * 4 bytes) resized to fit `maxSide` on its longer side, keeping the
// aspect (each side at least 1); copied as it is when it already fits.
ColorTexture resizedColorTexture(const uint8_t* rgba, uint32_t width, uint32_t height,
                                 uint32_t maxSide);

}  // namespace shadowlab::scene
