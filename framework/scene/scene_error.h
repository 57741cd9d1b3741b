#pragma once
// The one exception type of the scene library. Every refusal is a SceneError whose message is a
// single sentence naming the file and the problem, e.g.
//   "scene.gltf: accessor 3 index 1043 is out of range for 24 vertices."

#include <filesystem>
#include <stdexcept>
#include <string>

namespace shadowlab::scene {

class SceneError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Throws SceneError("<file name>: <problem>."). `problem` is a sentence fragment without the
// final full stop.
[[noreturn]] inline void refuse(const std::filesystem::path& file, const std::string& problem) {
    throw SceneError(file.filename().string() + ": " + problem + ".");
}

}  // namespace shadowlab::scene
