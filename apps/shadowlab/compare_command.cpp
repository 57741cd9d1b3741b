#include "apps/shadowlab/compare_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "apps/compare/compare_runner.h"
#include "apps/compare/sweep_file.h"
#include "apps/shadowlab/cli_parser.h"
#include "apps/shadowlab/scene_setup.h"

namespace shadowlab::app {

namespace {

// The command as a shell would take it back: the report header says how to reproduce it.
std::string quoted(const std::vector<std::string>& args) {
    std::string out = "shadowlab compare";
    for (const std::string& a : args) {
        const bool plain = !a.empty() && a.find_first_not_of(
                                             "abcdefghijklmnopqrstuvwxyz"
                                             "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                             "0123456789-_./=:,+") == std::string::npos;
        if (plain) {
            out += " " + a;
            continue;
        }
        out += " '";
        for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
        out += "'";
    }
    return out;
}

struct CompareArgs {
    compare::CompareOptions opt;
    std::vector<std::filesystem::path> merge;
    bool outGiven = false;
};

CommandSpec compareSpec(CompareArgs& a) {
    const compare::CompareOptions defaults;
    CommandSpec spec{
        "compare",
        "Every configuration of a sweep on every view, as an HTML report.",
        {"compare [--sweep FILE] [--scene FILE ...] [--ground on|off] [--size WxH ...]",
         "        [--out DIR] [--shard K/N] [--retry-failed] [--device NAME]",
         "        [--validation] [--png-plots] [--figures DIR]",
         "compare --merge DIR ... --out DIR [--png-plots] [--figures DIR]"},
        {},
        {"Error against the Embree references against GPU time (docs/COMPARE.md). "
         "The same command again resumes an interrupted report; exit code 1 when a "
         "run failed."}};
    const auto path = [](std::filesystem::path& p) {
        return [&p](const std::string& v) { p = v; };
    };
    spec.options = {
        {"--sweep", "FILE", "the sweep file (assets/sweeps/*.json)", "the built-in sweep",
         path(a.opt.sweepFile)},
        {"--scene", "FILE", "run on this scene instead of the sweep's, repeatable", "",
         [&a](const std::string& v) { a.opt.scenes.push_back(v); }},
        {"--ground", "on|off", "a ground plane under every scene: on or off",
         "on for a bare model, else the scene's",
         [&a](const std::string& v) {
             try {
                 a.opt.ground = parseGroundOption("--ground", v);
             } catch (const std::invalid_argument& e) {
                 throw UsageError(e.what());
             }
         }},
        {"--size", "WxH", "run at this size instead of the sweep's, repeatable", "",
         [&a](const std::string& v) { a.opt.sizes.push_back(parseSize("--size", v)); }},
        {"--out", "DIR", "the report folder", defaults.out.string(),
         [&a](const std::string& v) {
             a.opt.out = v;
             a.outGiven = true;
         }},
        {"--shard", "K/N", "run the K-th of N parts of the sweep (join them with --merge)", "",
         [&a](const std::string& v) { a.opt.shard = v; }},
        {"--retry-failed",
         "",
         "measure again the runs recorded as failed",
         "",
         {},
         &a.opt.retryFailed},
        {"--device", "NAME", "Vulkan device: a substring of its name (see devices)",
         "a discrete GPU, else lavapipe", [&a](const std::string& v) { a.opt.deviceName = v; }},
        {"--validation", "", "enable the Khronos validation layer", "", {}, &a.opt.validation},
        {"--png-plots", "", "also write the plots as PNG", "", {}, &a.opt.pngPlots},
        {"--figures", "DIR", "write the paper figures (SVG, PDF, data, captions) here",
         "OUT/figures", path(a.opt.figures)},
        {"--merge", "DIR", "join these shard folders into the report at --out", "",
         [&a](const std::string& v) { a.merge.push_back(v); }, nullptr, true},
    };
    return spec;
}

void checkCompareArgs(const CompareArgs& a) {
    if (!a.merge.empty()) {
        if (!a.outGiven)
            throw std::invalid_argument("--merge needs --out DIR for the joined report");
        if (!a.opt.sweepFile.empty() || !a.opt.shard.empty() || !a.opt.scenes.empty() ||
            !a.opt.sizes.empty() || a.opt.retryFailed ||
            a.opt.ground != scene::GroundChoice::SceneDefault)
            throw std::invalid_argument(
                "--merge takes shard directories and --out only, no sweep, scene, ground, size, "
                "shard or retry options");
    }
    if (!a.opt.shard.empty()) compare::parseShard(a.opt.shard);
}

int runCompareArgs(const CompareArgs& a) {
    const compare::CompareOptions& opt = a.opt;
    const compare::CompareSummary s =
        a.merge.empty()
            ? compare::runCompare(opt)
            : compare::runMerge(a.merge, opt.out, opt.command, opt.pngPlots, opt.figures);
    if (!s.deviceLost.empty()) {
        std::fflush(stdout);
        std::fprintf(stderr,
                     "shadowlab: the device was lost (%s); the %zu run(s) measured before are "
                     "kept in %s, and the same command resumes the rest\n",
                     s.deviceLost.c_str(), s.measured, opt.out.c_str());
        return 1;
    }
    if (s.failed > 0) {
        std::fflush(stdout);
        std::fprintf(stderr, "shadowlab: %zu run(s) failed; the report lists each with its error\n",
                     s.failed);
        return 1;
    }
    return 0;
}

}  // namespace

Command makeCompareCommand(const std::vector<std::string>& args) {
    auto a = std::make_shared<CompareArgs>();
    a->opt.command = quoted(args);
    return {compareSpec(*a), [a] { checkCompareArgs(*a); }, [a] { return runCompareArgs(*a); }};
}

}  // namespace shadowlab::app
