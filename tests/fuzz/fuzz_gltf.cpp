// libFuzzer target: the glTF loader (.glb when the input starts with the binary magic, else
// .gltf). See fuzz_loader.h.
#include <cstring>

#include "framework/scene/load.h"
#include "tests/fuzz/fuzz_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    return shadowlab::fuzz::loadInput(
        data, size, binary ? "input.glb" : "input.gltf",
        [](const auto& path) { return shadowlab::scene::loadScene(path); });
}
