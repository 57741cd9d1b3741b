// shadowlab-viewer: the side-by-side technique viewer (viewer_app.h).
//   shadowlab-viewer [--config FILE] [--scene FILE] [--ground on|off]
//                    [--frames N --screenshot FILE.png]
//                    [--script FILE] [--save-layout FILE] [--export-dir DIR] [--device NAME]
//                    [--validation]
// Every failure prints one sentence to stderr and exits non-zero.

#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "apps/viewer/viewer_app.h"
#include "apps/viewer/viewer_config.h"

namespace {

const char* kUsage =
    "usage: shadowlab-viewer [--config FILE] [--scene FILE] [--ground on|off]\n"
    "                        [--frames N --screenshot FILE.png]\n"
    "                        [--script FILE] [--save-layout FILE] [--export-dir DIR]\n"
    "                        [--device NAME] [--validation]\n";

int run(const std::vector<std::string>& args) {
    using namespace shadowlab::viewer;
    ViewerOptions opt;
    std::string scene;
    std::optional<shadowlab::scene::GroundChoice> ground;
    bool haveConfig = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
            return args[++i];
        };
        if (a == "--config") {
            opt.configPath = value();
            opt.config = readViewerConfig(opt.configPath);
            haveConfig = true;
        } else if (a == "--scene") {
            scene = value();
        } else if (a == "--ground") {
            const std::string v = value();
            ground = shadowlab::scene::parseGroundChoice(v);
            if (!ground) throw std::invalid_argument("--ground expects on or off, got '" + v + "'");
        } else if (a == "--frames") {
            const std::string v = value();
            size_t used = 0;
            int n = 0;
            try {
                n = std::stoi(v, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != v.size() || n < 1)
                throw std::invalid_argument("--frames expects a positive integer, got '" + v + "'");
            opt.frames = n;
        } else if (a == "--script") {
            opt.script = readScript(value());
        } else if (a == "--screenshot") {
            opt.screenshot = value();
        } else if (a == "--export-dir") {
            opt.exportDir = value();
        } else if (a == "--save-layout") {
            opt.configPath = value();
        } else if (a == "--device") {
            opt.deviceName = value();
        } else if (a == "--validation") {
            opt.validation = true;
        } else if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else {
            throw std::invalid_argument("unknown option '" + a + "'");
        }
    }
    if (!opt.screenshot.empty() && opt.frames == 0)
        throw std::invalid_argument("--screenshot needs --frames N");
    if (!haveConfig) {
        opt.config.panes = {defaultPane(0), defaultPane(1)};
    }
    if (!scene.empty()) opt.config.scene = scene;
    if (ground) opt.config.ground = *ground;
    if (opt.configPath.empty()) opt.configPath = "viewer_layout.json";
    const uint32_t errors = runViewer(opt);
    if (errors > 0) {
        std::fprintf(stderr, "shadowlab-viewer: %u validation error(s)\n", errors);
        return 1;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadowlab-viewer: error: %s\n", e.what());
        return 1;
    }
}
