#pragma once
// Sweep files: what a comparison measures. A sweep names scene files (each with its camera and
// light: one view; assets/scenes/stress/ holds views that stress the techniques), image sizes,
// the timing protocol, and configurations: a technique, fixed parameter values and parameter
// ranges. Each configuration runs once per combination of its ranges (the Cartesian product, in
// the order the file gives them), on every view.
//
//   {
//     "scenes": ["default", "stress/default_dueling.json",   relative to the sweep file;
//                { "path": "default", "sizes": ["960x540"] },  "default" is the built-in
//                                                            scene; an object's sizes replace
//                                                            the sweep's for that scene
//                { "path": "bunny.obj", "ground": false },   a bare model without its ground
//                                                            (true/false; default: the scene's,
//                                                            model_stage.h)
//                { "path": "animated.json",                  a view in motion (SequenceSpec):
//                  "sequence": { "frames": 60, "fps": 30,    frames 2..600, fps (0, 240],
//                                "sun_degrees_per_second": 6 } }],  sun turn |d| <= 3600
//     "sizes": ["480x270"],                                  default ["480x270"]
//     "frames": 5, "warmup": 2,                              timed and untimed frames per run
//     "truth_rays": 16,                                      rays per pixel of the truth
//     "configurations": [
//       { "name": "izb",                                     unique, [A-Za-z0-9_.+-]
//         "technique": "izb",
//         "set":   { "izb.stats": true },                   fixed values
//         "sweep": { "izb.grid": [512, 1024, 2048] },       ranges (names and values checked
//                                                            against the declarations)
//         "duality": "maps",                                 optional: pair each run's IZB list
//                                                            lengths with the texel density of
//                                                            the same combination of "maps"
//         "debug": true,                                     optional: an instrumentation run
//                                                            (timed with its debug output on):
//                                                            kept off the Pareto fronts and
//                                                            drawn apart. Default: true when a
//                                                            parameter named <technique>.stats
//                                                            is on, else false
//         "scenes": ["foliage.json"] } ]                     optional: run on these of the
//   }                                                        sweep's scenes only (as written
//                                                            there), e.g. a parameter that only
//                                                            alpha-tested scenes use
//
// Every name and value is validated when the sweep is expanded, before any GPU work, and
// refused with one sentence naming the sweep file and the problem.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/scene/model_stage.h"

namespace shadowlab::compare {

struct SweepEntry {
    std::string name;
    std::string technique;
    std::vector<std::pair<std::string, std::string>> sets;                 // qualified name, value
    std::vector<std::pair<std::string, std::vector<std::string>>> ranges;  // in file order
    std::string duality;  // the configuration whose k-th combination pairs with this one's k-th
    std::vector<std::filesystem::path> scenes;  // resolved; empty: every scene of the sweep
    std::optional<bool> debug;                  // "debug"; unset: from the stats parameters
    bool runsOn(const std::filesystem::path& scene) const {
        return scenes.empty() || std::find(scenes.begin(), scenes.end(), scene) != scenes.end();
    }
};

// A view in motion: the scene file's own animation (camera path, light rotation, moving object)
// played at `fps` for `frames` frames from t = 0, with the sun turned a further
// sunDegreesPerSecond about world +Y. frames == 0: a still view (frame 0 only).
struct SequenceSpec {
    int frames = 0;
    double fps = 30.0;
    double sunDegreesPerSecond = 0.0;
    bool operator==(const SequenceSpec&) const = default;
    std::string key() const;  // "" for a still view, else what identifies it in hashes
};

struct Sweep {
    std::string source = "built-in";  // the file, for messages and the report header
    struct Scene {
        std::filesystem::path path;  // resolved; "default" = the built-in scene
        std::vector<std::pair<uint32_t, uint32_t>> sizes;  // empty: the sweep's
        SequenceSpec sequence;
        scene::GroundChoice ground = scene::GroundChoice::SceneDefault;
    };
    std::vector<Scene> scenes;
    std::vector<std::pair<uint32_t, uint32_t>> sizes;
    int frames = 5;
    int warmup = 2;
    int truthRays = 16;
    std::vector<SweepEntry> entries;
};

// Throws std::invalid_argument naming the file: unreadable, not JSON, unknown keys, bad values.
Sweep readSweepFile(const std::filesystem::path& path);
// `baseDir` resolves relative scene paths.
Sweep parseSweep(const nlohmann::ordered_json& doc, const std::string& source,
                 const std::filesystem::path& baseDir);
// Without a sweep file: the built-in default scene and the project's stress views of it (those
// that exist beside the binary's source tree), and a configuration of every technique.
Sweep defaultSweep();

// One scene file at one image size.
struct ViewSpec {
    std::string id;  // "v0", "v1", ... in sweep order
    std::filesystem::path scene;
    uint32_t width = 0, height = 0;
    SequenceSpec sequence;  // frames > 0: every run also plays the sequence
    scene::GroundChoice ground = scene::GroundChoice::SceneDefault;
};

// One technique configuration on one view.
struct RunSpec {
    std::string id;  // "r0003-1a2b3c4d": index and a hash of every input of the run
    size_t index = 0;
    size_t view = 0;  // into Plan::views
    std::string configuration, technique, label;
    std::map<std::string, std::string> params;               // every parameter, qualified
    std::vector<std::pair<std::string, std::string>> swept;  // the ranges' values
    std::string dualityWith;  // id of the run on the same view whose density pairs with it
    bool debug = false;       // an instrumentation run (SweepEntry::debug); not in the id
    std::vector<std::string> assignments() const;  // "izb.grid=1024", ...
};

struct Plan {
    Sweep sweep;
    std::vector<ViewSpec> views;
    std::vector<RunSpec> runs;  // view-major: every configuration of view 0, then view 1, ...
    std::string hash;           // 16 hex digits over every view and run
};

// Validates every configuration against the parameter declarations and expands the ranges.
Plan expandSweep(const Sweep& sweep);

// "K/N" -> {K, N} with 1 <= K <= N; a run belongs to shard K when index % N == K - 1.
std::pair<size_t, size_t> parseShard(const std::string& text);

std::string hex64(uint64_t value);
uint64_t fnv1a(const std::string& text, uint64_t seed = 14695981039346656037ull);

}  // namespace shadowlab::compare
