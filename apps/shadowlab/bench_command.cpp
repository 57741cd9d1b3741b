#include "apps/shadowlab/bench_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/compare/cost_model.h"
#include "apps/shadowlab/sample_floor.h"
#include "apps/shadowlab/scene_setup.h"
#include "framework/gpu/device.h"
#include "framework/metrics/atomic_file.h"
#include "framework/render/light_depth_pass.h"
#include "framework/render/readback.h"
#include "framework/render/shade_pass.h"
#include "framework/shadow/measure.h"
#include "framework/shadow/registry.h"
#include "framework/view/light_space.h"

namespace shadowlab::app {

namespace {

// The floors a light-space technique cannot go below: every triangle rasterised once, depth
// only, at the same grid, with the light fitted to the scene bounds (`floor.lightdepth`, the
// floor's time); and every sample's position and normal read once (`samplefloor.read`, shown
// beside it: the floor of a technique's per-sample passes).
class DepthFloor final : public shadow::ShadowTechnique {
  public:
    DepthFloor(gpu::Device& device, uint32_t resolution)
        : m_pass(device),
          m_samples(device),
          m_countsHost(device, 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback) {
        m_options.resolution = resolution;
    }
    shadow::TechniqueOutput addPasses(shadow::FrameContext& ctx) override {
        scene::Bounds local = ctx.scene.scene().bounds();
        view::Box box;
        box.extend(local.min + ctx.view.sceneOffset);
        box.extend(local.max + ctx.view.sceneOffset);
        view::LightSpace ls = view::fitLight(ctx.view.light, ctx.view.camera.position, box);
        graph::ImageHandle depth = m_pass.add(ctx.graph, ctx.scene, ctx.sceneBuffers, ls.viewProj,
                                              ctx.view.sceneOffset, m_options, "floor.lightdepth");
        ctx.graph.requestOutput(depth);  // nothing reads it; keep the pass from being culled
        render::addBufferReadback(
            ctx.graph, m_samples.add(ctx.graph, ctx.gbuffer, kSampleFloorPass), m_countsHost);
        return {render::addConstantVisibility(ctx.graph, ctx.view.width, ctx.view.height, 1.0f),
                {}};
    }

    // The pixels the sample floor found covered: what it read is what a technique reads.
    std::map<std::string, double> counters() const override {
        uint32_t counts[2] = {0, 0};
        m_countsHost.download(counts, sizeof counts);
        return {{"samplefloor_covered", double(counts[0])}};
    }

    static constexpr const char* kSampleFloorPass = "samplefloor.read";

