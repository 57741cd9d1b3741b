// shadowlab command line. Subcommands:
//   shadowlab render [--scene FILE] [--out DIR] [--width W] [--height H] [--device NAME]
//                    [--technique NAME] [--set NAME=VALUE ...] [--frames N] [--warmup N]
//                    [--validation]
//   shadowlab bench [--scene FILE ...] [--size WxH ...] [--technique NAME] [--set N=V ...]
//                   [--sweep NAME=V1,V2,...] [--ablate NAME=VALUE ...] [--ablate-at V]
//                   [--floor] [--fit-cost] [--frames N] [--warmup N] [--device NAME] [--out
//                   FILE.json]
//   shadowlab compare [--sweep FILE] [--scene FILE ...] [--size WxH ...] [--out DIR]
//                     [--shard K/N] [--retry-failed] [--device NAME] [--validation]
//                     [--png-plots]
//   shadowlab compare --merge DIR ... --out DIR [--png-plots]
//   shadowlab techniques
//   shadowlab devices
// Every failure prints one sentence to stderr and exits with a non-zero code.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "apps/shadowlab/bench_command.h"
#include "apps/shadowlab/cli.h"
#include "apps/shadowlab/compare_command.h"
#include "apps/shadowlab/render_command.h"
#include "framework/gpu/device.h"
#include "framework/shadow/registry.h"

namespace {

const char* kUsage =
    "usage: shadowlab render [--scene FILE] [--out DIR] [--width W] [--height H] [--device NAME]\n"
    "                        [--technique NAME] [--set NAME=VALUE ...] [--frames N] [--warmup N]\n"
    "                        [--validation]\n"
    "       shadowlab bench [--scene FILE ...] [--size WxH ...] [--technique NAME]\n"
    "                       [--set NAME=VALUE ...] [--sweep NAME=V1,V2,...]\n"
    "                       [--ablate NAME=VALUE ...] [--ablate-at V] [--floor] [--fit-cost]\n"
    "                       [--frames N] [--warmup N] [--device NAME] [--out FILE.json]\n"
    "       shadowlab compare [--sweep FILE] [--scene FILE ...] [--size WxH ...] [--out DIR]\n"
    "                         [--shard K/N] [--retry-failed] [--device NAME] [--validation]\n"
    "                         [--png-plots]\n"
    "       shadowlab compare --merge DIR ... --out DIR [--png-plots]\n"
    "       shadowlab techniques   (every technique with its parameters)\n"
    "       shadowlab devices\n";

uint32_t parseUint(const std::string& flag, const std::string& value) {
    size_t used = 0;
    unsigned long v = 0;
    try {
        v = std::stoul(value, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != value.size() || value.empty() || value[0] == '-' || v > 1000000ul) {
        throw std::invalid_argument(flag + " expects a non-negative integer, got '" + value + "'");
    }
    return static_cast<uint32_t>(v);
}

int runRenderCommand(const std::vector<std::string>& args) {
    shadowlab::app::RenderOptions opt;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
            return args[++i];
        };
        if (a == "--scene")
            opt.scenePath = value();
        else if (a == "--out")
            opt.outDir = value();
        else if (a == "--width")
            opt.width = parseUint(a, value());
        else if (a == "--height")
            opt.height = parseUint(a, value());
        else if (a == "--device")
            opt.deviceName = value();
        else if (a == "--frames")
            opt.frames = static_cast<int>(parseUint(a, value()));
        else if (a == "--warmup")
            opt.warmup = static_cast<int>(parseUint(a, value()));
        else if (a == "--validation")
            opt.validation = true;
        else if (a == "--technique")
            opt.technique = value();
        else if (a == "--set")
            opt.sets.push_back(value());
        else
            throw std::invalid_argument("unknown option '" + a + "' for render");
    }
    shadowlab::app::runRender(opt);
    return 0;
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start <= text.size()) {
        size_t comma = text.find(',', start);
        if (comma == std::string::npos) comma = text.size();
        if (comma == start) throw std::invalid_argument("empty value in list '" + text + "'");
        out.push_back(text.substr(start, comma - start));
        start = comma + 1;
    }
    return out;
}

std::pair<uint32_t, uint32_t> parseSize(const std::string& text) {
    size_t x = text.find('x');
    if (x == std::string::npos)
        throw std::invalid_argument("--size expects WxH, got '" + text + "'");
    return {parseUint("--size", text.substr(0, x)), parseUint("--size", text.substr(x + 1))};
}

int runBenchCommand(const std::vector<std::string>& args) {
    shadowlab::app::BenchOptions opt;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
            return args[++i];
        };
        if (a == "--scene") {
            opt.scenes.push_back(value());
        } else if (a == "--size") {
            opt.sizes.push_back(parseSize(value()));
        } else if (a == "--technique") {
            opt.technique = value();
        } else if (a == "--set") {
            opt.sets.push_back(value());
        } else if (a == "--sweep") {
            std::string v = value();
            size_t eq = v.find('=');
            if (eq == std::string::npos || eq == 0)
                throw std::invalid_argument("--sweep expects NAME=V1,V2,..., got '" + v + "'");
            opt.sweepParam = v.substr(0, eq);
            opt.sweepValues = splitList(v.substr(eq + 1));
        } else if (a == "--ablate") {
            opt.ablations.push_back(value());
        } else if (a == "--ablate-at") {
            opt.ablateAt = value();
        } else if (a == "--floor") {
            opt.floor = true;
        } else if (a == "--fit-cost") {
            opt.fitCost = true;
        } else if (a == "--frames") {
            opt.frames = static_cast<int>(parseUint(a, value()));
        } else if (a == "--warmup") {
            opt.warmup = static_cast<int>(parseUint(a, value()));
        } else if (a == "--device") {
            opt.deviceName = value();
        } else if (a == "--validation") {
            opt.validation = true;
        } else if (a == "--out") {
            opt.out = value();
        } else {
            throw std::invalid_argument("unknown option '" + a + "' for bench");
        }
    }
    shadowlab::app::runBench(opt);
    return 0;
}

}  // namespace

namespace shadowlab::app {

int runCli(std::vector<std::string> args) {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
        std::fputs(kUsage, args.empty() ? stderr : stdout);
        return args.empty() ? 2 : 0;
    }
    try {
        std::string command = args[0];
        args.erase(args.begin());
        if (command == "render") return runRenderCommand(args);
        if (command == "bench") return runBenchCommand(args);
        if (command == "compare") return runCompareCommand(args);
        if (command == "techniques") {
            std::fputs(shadowlab::shadow::describeTechniques().c_str(), stdout);
            return 0;
        }
        if (command == "devices") {
            for (const std::string& name : shadowlab::gpu::Device::listDevices())
                std::printf("%s\n", name.c_str());
            return 0;
        }
        std::fprintf(stderr, "shadowlab: unknown command '%s'\n%s", command.c_str(), kUsage);
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadowlab: error: %s\n", e.what());
        return 1;
    }
}

}  // namespace shadowlab::app
