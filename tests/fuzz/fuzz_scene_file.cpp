// libFuzzer target: scene description files (.json: models, procedural objects, camera,
// lights, animation). The input's folder holds a small OBJ, so that model entries can load a
// real file. See fuzz_loader.h.
#include "framework/scene/load.h"
#include "tests/fuzz/fuzz_loader.h"

namespace {
const char kTriangle[] = "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 3 2\n";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const bool model = [] {
        shadowlab::fuzz::writeInput(shadowlab::fuzz::inputPath("model.obj"),
                                    reinterpret_cast<const uint8_t*>(kTriangle),
                                    sizeof kTriangle - 1);
        return true;
    }();
    (void)model;
    return shadowlab::fuzz::loadInput(data, size, "input.json", [](const auto& path) {
        return shadowlab::scene::loadScene(path);
    });
}
