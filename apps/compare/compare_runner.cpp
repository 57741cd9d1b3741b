#include "apps/compare/compare_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "apps/compare/report.h"
#include "apps/compare/run_images.h"
#include "apps/compare/run_store.h"
#include "apps/compare/sequence_runner.h"
#include "apps/compare/video.h"
#include "apps/shadowlab/scene_setup.h"
#include "framework/gpu/device.h"
#include "framework/gpu/vk_check.h"
#include "framework/metrics/data_picture.h"
#include "framework/metrics/flip.h"
#include "framework/metrics/image_io.h"
#include "framework/shadow/measure.h"
#include "framework/shadow/registry.h"

#ifndef SHADOWLAB_BUILD_ID
#define SHADOWLAB_BUILD_ID "unknown build"
#endif

namespace shadowlab::compare {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr uint32_t kInsetScale = 3;
// The shadow-only truth: the same-samples reference at this many samples per pixel, averaged
// per pixel (visibility over the pixel's footprint on the visible surface, without the
// truth's antialiasing of the geometry's own silhouettes).
constexpr int kShadowTruthSpp = 32;
// The flicker heat map saturates where a pixel flipped there and back (two full changes more
// than the reference's over the sequence).
constexpr float kFlickerSaturate = 2.0f;

std::string utcNow() {
    std::time_t t = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return text;
}

std::string clock(double seconds) {
    const long s = long(seconds + 0.5);
    char text[32];
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    return text;
}

// One view on the device: the scene, its frame runner and the references every run of the view
// is compared with (traced once; the disk cache keeps them between calls).
struct ViewContext {
    ViewContext(gpu::Device& device, const ViewSpec& spec, int truthRays, const Ffmpeg* ffmpeg)
        : ffmpeg(ffmpeg),
          setup(app::loadSceneSetup(spec.scene, float(spec.width) / float(spec.height),
                                    {spec.ground, std::max(spec.width, spec.height)})),
          gpuScene(device, setup.scene),
          runner(device, gpuScene, spec.width, spec.height),
          view(render::FrameView::make(setup.camera, setup.light, setup.scene.origin, spec.width,
                                       spec.height)) {
        if (spec.sequence.frames > 0)
            sequence = std::make_unique<SequenceContext>(device, setup, runner, spec, truthRays);
    }
    const Ffmpeg* ffmpeg;  // encodes a sequence's videos; set when the plan has sequences
    app::SceneSetup setup;
    render::GpuScene gpuScene;
    shadow::FrameRunner runner;
    render::FrameView view;
    metrics::ImageF truth, lit;
    metrics::PixelMask valid;
    metrics::PixelMask truthEdges;  // edgeMask(truth): the FLIP means' edge / interior split
    std::optional<metrics::FlipReference> flipTruth;  // the truth's lit image, for every run
    std::map<int, metrics::ImageF> same;              // by samples per pixel
    json referenceMs = json::object();
    std::unique_ptr<SequenceContext> sequence;  // a view in motion
    std::string truthVideo;                     // its truth's lit frames, once encoded
};

shadow::FrameResult runReference(gpu::Device& device, ViewContext& v,
                                 const std::vector<std::string>& sets,
                                 const shadow::FrameOutputs& outputs, double& hostMs) {
    shadow::ParamSet p = shadow::Registry::instance().defaults(shadow::kJudgeTechnique);
    for (const std::string& s : sets) p.assign(s);
    auto t = shadow::Registry::instance().get(shadow::kJudgeTechnique).create(device, p);
    shadow::FrameResult r = v.runner.run(v.view, t.get(), outputs);
    auto c = r.counters.find("cache_hit");
    hostMs = c != r.counters.end() && c->second > 0.0 ? 0.0 : r.counters["host_ms"];
    return r;
}

void traceTruth(gpu::Device& device, ViewContext& v, int rays) {
    shadow::FrameOutputs out;
    out.lit = out.visibility = out.gbuffer = true;
    double ms = 0.0;
    shadow::FrameResult r = runReference(
        device, v, {"reference.mode=truth", "reference.rays=" + std::to_string(rays)}, out, ms);
    v.referenceMs["truth"] = ms;
    v.truth = std::move(r.visibility);
    v.lit = std::move(r.lit);
    // Background pixels (view depth 0) are trivially lit: left out of every metric.
    v.valid.assign(v.truth.pixelCount(), 0);
    for (size_t i = 0; i < v.valid.size(); ++i) v.valid[i] = r.gbuffer.data[i * 8 + 3] > 0.0f;
    v.truthEdges = metrics::edgeMask(v.truth);
    v.flipTruth.emplace(v.lit);
}

const metrics::ImageF& sameSamples(gpu::Device& device, ViewContext& v, int spp) {
    auto it = v.same.find(spp);
    if (it != v.same.end()) return it->second;
    shadow::FrameOutputs out;
    out.visibility = true;
    double ms = 0.0;
    shadow::FrameResult r = runReference(
        device, v, {"reference.mode=same-samples", "reference.spp=" + std::to_string(spp)}, out,
        ms);
    v.referenceMs[spp == 1 ? "same" : "same" + std::to_string(spp)] = ms;
    return v.same[spp] = std::move(r.visibility);
}

json viewRecord(const ViewSpec& spec, ViewContext& v, const fs::path& dir) {
    const std::string lit = "images/" + spec.id + "_lit.png";
    const std::string truth = "images/" + spec.id + "_truth.png";
    metrics::writePng8(dir / lit, v.lit);
    metrics::writePng8(dir / truth, v.truth);
    json rec = {{"id", spec.id},
                {"scene", v.setup.scene.name},
                {"view", spec.scene == "default" ? "default" : spec.scene.stem().string()},
                {"scene_path", spec.scene.string()},
                {"triangles", v.setup.scene.triangleCount()},
                {"width", spec.width},
                {"height", spec.height},
                {"reference_ms", v.referenceMs},
                {"images", {{"lit", lit}, {"truth", truth}}}};
    if (spec.sequence.frames > 0) {
        rec["sequence"] = {{"frames", spec.sequence.frames},
                           {"fps", spec.sequence.fps},
                           {"sun_degrees_per_second", spec.sequence.sunDegreesPerSecond}};
        if (v.truthVideo.empty()) {
            const std::string path = "images/" + spec.id + "_truth.webm";
            v.ffmpeg->encode(v.sequence->truthVideo(), dir / path);
            v.truthVideo = path;
        }
        rec["videos"] = {{"truth", v.truthVideo}};
    }
    return rec;
}

json baseRecord(const RunSpec& r, const Plan& plan) {
    json swept = json::object();
    for (const auto& [k, v] : r.swept) swept[k] = v;
    json rec = {{"id", r.id},
                {"index", r.index},
                {"view", plan.views[r.view].id},
                {"configuration", r.configuration},
                {"technique", r.technique},
                {"label", r.label},
                {"params", r.params},
                {"swept", swept},
                {"failed", false}};
    if (!r.dualityWith.empty()) rec["duality_with"] = r.dualityWith;
    if (r.debug) rec["debug"] = true;
    return rec;
}

json timingOf(const shadow::Measurement& m) {
    json passes = json::array();
    for (const shadow::MeasuredPass& p : m.passes) {
        if (!p.technique) continue;
        passes.push_back({{"name", p.name},
                          {"median_ms", p.medianMs},
                          {"min_ms", p.minMs},
                          {"max_ms", p.maxMs}});
    }
    const auto& t = m.techniqueFrameMs;
    return {{"technique_ms", shadow::median(t)},
            {"technique_min_ms", *std::min_element(t.begin(), t.end())},
            {"technique_max_ms", *std::max_element(t.begin(), t.end())},
            {"frame_ms", shadow::median(m.frameMs)},
            {"passes", passes}};
}

// {"all": {"mean", "pixels"}, "edge": ..., "interior": ...}, split like error_truth.
json flipJson(const metrics::FlipMeans& m) {
    return {{"all", {{"mean", m.all}, {"pixels", m.pixels}}},
            {"edge", {{"mean", m.edge}, {"pixels", m.edgePixels}}},
            {"interior", {{"mean", m.interior}, {"pixels", m.interiorPixels}}}};
}

// Measures one run and writes its images; the record is complete when this returns.
json measureRun(gpu::Device& device, ViewContext& v, const RunSpec& spec, const Plan& plan,
                const fs::path& dir) {
    json rec = baseRecord(spec, plan);
    shadow::ParamSet p = shadow::Registry::instance().defaults(spec.technique);
    for (const std::string& a : spec.assignments()) p.assign(a);
    shadow::Registry::instance().check(p);  // a refused combination costs no GPU work
    auto technique = shadow::Registry::instance().get(spec.technique).create(device, p);
    shadow::FrameOutputs out;
    out.lit = out.visibility = out.debug = true;
    shadow::Measurement m = shadow::measureFrames(v.runner, v.view, technique.get(),
                                                  plan.sweep.warmup, plan.sweep.frames, out);
    const metrics::ImageF& vis = m.last.visibility;
    const int spp = technique->samplesPerPixel();
    const metrics::ImageF& same = sameSamples(device, v, spp);
    rec["samples_per_pixel"] = spp;
    rec["timing"] = timingOf(m);
    rec["error_same"] = metrics::toJson(metrics::compareVisibility(vis, same, &v.valid));
    rec["error_truth"] = metrics::toJson(metrics::compareVisibility(vis, v.truth, &v.valid));
    rec["error_shadow"] = metrics::toJson(
        metrics::compareVisibility(vis, sameSamples(device, v, kShadowTruthSpp), &v.valid));
    const metrics::ImageF flip = v.flipTruth->map(m.last.lit);
    rec["flip"] = flipJson(metrics::flipMeans(flip, v.truthEdges, &v.valid));
    json counters = json::object();
    for (const auto& [k, c] : m.last.counters) counters[k] = c;
    // Exact work counters (a technique's `work` parameter) from untimed frames of their own.
    for (const auto& [k, c] :
         shadow::measureWorkCounters(device, v.runner, v.view, spec.technique, p))
        counters[k] = c;
    rec["counters"] = counters;
    rec["memory_bytes"] = m.last.techniqueBytes;
    const std::string stem = "images/" + spec.id + "_";
    json images = json::object(), data = json::object();
    auto put = [&](const std::string& key, const metrics::ImageF& image) {
        metrics::writePng8(dir / (stem + key + ".png"), image);
        images[key] = stem + key + ".png";
    };
    // The same instance plays the sequence: what it keeps between frames counts.
    if (v.sequence) {
        const double fps = plan.views[spec.view].sequence.fps;
        SequencePictures pictures{
            {v.view.width, v.view.height, fps}, {v.view.width, v.view.height, fps}, {}};
        rec["error_sequence"] =
            v.sequence->measure(technique.get(), spp, plan.sweep.warmup, &pictures);
        v.ffmpeg->encode(pictures.lit, dir / (stem + "lit.webm"));
        v.ffmpeg->encode(pictures.error, dir / (stem + "error.webm"));
        rec["videos"] = {{"lit", stem + "lit.webm"}, {"error", stem + "error.webm"}};
        put("flicker", heatMap(pictures.flicker, kFlickerSaturate));
    }
    const metrics::ImageF error = signedErrorImage(vis, v.truth, v.valid);
    const Window win = worstEdgeWindow(vis, v.truth, v.valid,
                                       std::max(16u, std::min(v.view.width, v.view.height) / 5));
    put("lit", m.last.lit);
    // Transparent where nothing was drawn (metrics/data_picture.h), apart from every value.
    const metrics::ImageF visPicture = metrics::visibilityWithAlpha(vis, v.valid);
    put("visibility", visPicture);
    put("error", error);
    put("inset_lit", enlargedCrop(m.last.lit, win, kInsetScale));
    put("inset_visibility", enlargedCrop(visPicture, win, kInsetScale));
    put("inset_error", enlargedCrop(error, win, kInsetScale));
    put("flip", heatMap(flip, 1.0f));
    for (const auto& [name, image] : m.last.debugImages) {
        const bool framed = image.pixelCount() == v.valid.size() &&
                            shadow::debugImagePerPixel(spec.technique, name);
        put("debug_" + name,
            metrics::colourMapped(image,
                                  framed ? v.valid : metrics::PixelMask(image.pixelCount(), 1)));
        if (name == "pixel_list_length" || name == "texel_density") {
            metrics::writeExr(dir / (stem + name + ".exr"), image, {name});
            data[name] = stem + name + ".exr";
        }
        // The cost-duality plot's x: eye samples per shadow texel, over the pixels a map
        // texel serves (density > 0).
        if (name == "texel_density") {
            double sum = 0.0, pixels = 0.0;
            for (float d : image.data)
                if (d > 0.0f) sum += d, pixels += 1.0;
            rec["counters"]["mean_texel_density"] = pixels > 0.0 ? sum / pixels : 0.0;
        }
    }
    rec["images"] = images;
    rec["inset"] = {{"x", win.x}, {"y", win.y}, {"size", win.size}};
    if (!data.empty()) rec["data"] = data;
    return rec;
}

json failedRecord(const RunSpec& spec, const Plan& plan, const std::string& error) {
    json rec = baseRecord(spec, plan);
    rec["failed"] = true;
    rec["error"] = error;
    return rec;
}

void printRun(size_t k, size_t n, const ViewSpec& view, const json& rec, double elapsed,
              double eta) {
    char result[160];
    if (rec["failed"])
        std::snprintf(result, sizeof result, "FAILED: %s", rec["error"].get<std::string>().c_str());
    else
        std::snprintf(result, sizeof result, "%.2f ms, truth MAE %.5f",
                      rec["timing"]["technique_ms"].get<double>(),
                      rec["error_truth"]["all"]["mae"].get<double>());
    std::printf("[%zu/%zu] %s %s %ux%u %s: %s | elapsed %s, about %s left\n", k, n, view.id.c_str(),
                view.scene.filename().c_str(), view.width, view.height,
                rec["label"].get<std::string>().c_str(), result, clock(elapsed).c_str(),
                clock(eta).c_str());
    std::fflush(stdout);
}

}  // namespace

