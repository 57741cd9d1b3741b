#pragma once
// Shared by the fuzz targets (libFuzzer, built by scripts/fuzz.sh under ASan and UBSan): each
// input becomes a file, because the loaders read paths as a user's files are read, and is
// loaded. A SceneError is a clean refusal. Anything else is a finding: another exception
// escapes (libFuzzer reports it as a crash), a loaded scene that breaks the invariants every
// pass relies on traps, and the sanitizers catch memory and undefined-behaviour errors.

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "framework/scene/scene.h"
#include "framework/scene/scene_error.h"

namespace shadowlab::fuzz {

// A file in a folder of this process's own, so that parallel fuzzers never share inputs.
inline std::filesystem::path inputPath(const std::string& name) {
    static const std::filesystem::path dir = [] {
        std::filesystem::path d =
            std::filesystem::temp_directory_path() / ("shadowlab-fuzz-" + std::to_string(getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir / name;
}

inline void writeInput(const std::filesystem::path& path, const uint8_t* data, size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
}

// What every loader promises (load.h): indices in range, one finite unit normal per position,
// a material for every mesh, at least one triangle.
inline void checkScene(const scene::Scene& s) {
    if (s.materials.empty() || s.triangleCount() == 0) __builtin_trap();
    for (const scene::Mesh& m : s.meshes) {
        if (m.indices.size() % 3 != 0 || m.normals.size() != m.positions.size() ||
            m.material >= s.materials.size())
            __builtin_trap();
        for (uint32_t i : m.indices)
            if (i >= m.positions.size()) __builtin_trap();
        for (const glm::vec3& p : m.positions)
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) __builtin_trap();
        for (const glm::vec3& n : m.normals)
            if (!(std::abs(glm::length(n) - 1.0f) < 1e-3f)) __builtin_trap();
    }
}

template <class Load>
int loadInput(const uint8_t* data, size_t size, const std::string& name, Load load) {
    const std::filesystem::path path = inputPath(name);
    writeInput(path, data, size);
    try {
        checkScene(load(path));
    } catch (const scene::SceneError&) {
        // A refusal: the expected answer to most inputs.
    }
    return 0;
}

}  // namespace shadowlab::fuzz
