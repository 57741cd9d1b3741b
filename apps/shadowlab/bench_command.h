#pragma once
// `shadowlab bench`: GPU time of one technique over a parameter sweep, with ablations (one
// parameter changed at a time) and the depth-only raster floor, all in one run so that ratios
// between configurations are measured under the same conditions. Writes a JSON file and prints
// Markdown tables (docs/BENCHMARKS.md takes them as they are).

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "framework/scene/model_stage.h"

namespace shadowlab::app {

struct BenchOptions {
    std::vector<std::filesystem::path> scenes;         // empty: the default scene
    std::vector<std::pair<uint32_t, uint32_t>> sizes;  // empty: 1280x720
    // --ground (scene_setup.h): a bare model's ground plane, or one under any scene.
    scene::GroundChoice ground = scene::GroundChoice::SceneDefault;
    // Empty: the technique the qualified parameters below name (--sweep izb.grid=...).
    std::string technique;
    std::vector<std::string> sets;         // applied to every configuration
    std::string sweepParam;                // "izb.grid"; empty: no sweep
    std::vector<std::string> sweepValues;  // "1024", "2048", ...
    std::vector<std::string> ablations;    // "izb.cull=false", each alone
    std::string ablateAt;                  // sweep value the ablations run at; empty: the first
    bool floor = false;  // also time a depth-only raster at the technique's "grid" counter
    // Also measure each configuration's exact work counters (the technique's `work` parameter,
    // untimed frames) and fit time = sum of coefficient * counter per pass, non-negative least
    // squares over the runs (compare::kCostFeatures): "cost_model" in the JSON, a table printed.
    bool fitCost = false;
    int warmup = 1;
    int frames = 3;
    std::string deviceName;
    bool validation = false;
    std::filesystem::path out = "bench.json";
};

// What the options alone decide (the technique, every configuration's parameters and their
// combinations, sizes, --floor's grid), before any file or device: throws
// std::invalid_argument.
void checkBenchOptions(const BenchOptions& options);

// Checks as checkBenchOptions first. Throws on bad input before any GPU work; the JSON file is
// rewritten (atomically) after every configuration, so an interrupted run keeps what it measured.
void runBench(const BenchOptions& options);

}  // namespace shadowlab::app