CompareSummary runCompare(const CompareOptions& opt) {
    Sweep sweep = opt.sweepFile.empty() ? defaultSweep() : readSweepFile(opt.sweepFile);
    if (!opt.scenes.empty()) {
        sweep.scenes.clear();
        for (const fs::path& p : opt.scenes) {
            if (p != "default" && !fs::is_regular_file(p))
                throw std::invalid_argument("scene file '" + p.string() + "' does not exist.");
            sweep.scenes.push_back({p, {}});
        }
    }
    if (opt.ground != scene::GroundChoice::SceneDefault)
        for (Sweep::Scene& s : sweep.scenes) s.ground = opt.ground;
    if (!opt.sizes.empty()) {
        sweep.sizes = opt.sizes;
        for (Sweep::Scene& s : sweep.scenes) s.sizes.clear();
    }
    const Plan plan = expandSweep(sweep);
    // A sequence's videos need ffmpeg: refused before any GPU work when it is missing.
    std::optional<Ffmpeg> ffmpeg;
    if (std::any_of(plan.views.begin(), plan.views.end(),
                    [](const ViewSpec& v) { return v.sequence.frames > 0; }))
        ffmpeg.emplace();
    const std::pair<size_t, size_t> shard =
        opt.shard.empty() ? std::pair<size_t, size_t>{1, 1} : parseShard(opt.shard);
    gpu::DeviceOptions deviceOptions;
    deviceOptions.validation = opt.validation;
    deviceOptions.deviceName = opt.deviceName;
    gpu::Device device(deviceOptions);
    json header = {{"device", device.info().name}, {"driver", device.info().driver},
                   {"build", SHADOWLAB_BUILD_ID},  {"date", utcNow()},
                   {"command", opt.command},       {"sweep", plan.sweep.source},
                   {"sweep_hash", plan.hash},      {"frames", plan.sweep.frames},
                   {"warmup", plan.sweep.warmup},  {"truth_rays", plan.sweep.truthRays}};
    if (shard.second > 1) header["shard"] = opt.shard;
    RunStore store(opt.out, plan, header, shard);

    std::vector<const RunSpec*> pending;
    for (const RunSpec& r : plan.runs)
        if (store.inShard(r) &&
            (!store.hasRun(r.id) || (opt.retryFailed && store.run(r.id).value("failed", false))))
            pending.push_back(&r);
    std::printf(
        "device: %s (%s)\nsweep: %s, %zu views, %zu runs; %zu in this call (%zu already "
        "measured)\n",
        device.info().name.c_str(), device.info().driver.c_str(), plan.sweep.source.c_str(),
        plan.views.size(), store.shardTotal(), pending.size(), store.shardTotal() - pending.size());
    std::fflush(stdout);
    store.writeResults();

    const Clock::time_point start = Clock::now();
    size_t measured = 0;
    std::string lost;  // the device-loss error, once it happened
    for (size_t vi = 0; vi < plan.views.size() && lost.empty(); ++vi) {
        std::vector<const RunSpec*> runs;
        for (const RunSpec* r : pending)
            if (r->view == vi) runs.push_back(r);
        const ViewSpec& spec = plan.views[vi];
        if (runs.empty()) continue;
        // A view that cannot be opened (a scene that fails to load, a device limit) fails its
        // runs, with the reason; the other views go on.
        std::unique_ptr<ViewContext> ctx;
        std::string viewError;
        try {
            ctx = std::make_unique<ViewContext>(device, spec, plan.sweep.truthRays,
                                                ffmpeg ? &*ffmpeg : nullptr);
            traceTruth(device, *ctx, plan.sweep.truthRays);
            sameSamples(device, *ctx, 1);
            store.putView(viewRecord(spec, *ctx, store.dir()));
        } catch (const gpu::DeviceLost& e) {
            lost = e.what();
            break;
        } catch (const std::exception& e) {
            viewError = e.what();
            store.putView({{"id", spec.id},
                           {"scene", spec.scene.stem().string()},
                           {"view", spec.scene.stem().string()},
                           {"scene_path", spec.scene.string()},
                           {"width", spec.width},
                           {"height", spec.height},
                           {"error", viewError}});
        }
        for (const RunSpec* r : runs) {
            json rec;
            if (!viewError.empty()) {
                rec = failedRecord(*r, plan, viewError);
            } else {
                try {
                    const size_t before = ctx->same.size();
                    rec = measureRun(device, *ctx, *r, plan, store.dir());
                    if (ctx->same.size() != before)  // a 32 spp reference was traced
                        store.putView(viewRecord(spec, *ctx, store.dir()));
                } catch (const gpu::DeviceLost& e) {
                    // Not this configuration's fault, and nothing after it can run: it stays
                    // pending (the same command measures it), the results so far are kept.
                    lost = e.what();
                    break;
                } catch (const std::exception& e) {
                    rec = failedRecord(*r, plan, e.what());
                }
            }
            store.putRun(rec);
            ++measured;
            const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
            printRun(store.done(), store.shardTotal(), spec, rec, elapsed,
                     elapsed / double(measured) * double(pending.size() - measured));
        }
    }
    const json doc = store.writeFinal();
    ReportOptions ro;
    ro.pngPlots = opt.pngPlots;
    ro.figures = opt.figures;
    writeReport(doc, store.dir(), ro);
    std::printf("wrote %s (%zu runs, %zu failed)\n", (store.dir() / "index.html").c_str(),
                doc["done"].get<size_t>(), doc["failed"].get<size_t>());
    return {store.shardTotal(), measured, doc["failed"].get<size_t>(), lost};
}

CompareSummary runMerge(const std::vector<fs::path>& shards, const fs::path& out,
                        const std::string& command, bool pngPlots, const fs::path& figures) {
    const json doc = mergeReports(shards, out, command);
    ReportOptions ro;
    ro.pngPlots = pngPlots;
    ro.figures = figures;
    writeReport(doc, out, ro);
    std::printf("merged %zu directories into %s (%zu of %zu runs, %zu failed)\n", shards.size(),
                (out / "index.html").c_str(), doc["done"].get<size_t>(), doc["total"].get<size_t>(),
                doc["failed"].get<size_t>());
    return {doc["total"].get<size_t>(), 0, doc["failed"].get<size_t>()};
}

}  // namespace shadowlab::compare
