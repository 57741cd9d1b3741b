#pragma once
// `shadowlab compare`: every configuration of a sweep on every view, measured the same way
// (shadow/measure.h: warm-up, then timed frames, per-pass GPU medians), compared with the Embree
// reference on the same samples and with the supersampled truth (metrics/visibility_error.h),
// stored run by run (run_store.h) and turned into the report (report.h).

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "framework/scene/model_stage.h"

namespace shadowlab::compare {

struct CompareOptions {
    std::filesystem::path sweepFile;  // empty: defaultSweep()
    // Replace the sweep's scenes / sizes (the configurations stay): a sweep on one's own scenes.
    std::vector<std::filesystem::path> scenes;
    std::vector<std::pair<uint32_t, uint32_t>> sizes;
    // --ground: forces every scene's ground on or off (SceneDefault: each scene's own; a bare
    // model has one, see framework/scene/model_stage.h).
    scene::GroundChoice ground = scene::GroundChoice::SceneDefault;
    bool retryFailed = false;  // measure again the runs a previous call recorded as failed
    std::filesystem::path out = "report";
    std::string shard;  // "K/N"; empty: the whole sweep
    std::string deviceName;
    bool validation = false;
    bool pngPlots = false;
    std::filesystem::path figures;  // the paper figures' folder; empty: <out>/figures
    std::string command;            // the command line, for the report's header
};

struct CompareSummary {
    size_t total = 0;     // runs of the sweep (or of the shard)
    size_t measured = 0;  // measured by this call (the others were already there)
    size_t failed = 0;    // failed runs in the directory
    // Non-empty when the device was lost: the runs measured before are kept, the one running
    // and the rest stay pending, so the same command resumes them.
    std::string deviceLost;
};

// Bad input (sweep file, shard, output directory) throws before any GPU work. A failing run is
// recorded with its error and the others go on. A lost device stops the call (see
// CompareSummary::deviceLost).
CompareSummary runCompare(const CompareOptions& options);

// `shadowlab compare --merge DIR ... --out OUT`: joins shard directories and writes the report.
CompareSummary runMerge(const std::vector<std::filesystem::path>& shards,
                        const std::filesystem::path& out, const std::string& command, bool pngPlots,
                        const std::filesystem::path& figures = {});

}  // namespace shadowlab::compare
