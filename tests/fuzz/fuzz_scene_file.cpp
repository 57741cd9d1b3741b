// libFuzzer target: scene description files (.json: models, procedural objects, camera,
// lights, animation). The input's folder holds a small OBJ, so that model entries can load a
// real file. See fuzz_loader.h.
#include <string>

#include <nlohmann/json.hpp>

#include "framework/scene/load.h"
#include "tests/fuzz/fuzz_loader.h"

namespace {
const char kTriangle[] = "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 3 2\n";

// A procedural object's size ("triangles", "count") is a valid input at any value, and the
// generators' time grows with it: a 6.9 M-triangle hairball took 13 s under ASan, past the
// fuzzer's 10 s hang limit, in a CI run. The target fuzzes the parser, not the generators'
// speed, so inputs asking for more than this are left out.
constexpr double kMaxProceduralSize = 200000.0;

bool asksForAHugeObject(const nlohmann::json& j) {
    if (j.is_object()) {
        for (const auto& [key, value] : j.items()) {
            if ((key == "triangles" || key == "count") && value.is_number() &&
                value.get<double>() > kMaxProceduralSize)
                return true;
            if (asksForAHugeObject(value)) return true;
        }
    } else if (j.is_array()) {
        for (const nlohmann::json& v : j)
            if (asksForAHugeObject(v)) return true;
    }
    return false;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const bool model = [] {
        shadowlab::fuzz::writeInput(shadowlab::fuzz::inputPath("model.obj"),
                                    reinterpret_cast<const uint8_t*>(kTriangle),
                                    sizeof kTriangle - 1);
        return true;
    }();
    (void)model;
    const nlohmann::json doc = nlohmann::json::parse(data, data + size, nullptr, false);
    if (!doc.is_discarded() && asksForAHugeObject(doc)) return -1;  // not added to the corpus
    return shadowlab::fuzz::loadInput(data, size, "input.json", [](const auto& path) {
        return shadowlab::scene::loadScene(path);
    });
}
