#include "apps/shadowlab/compare_command.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "apps/compare/compare_runner.h"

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

}  // namespace

int runCompareCommand(const std::vector<std::string>& args) {
    compare::CompareOptions opt;
    opt.command = quoted(args);
    std::vector<std::filesystem::path> merge;
    bool merging = false, outGiven = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0)
                throw std::invalid_argument(a + " needs a value");
            return args[++i];
        };
        if (a == "--sweep") {
            opt.sweepFile = value();
        } else if (a == "--scene") {
            opt.scenes.push_back(value());
        } else if (a == "--size") {
            const std::string text = value();
            unsigned w = 0, h = 0;
            char tail = 0;
            if (std::sscanf(text.c_str(), "%ux%u%c", &w, &h, &tail) != 2 || w == 0 || h == 0 ||
                w > 16384 || h > 16384)
                throw std::invalid_argument("--size expects WxH with both in 1..16384, got '" +
                                            text + "'");
            opt.sizes.push_back({w, h});
        } else if (a == "--retry-failed") {
            opt.retryFailed = true;
        } else if (a == "--out") {
            opt.out = value();
            outGiven = true;
        } else if (a == "--shard") {
            opt.shard = value();
        } else if (a == "--device") {
            opt.deviceName = value();
        } else if (a == "--validation") {
            opt.validation = true;
        } else if (a == "--png-plots") {
            opt.pngPlots = true;
        } else if (a == "--merge") {
            merging = true;
            while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0)
                merge.push_back(args[++i]);
            if (merge.empty()) throw std::invalid_argument("--merge needs the shard directories");
        } else {
            throw std::invalid_argument("unknown option '" + a + "' for compare");
        }
    }
    compare::CompareSummary s;
    if (merging) {
        if (!outGiven) throw std::invalid_argument("--merge needs --out DIR for the joined report");
        if (!opt.sweepFile.empty() || !opt.shard.empty() || !opt.scenes.empty() ||
            !opt.sizes.empty() || opt.retryFailed)
            throw std::invalid_argument(
                "--merge takes shard directories and --out only, no sweep, scene, size, shard "
                "or retry options");
        s = compare::runMerge(merge, opt.out, opt.command, opt.pngPlots);
    } else {
        s = compare::runCompare(opt);
    }
    if (!s.deviceLost.empty()) {
        std::fprintf(stderr,
                     "shadowlab: the device was lost (%s); the %zu run(s) measured before are "
                     "kept in %s, and the same command resumes the rest\n",
                     s.deviceLost.c_str(), s.measured, opt.out.c_str());
        return 1;
    }
    if (s.failed > 0) {
        std::fprintf(stderr, "shadowlab: %zu run(s) failed; the report lists each with its error\n",
                     s.failed);
        return 1;
    }
    return 0;
}

}  // namespace shadowlab::app