  private:
    render::LightDepthPass m_pass;
    render::LightDepthOptions m_options;
    SampleFloorPass m_samples;
    gpu::Buffer m_countsHost;
};

struct Config {
    std::string label;  // "base", "izb.cull=false", "floor"
    std::vector<std::string> sets;
    std::string sweepValue;
    bool floor = false;
};

std::string joinPasses(const shadow::Measurement& m) {
    std::ostringstream s;
    bool first = true;
    for (const shadow::MeasuredPass& p : m.passes) {
        if (!p.technique) continue;
        s << (first ? "" : ", ") << p.name << " " << std::fixed;
        s.precision(1);
        s << p.medianMs;
        first = false;
    }
    return s.str();
}

nlohmann::json toJson(const shadow::Measurement& m) {
    nlohmann::json passes = nlohmann::json::array();
    for (const shadow::MeasuredPass& p : m.passes) {
        passes.push_back({{"name", p.name},
                          {"median_ms", p.medianMs},
                          {"min_ms", p.minMs},
                          {"max_ms", p.maxMs},
                          {"technique", p.technique}});
    }
    nlohmann::json counters = nlohmann::json::object();
    for (const auto& [k, v] : m.last.counters) counters[k] = v;
    return {{"technique_ms", m.techniqueMs},
            {"total_ms", m.totalMs},
            {"passes", passes},
            {"counters", counters},
            {"memory_bytes", m.last.techniqueBytes}};
}

// Validates every configuration's parameters before anything runs.
std::vector<Config> makeConfigs(const BenchOptions& opt) {
    std::vector<std::string> values = opt.sweepValues;
    if (opt.sweepParam.empty()) values = {""};
    if (values.empty()) throw std::invalid_argument("--sweep " + opt.sweepParam + " has no values");
    const std::string ablateAt = opt.ablateAt.empty() ? values.front() : opt.ablateAt;
    if (!opt.ablations.empty() && std::find(values.begin(), values.end(), ablateAt) == values.end())
        throw std::invalid_argument("--ablate-at " + ablateAt + " is not one of the sweep values");
    std::vector<Config> configs;
    for (const std::string& v : values) {
        std::vector<std::string> base = opt.sets;
        if (!opt.sweepParam.empty()) base.push_back(opt.sweepParam + "=" + v);
        configs.push_back({"base", base, v});
        if (v == ablateAt) {
            for (const std::string& a : opt.ablations) {
                std::vector<std::string> sets = base;
                sets.push_back(a);
                configs.push_back({a, sets, v});
            }
        }
        if (opt.floor) configs.push_back({"floor", {}, v, true});
    }
    for (const Config& c : configs) {
        shadow::ParamSet p = shadow::Registry::instance().defaults(opt.technique);
        for (const std::string& s : c.sets) p.assign(s);
        if (!c.floor) shadow::Registry::instance().check(p);
    }
    return configs;
}

// The cost model over the bench's runs (floors and failures left out): one fit of the
// technique's time and one per pass, on compare::kCostFeatures.
nlohmann::json fitBenchCost(const nlohmann::json& runs) {
    const std::vector<std::string> features(compare::kCostFeatures.begin(),
                                            compare::kCostFeatures.end());
    // Per pass (and "technique"): the rows of the runs that have it, and its times. A run
    // without a pass (a hot-spot pass in a one-grid run) is left out of that pass's fit.
    struct Samples {
        std::vector<std::vector<double>> rows;
        std::vector<double> ms;
    };
    std::map<std::string, Samples> perPass;
    std::vector<std::string> passOrder = {"technique"};
    for (const nlohmann::json& r : runs) {
        if (r.value("failed", false) || r.value("configuration", "") == "floor") continue;
        const nlohmann::json& c = r["counters"];
        if (!std::all_of(features.begin(), features.end(),
                         [&](const std::string& f) { return c.contains(f); }))
            continue;
        std::vector<double> row;
        for (const std::string& f : features) row.push_back(c[f].get<double>());
        perPass["technique"].rows.push_back(row);
        perPass["technique"].ms.push_back(r["technique_ms"].get<double>());
        for (const nlohmann::json& p : r["passes"]) {
            if (!p.value("technique", false)) continue;
            const std::string name = p["name"];
            if (!perPass.count(name)) passOrder.push_back(name);
            perPass[name].rows.push_back(row);
            perPass[name].ms.push_back(p["median_ms"].get<double>());
        }
    }
    nlohmann::json fits = nlohmann::json::array();
    for (const std::string& pass : passOrder) {
        const Samples& s = perPass[pass];
        const compare::CostFit fit = compare::fitNonNegative(features, s.rows, s.ms);
        nlohmann::json coefficients = nlohmann::json::object();
        for (size_t k = 0; k < fit.coefficients.size(); ++k)
            coefficients[features[k]] = fit.coefficients[k];
        fits.push_back({{"pass", pass},
                        {"coefficients", coefficients},
                        {"r2", std::isfinite(fit.r2) ? nlohmann::json(fit.r2) : nlohmann::json()},
                        {"runs", fit.samples},
                        {"status", fit.status}});
    }
    return {{"features", features}, {"fits", fits}};
}

// The fit as Markdown: one row per pass, coefficients in ns per unit.
std::string costTable(const nlohmann::json& model) {
    std::ostringstream md;
    md << "\n#### Cost model: ms = sum of coefficient x counter (non-negative least squares)\n\n"
       << "| pass | runs | R^2 |";
    for (const auto& f : model["features"]) md << " " << f.get<std::string>() << " (ns) |";
    md << "\n|---|---|---|";
    for (size_t k = 0; k < model["features"].size(); ++k) md << "---|";
    md << "\n";
    for (const nlohmann::json& fit : model["fits"]) {
        md << "| " << fit["pass"].get<std::string>() << " | " << fit["runs"].get<size_t>() << " | ";
        if (!fit["status"].get<std::string>().empty()) {
            md << fit["status"].get<std::string>() << " |\n";
            continue;
        }
        char r2[32];
        std::snprintf(r2, sizeof r2, "%.3f", fit["r2"].is_null() ? NAN : fit["r2"].get<double>());
        md << r2 << " |";
        for (const auto& f : model["features"]) {
            char v[32];
            std::snprintf(v, sizeof v, " %.4g |",
                          fit["coefficients"][f.get<std::string>()].get<double>() * 1e6);
            md << v;
        }
        md << "\n";
    }
    return md.str();
}

}  // namespace

// The technique named, else the one the qualified parameters given (--set, --sweep, --ablate)
// belong to, which must be one.
BenchOptions withTechnique(BenchOptions opt) {
    if (!opt.technique.empty()) return opt;
    std::vector<std::string> names = opt.sets;
    names.insert(names.end(), opt.ablations.begin(), opt.ablations.end());
    if (!opt.sweepParam.empty()) names.push_back(opt.sweepParam);
    for (const std::string& n : names) {
        const std::string technique = n.substr(0, n.find('.'));
        if (n.find('.') == std::string::npos) continue;  // ParamSet::assign says what is wrong
        if (opt.technique.empty()) opt.technique = technique;
        if (technique != opt.technique)
            throw std::invalid_argument(
                "bench times one technique, but the parameters given name " + opt.technique +
                " and " + technique + ": give --technique NAME");
    }
    if (opt.technique.empty()) {
        std::string known;
        for (const shadow::TechniqueInfo* info : shadow::Registry::instance().all())
            known += (known.empty() ? "" : ", ") + info->name;
        throw std::invalid_argument("bench needs a technique: give --technique NAME (" + known +
                                    ") or a parameter of one (--sweep TECHNIQUE.PARAM=V1,V2)");
    }
    return opt;
}

namespace {

// The floor rasterises at the technique's light-space grid, which its declared "grid" counter
// reports: a technique without one (the reference) is refused here, not after its first run.
void checkFloor(const BenchOptions& opt) {
    if (!opt.floor) return;
    const shadow::TechniqueInfo& info = shadow::Registry::instance().get(opt.technique);
    const bool grid = std::any_of(info.outputs.begin(), info.outputs.end(), [](const auto& o) {
        return o.kind == shadow::OutputDecl::Kind::Counter && o.matches("grid");
    });
    if (!grid)
        throw std::invalid_argument(
            "--floor needs a technique with a light-space grid (a 'grid' "
            "counter); '" +
            opt.technique + "' has none");
}

// Everything the options alone decide, with the technique resolved: the configurations.
std::vector<Config> planBench(const BenchOptions& opt) {
    if (opt.frames < 1) throw std::invalid_argument("--frames must be at least 1");
    if (opt.out.empty()) throw std::invalid_argument("the results file name is empty");
    for (auto [w, h] : opt.sizes)
        if (w == 0 || h == 0 || w > 16384 || h > 16384)
            throw std::invalid_argument("image size " + std::to_string(w) + "x" +
                                        std::to_string(h) + " is outside 1..16384");
    std::vector<Config> configs = makeConfigs(opt);
    checkFloor(opt);
    return configs;
}

}  // namespace

void checkBenchOptions(const BenchOptions& options) {
    planBench(withTechnique(options));
}

void runBench(const BenchOptions& options) {
    const BenchOptions opt = withTechnique(options);
    const std::vector<Config> configs = planBench(opt);
    // Before any GPU work (the results file is written after each configuration).
    metrics::requireWritableFolder(std::filesystem::absolute(opt.out).parent_path(),
                                   "results file's folder");
    std::vector<std::filesystem::path> scenes = opt.scenes;
    if (scenes.empty()) scenes.push_back("default");
    auto sizes = opt.sizes;
    if (sizes.empty()) sizes.push_back({1280, 720});

    gpu::Device device({opt.validation, opt.deviceName});
    nlohmann::json doc = {{"device", device.info().name},   {"driver", device.info().driver},
                          {"technique", opt.technique},     {"frames", opt.frames},
                          {"warmup", opt.warmup},           {"complete", false},
                          {"runs", nlohmann::json::array()}};
    std::printf("device: %s (%s)\n", device.info().name.c_str(), device.info().driver.c_str());
    std::string markdown;
    int failed = 0;
    std::string firstError;
    for (const std::filesystem::path& path : scenes) {
        for (auto [w, h] : sizes) {
            SceneSetup setup = loadSceneSetup(path, float(w) / float(h), {opt.ground});
            render::GpuScene gpuScene(device, setup.scene);
            shadow::FrameRunner runner(device, gpuScene, w, h);
            render::FrameView view =
                render::FrameView::make(setup.camera, setup.light, setup.scene.origin, w, h);
            std::ostringstream md;
            md << "\n#### " << setup.scene.name << " (" << setup.scene.triangleCount()
               << " triangles), " << w << "x" << h << "\n\n"
               << "| " << (opt.sweepParam.empty() ? "-" : opt.sweepParam)
               << " | configuration | technique ms | ratio to base | passes (median ms) |\n"
               << "|---|---|---|---|---|\n";
            double baseMs = 0.0, lastGrid = 0.0;
            for (const Config& c : configs) {
                std::printf("%s %ux%u %s %s ...\n", setup.scene.name.c_str(), w, h,
                            c.sweepValue.c_str(), c.label.c_str());
                std::fflush(stdout);
                shadow::Measurement m;
                std::map<std::string, double> work;
                // A configuration the device or the technique refuses (too much memory, a
                // missing feature) is recorded as failed with its reason; the others go on.
                try {
                    if (c.floor && lastGrid <= 0.0)
                        throw std::runtime_error("the floor needs the base run's grid");
                    std::unique_ptr<shadow::ShadowTechnique> technique;
                    if (c.floor) {
                        technique = std::make_unique<DepthFloor>(device, uint32_t(lastGrid));
                    } else {
                        shadow::ParamSet p = shadow::Registry::instance().defaults(opt.technique);
                        for (const std::string& s : c.sets) p.assign(s);
                        technique =
                            shadow::Registry::instance().get(opt.technique).create(device, p);
                    }
                    m = shadow::measureFrames(runner, view, technique.get(), opt.warmup, opt.frames,
                                              {});
                    if (opt.fitCost && !c.floor) {
                        shadow::ParamSet p = shadow::Registry::instance().defaults(opt.technique);
                        for (const std::string& s : c.sets) p.assign(s);
                        technique.reset();  // one instance's memory at a time
                        work = shadow::measureWorkCounters(device, runner, view, opt.technique, p);
                    }
                } catch (const std::exception& e) {
                    ++failed;
                    if (firstError.empty()) firstError = e.what();
                    std::fprintf(stderr, "shadowlab: %s %s failed: %s\n", c.sweepValue.c_str(),
                                 c.label.c_str(), e.what());
                    nlohmann::json run = {{"scene", setup.scene.name},
                                          {"scene_path", path.string()},
                                          {"width", w},
                                          {"height", h},
                                          {"sweep_value", c.sweepValue},
                                          {"configuration", c.label},
                                          {"sets", c.sets},
                                          {"failed", true},
                                          {"error", e.what()}};
                    doc["runs"].push_back(run);
                    metrics::writeTextFileAtomic(opt.out, doc.dump(2) + "\n");
                    if (c.label == "base") baseMs = lastGrid = 0.0;
                    md << "| " << c.sweepValue << " | " << c.label << " | failed: " << e.what()
                       << " | - | - |\n";
                    continue;
                }
                if (c.floor) {  // the raster alone, not the constant visibility it returns
                    m.techniqueMs = 0.0;
                    for (const shadow::MeasuredPass& p : m.passes)
                        if (p.name.rfind("floor.", 0) == 0) m.techniqueMs += p.medianMs;
                }
                if (c.label == "base") {
                    baseMs = m.techniqueMs;
                    auto grid = m.last.counters.find("grid");
                    lastGrid = grid == m.last.counters.end() ? 0.0 : grid->second;
                    if (opt.floor && lastGrid <= 0.0) {
                        throw std::runtime_error("--floor needs a technique with a 'grid' counter");
                    }
                }
                nlohmann::json run = toJson(m);
                for (const auto& [k, v] : work) run["counters"][k] = v;
                run["scene"] = setup.scene.name;
                run["scene_path"] = path.string();
                run["triangles"] = setup.scene.triangleCount();
                run["width"] = w;
                run["height"] = h;
                run["sweep_value"] = c.sweepValue;
                run["configuration"] = c.label;
                run["sets"] = c.sets;
                doc["runs"].push_back(run);
                metrics::writeTextFileAtomic(opt.out, doc.dump(2) + "\n");
                // Ablations: time with the change / time without (> 1: the optimisation it
                // switches off saves time). Floor: how many floors the base configuration costs.
                char ratio[64];
                if (!(baseMs > 0.0))
                    std::snprintf(ratio, sizeof ratio, "-");  // the base run failed
                else if (c.floor)
                    std::snprintf(ratio, sizeof ratio, "base = %.2fx floor",
                                  baseMs / m.techniqueMs);
                else
                    std::snprintf(ratio, sizeof ratio, "%.2f", m.techniqueMs / baseMs);
                char line[1024];
                std::snprintf(line, sizeof line, "| %s | %s | %.1f | %s | %s |\n",
                              c.sweepValue.c_str(), c.label.c_str(), m.techniqueMs, ratio,
                              joinPasses(m).c_str());
                md << line;
            }
            markdown += md.str();
        }
    }
    if (opt.fitCost) {
        doc["cost_model"] = fitBenchCost(doc["runs"]);
        markdown += costTable(doc["cost_model"]);
    }
    doc["complete"] = true;
    doc["failed"] = failed;
    metrics::writeTextFileAtomic(opt.out, doc.dump(2) + "\n");
    std::printf("%s\nwrote %s\n", markdown.c_str(), opt.out.c_str());
    if (failed > 0) {
        throw std::runtime_error(std::to_string(failed) + " configuration(s) failed (recorded in " +
                                 opt.out.string() + "), the first: " + firstError);
    }
}

}  // namespace shadowlab::app
