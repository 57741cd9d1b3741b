// shadowlab command line: the commands' option declarations and the dispatcher. The grammar
// (--opt VALUE / --opt=VALUE, -h / --help, usage errors) is apps/shadowlab/cli_parser.h's.
// Exit codes: 0 success, 1 the command failed (a file, the device, a run), 2 the command line
// is wrong (one line on stderr with a pointer to the command's --help).

#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "apps/shadowlab/bench_command.h"
#include "apps/shadowlab/cli.h"
#include "apps/shadowlab/cli_parser.h"
#include "apps/shadowlab/compare_command.h"
#include "apps/shadowlab/render_command.h"
#include "apps/shadowlab/scene_setup.h"
#include "apps/shadowlab/version.h"
#include "framework/gpu/device.h"
#include "framework/shadow/registry.h"

namespace shadowlab::app {

namespace {

constexpr const char* kDeviceDefault = "a discrete GPU, else lavapipe";
constexpr const char* kDeviceHelp = "Vulkan device: a substring of its name (see devices)";

std::string techniqueNames() {
    std::string names;
    for (const shadow::TechniqueInfo* t : shadow::Registry::instance().all())
        names += t->name + ", ";
    return names + shadow::kUnshadowed + " (no shadows)";
}

template <typename T>
std::function<void(const std::string&)> into(T& target) {
    return [&target](const std::string& v) { target = v; };
}

// --ground's value; a bad one is the command line's fault.
std::function<void(const std::string&)> groundInto(scene::GroundChoice& target) {
    return [&target](const std::string& v) {
        try {
            target = parseGroundOption("--ground", v);
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
    };
}

constexpr const char* kGroundHelp = "a ground plane under the scene: on or off";
constexpr const char* kGroundDefault = "on for a bare model, else the scene file's";

constexpr uint32_t kMaxSide = 16384, kMaxFrames = 1000000;

std::function<void(const std::string&)> countInto(int& target, const char* option, uint32_t min) {
    return [&target, option, min](const std::string& v) {
        target = int(parseCount(option, v, min, kMaxFrames));
    };
}

Command renderCommand() {
    auto opt = std::make_shared<RenderOptions>();
    const RenderOptions d;
    CommandSpec spec{
        "render",
        "One scene, one technique: per-pass GPU times, images and stats.json in a folder.",
        {"render [--scene FILE] [--ground on|off] [--out DIR] [--width W] [--height H]",
         "       [--device NAME] [--technique NAME] [--set NAME=VALUE ...] [--frames N]",
         "       [--warmup N] [--validation]"}};
    RenderOptions& o = *opt;
    spec.options = {
        {"--scene", "FILE", "scene file (.json) or model (.gltf, .glb, .obj)", "the built-in scene",
         into(o.scenePath)},
        {"--ground", "on|off", kGroundHelp, kGroundDefault, groundInto(o.ground)},
        {"--out", "DIR", "output folder", d.outDir.string(), into(o.outDir)},
        {"--width", "W", "image width in pixels, 1..16384", std::to_string(d.width),
         [&o](const std::string& v) { o.width = parseCount("--width", v, 1, kMaxSide); }},
        {"--height", "H", "image height in pixels, 1..16384", std::to_string(d.height),
         [&o](const std::string& v) { o.height = parseCount("--height", v, 1, kMaxSide); }},
        {"--device", "NAME", kDeviceHelp, kDeviceDefault, into(o.deviceName)},
        {"--technique", "NAME", techniqueNames(), d.technique, into(o.technique)},
        {"--set", "NAME=VALUE", "a technique parameter, repeatable ('shadowlab techniques')", "",
         [&o](const std::string& v) { o.sets.push_back(v); }},
        {"--frames", "N", "timed frames; per-pass times are their medians",
         std::to_string(d.frames), countInto(o.frames, "--frames", 1)},
        {"--warmup", "N", "untimed frames before them", std::to_string(d.warmup),
         countInto(o.warmup, "--warmup", 0)},
        {"--validation",
         "",
         "enable the Khronos validation layer; an error fails the run",
         "",
         {},
         &o.validation},
    };
    return {spec, [opt] { checkRenderOptions(*opt); },
            [opt] {
                runRender(*opt);
                return 0;
            }};
}

Command benchCommand() {
    auto opt = std::make_shared<BenchOptions>();
    const BenchOptions d;
    CommandSpec spec{
        "bench",
        "GPU time of one technique over a parameter sweep, with ablations and the floor.",
        {"bench [--scene FILE ...] [--ground on|off] [--size WxH ...] [--technique NAME]",
         "      [--set NAME=VALUE ...] [--sweep NAME=V1,V2,...] [--ablate NAME=VALUE ...]",
         "      [--ablate-at V] [--floor] [--fit-cost] [--frames N] [--warmup N]",
         "      [--device NAME] [--validation] [--out FILE.json]"},
        {},
        {"Markdown tables on stdout; every run in the JSON file as it is measured."}};
    BenchOptions& o = *opt;
    spec.options = {
        {"--scene", "FILE", "scene file or model, repeatable", "the built-in scene",
         [&o](const std::string& v) { o.scenes.push_back(v); }},
        {"--ground", "on|off", kGroundHelp, kGroundDefault, groundInto(o.ground)},
        {"--size", "WxH", "image size, repeatable", "1280x720",
         [&o](const std::string& v) { o.sizes.push_back(parseSize("--size", v)); }},
        {"--technique", "NAME", "the technique timed", "the one the parameters below name",
         into(o.technique)},
        {"--set", "NAME=VALUE", "a parameter of every configuration, repeatable", "",
         [&o](const std::string& v) { o.sets.push_back(v); }},
        {"--sweep", "NAME=V1,V2,...", "one base configuration per value", "",
         [&o](const std::string& v) {
             std::tie(o.sweepParam, o.sweepValues) = parseSweepList("--sweep", v);
         }},
        {"--ablate", "NAME=VALUE", "one change alone at --ablate-at, repeatable", "",
         [&o](const std::string& v) { o.ablations.push_back(v); }},
        {"--ablate-at", "V", "the sweep value the ablations run at", "the first", into(o.ablateAt)},
        {"--floor",
         "",
         "also time a depth-only raster of all triangles at the grid",
         "",
         {},
         &o.floor},
        {"--fit-cost",
         "",
         "also measure the work counters and fit the cost model",
         "",
         {},
         &o.fitCost},
        {"--frames", "N", "timed frames; per-pass times are their medians",
         std::to_string(d.frames), countInto(o.frames, "--frames", 1)},
        {"--warmup", "N", "untimed frames before them", std::to_string(d.warmup),
         countInto(o.warmup, "--warmup", 0)},
        {"--device", "NAME", kDeviceHelp, kDeviceDefault, into(o.deviceName)},
        {"--validation", "", "enable the Khronos validation layer", "", {}, &o.validation},
        {"--out", "FILE.json", "the results file, rewritten after every run", d.out.string(),
         into(o.out)},
    };
    return {spec, [opt] { checkBenchOptions(*opt); },
            [opt] {
                runBench(*opt);
                return 0;
            }};
}

Command techniquesCommand() {
    CommandSpec spec{"techniques",
                     "Every technique with its parameters, counters and debug images.",
                     {"techniques"}};
    return {spec, [] {},
            [] {
                std::fputs(shadow::describeTechniques().c_str(), stdout);
                return 0;
            }};
}

Command devicesCommand() {
    CommandSpec spec{"devices", "The Vulkan devices, by the names --device matches.", {"devices"}};
    return {spec, [] {},
            [] {
                for (const std::string& name : gpu::Device::listDevices())
                    std::printf("%s\n", name.c_str());
                return 0;
            }};
}

// nullptr for an unknown name. `args` are the command's (compare records them).
std::unique_ptr<Command> makeCommand(const std::string& name,
                                     const std::vector<std::string>& args) {
    if (name == "render") return std::make_unique<Command>(renderCommand());
    if (name == "bench") return std::make_unique<Command>(benchCommand());
    if (name == "compare") return std::make_unique<Command>(makeCompareCommand(args));
    if (name == "techniques") return std::make_unique<Command>(techniquesCommand());
    if (name == "devices") return std::make_unique<Command>(devicesCommand());
    return nullptr;
}

constexpr const char* kCommandNames[] = {"render", "bench", "compare", "techniques", "devices"};

std::string overview() {
    std::string s = "usage: shadowlab COMMAND [OPTIONS]\n";
    std::string summaries;
    for (const char* name : kCommandNames) {
        const std::unique_ptr<Command> c = makeCommand(name, {});
        for (const std::string& line : c->spec.synopsis)
            s += std::string(line.rfind(' ', 0) == 0 ? "                 " : "       shadowlab ") +
                 line + "\n";
        char row[64];
        std::snprintf(row, sizeof row, "  %-11s ", name);
        summaries += row + c->spec.summary + "\n";
    }
    return s +
           "       shadowlab help COMMAND     (or COMMAND --help: its options and defaults)\n"
           "       shadowlab --version\n\ncommands:\n" +
           summaries;
}

// `help [COMMAND]`.
int runHelp(const std::vector<std::string>& args) {
    if (args.size() > 1) throw UsageError("help takes one command, got '" + args[1] + "' too");
    if (args.empty()) {
        std::fputs(overview().c_str(), stdout);
        return 0;
    }
    std::unique_ptr<Command> c = makeCommand(args[0], {});
    if (!c) throw UsageError("unknown command '" + args[0] + "'");
    std::fputs(helpText(c->spec).c_str(), stdout);
    return 0;
}

int dispatch(std::vector<std::string> args, std::string& helpOf) {
    if (args.empty())
        throw UsageError("no command given (render, bench, compare, techniques, devices)");
    const std::string name = args[0];
    args.erase(args.begin());
    if (name == "help" || name == "--help" || name == "-h") return runHelp(args);
    if (name == "--version") {
        if (!args.empty()) throw UsageError("--version takes no arguments");
        std::printf("shadowlab %s (commit %s)\n", kVersion, kCommit);
        return 0;
    }
    std::unique_ptr<Command> command = makeCommand(name, args);
    if (!command) throw UsageError("unknown command '" + name + "'");
    helpOf = " " + name;
    if (!parseOptions(command->spec, args)) {
        std::fputs(helpText(command->spec).c_str(), stdout);
        return 0;
    }
    // What the options alone refuse is the command line's fault, whatever the exception.
    try {
        command->check();
    } catch (const std::exception& e) {
        throw UsageError(e.what());
    }
    return command->run();
}

void printError(const std::string& message, const std::string& pointer) {
    std::string m = message;
    while (!m.empty() && m.back() == '\n') m.pop_back();
    if (!pointer.empty() && !m.empty() && m.back() == '.') m.pop_back();  // the pointer ends it
    // Whatever was printed so far comes first, also where stdout is a file and stderr a terminal.
    std::fflush(stdout);
    std::fprintf(stderr, "shadowlab: error: %s%s\n", m.c_str(), pointer.c_str());
}

}  // namespace

int runCli(std::vector<std::string> args) {
    std::string helpOf;  // " render" once the command is known
    try {
        return dispatch(std::move(args), helpOf);
    } catch (const UsageError& e) {
        printError(e.what(), "; see 'shadowlab" + helpOf + " --help'");
        return 2;
    } catch (const std::exception& e) {
        printError(e.what(), "");
        return 1;
    }
}

}  // namespace shadowlab::app
