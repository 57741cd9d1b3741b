// libFuzzer target: the Wavefront OBJ loader. See fuzz_loader.h.
#include "framework/scene/load.h"
#include "tests/fuzz/fuzz_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return shadowlab::fuzz::loadInput(data, size, "input.obj", [](const auto& path) {
        return shadowlab::scene::loadScene(path);
    });
}
