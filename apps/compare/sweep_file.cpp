#include "apps/compare/sweep_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "framework/scene/load.h"
#include "framework/shadow/registry.h"
#include "generated/default_sweep.h"

#ifndef SHADOWLAB_ASSET_DIR
#define SHADOWLAB_ASSET_DIR ""
#endif

namespace shadowlab::compare {

namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void refuse(const std::string& source, const std::string& problem) {
    throw std::invalid_argument("sweep '" + source + "': " + problem + ".");
}

std::pair<uint32_t, uint32_t> parseSize(const std::string& source, const Json& j) {
    if (!j.is_string()) refuse(source, "a size must be a string \"WxH\", got " + j.dump());
    const std::string text = j.get<std::string>();
    unsigned w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%ux%u%c", &w, &h, &tail) != 2 || w == 0 || h == 0 || w > 16384 ||
        h > 16384)
        refuse(source, "size '" + text + "' is not WxH with both in 1..16384");
    return {w, h};
}

std::vector<std::pair<uint32_t, uint32_t>> parseSizes(const std::string& source, const Json& j) {
    if (!j.is_array() || j.empty()) refuse(source, "\"sizes\" must be a non-empty array");
    std::vector<std::pair<uint32_t, uint32_t>> sizes;
    for (const Json& s : j) sizes.push_back(parseSize(source, s));
    return sizes;
}

int parseCount(const std::string& source, const Json& doc, const char* key, int def, int lo,
               int hi) {
    if (!doc.contains(key)) return def;
    const Json& j = doc[key];
    if (!j.is_number_integer() || j.get<int64_t>() < lo || j.get<int64_t>() > hi)
        refuse(source, std::string("\"") + key + "\" must be an integer in " + std::to_string(lo) +
                           ".." + std::to_string(hi) + ", got " + j.dump());
    return j.get<int>();
}

void requireKeys(const std::string& source, const Json& j, const std::set<std::string>& known,
                 const std::string& where) {
    if (!j.is_object()) refuse(source, where + " must be an object");
    for (const auto& [k, v] : j.items())
        if (!known.count(k)) refuse(source, "unknown key \"" + k + "\" in " + where);
}

// {"frames": 2..600, "fps": (0, 240], "sun_degrees_per_second": finite, at most 3600}.
SequenceSpec parseSequence(const std::string& source, const Json& j) {
    if (!j.is_object()) refuse(source, "a scene's \"sequence\" must be an object, got " + j.dump());
    requireKeys(source, j, {"frames", "fps", "sun_degrees_per_second"}, "a sequence");
    if (!j.contains("frames")) refuse(source, "a sequence needs \"frames\" (2 to 600)");
    SequenceSpec s;
    const Json& frames = j["frames"];
    if (!frames.is_number_integer() || frames.get<int64_t>() < 2 || frames.get<int64_t>() > 600)
        refuse(source,
               "a sequence's \"frames\" must be an integer in 2..600, got " + frames.dump());
    s.frames = frames.get<int>();
    const auto real = [&](const char* key, double def, bool (*ok)(double), const char* range) {
        if (!j.contains(key)) return def;
        const Json& v = j[key];
        if (!v.is_number() || !std::isfinite(v.get<double>()) || !ok(v.get<double>()))
            refuse(source, std::string("a sequence's \"") + key + "\" must be " + range + ", got " +
                               v.dump());
        return v.get<double>();
    };
    s.fps = real(
        "fps", s.fps, [](double v) { return v > 0.0 && v <= 240.0; }, "a number in (0, 240]");
    s.sunDegreesPerSecond = real(
        "sun_degrees_per_second", 0.0, [](double v) { return std::fabs(v) <= 3600.0; },
        "a number in [-3600, 3600]");
    return s;
}

// The canonical text of a value (as `--set` takes it), checked against the declaration.
std::string valueText(const std::string& source, const std::string& technique,
                      const std::string& name, const Json& value) {
    const shadow::ParamSet defaults = shadow::Registry::instance().defaults(technique);
    try {
        const shadow::ParamDecl& decl = defaults.decl(name);
        return decl.valueText(decl.fromJson(value, name));
    } catch (const std::exception& e) {
        refuse(source, e.what());
    }
}

std::string qualified(const std::string& technique, const std::string& name) {
    return name.find('.') == std::string::npos ? technique + "." + name : name;
}

SweepEntry parseEntry(const std::string& source, const Json& j) {
    requireKeys(source, j, {"name", "technique", "set", "sweep", "duality", "scenes", "debug"},
                "a configuration");
    SweepEntry e;
    if (!j.contains("technique") || !j["technique"].is_string())
        refuse(source, "every configuration needs a \"technique\" string");
    e.technique = j["technique"].get<std::string>();
    try {
        shadow::Registry::instance().get(e.technique);
    } catch (const std::exception& ex) {
        refuse(source, ex.what());
    }
    e.name =
        j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : e.technique;
    if (e.name.empty() || e.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOP"
                                                   "QRSTUVWXYZ0123456789_.+-") != std::string::npos)
        refuse(source, "configuration name '" + e.name + "' is not made of [A-Za-z0-9_.+-]");
    if (j.contains("duality")) {
        if (!j["duality"].is_string() || j["duality"].get<std::string>() == e.name)
            refuse(source, "\"duality\" of '" + e.name + "' must name another configuration");
        e.duality = j["duality"].get<std::string>();
    }
    if (j.contains("debug")) {
        if (!j["debug"].is_boolean())
            refuse(source, "\"debug\" of '" + e.name + "' must be true or false");
        e.debug = j["debug"].get<bool>();
    }
    if (j.contains("set") && !j["set"].is_object())
        refuse(source, "\"set\" of '" + e.name + "' must be an object");
    return e;
}

// A configuration's "scenes": the sweep's scenes it runs on, written as in the sweep's "scenes".
std::vector<std::filesystem::path> parseEntryScenes(const std::string& source, const Json& j,
                                                    const std::string& entry, const Sweep& s,
                                                    const std::filesystem::path& base) {
    if (!j.is_array() || j.empty())
        refuse(source, "\"scenes\" of '" + entry + "' must be a non-empty array of scene paths");
    std::vector<std::filesystem::path> out;
    for (const Json& x : j) {
        if (!x.is_string() || x.get<std::string>().empty())
            refuse(source, "\"scenes\" of '" + entry + "' holds " + x.dump() + ", not a path");
        const std::filesystem::path p = x.get<std::string>();
        const std::filesystem::path resolved = p == "default" || p.is_absolute() ? p : base / p;
        const bool known = std::any_of(s.scenes.begin(), s.scenes.end(),
                                       [&](const Sweep::Scene& sc) { return sc.path == resolved; });
        if (!known)
            refuse(source, "\"scenes\" of '" + entry + "' names '" + p.string() +
                               "', which is not one of the sweep's scenes");
        out.push_back(resolved);
    }
    return out;
}

}  // namespace

Sweep parseSweep(const Json& doc, const std::string& source, const std::filesystem::path& base) {
    requireKeys(source, doc,
                {"scenes", "sizes", "frames", "warmup", "truth_rays", "configurations"},
                "the sweep");
    Sweep s;
    s.source = source;
    s.sizes = doc.contains("sizes") ? parseSizes(source, doc["sizes"])
                                    : std::vector<std::pair<uint32_t, uint32_t>>{{480, 270}};
    s.frames = parseCount(source, doc, "frames", s.frames, 1, 1000);
    s.warmup = parseCount(source, doc, "warmup", s.warmup, 0, 1000);
    s.truthRays = parseCount(source, doc, "truth_rays", s.truthRays, 1, 256);
    if (!doc.contains("scenes") || !doc["scenes"].is_array() || doc["scenes"].empty())
        refuse(source, "\"scenes\" must be a non-empty array of scene files");
    for (const Json& j : doc["scenes"]) {
        Sweep::Scene scene;
        const Json* path = &j;
        if (j.is_object()) {
            requireKeys(source, j, {"path", "sizes", "sequence", "ground"}, "a scene");
            if (!j.contains("path")) refuse(source, "a scene object needs a \"path\"");
            path = &j["path"];
            if (j.contains("sizes")) scene.sizes = parseSizes(source, j["sizes"]);
            if (j.contains("sequence")) scene.sequence = parseSequence(source, j["sequence"]);
            if (j.contains("ground")) {
                if (!j["ground"].is_boolean())
                    refuse(source,
                           "a scene's \"ground\" must be true or false, got " + j["ground"].dump());
                scene.ground =
                    j["ground"].get<bool>() ? scene::GroundChoice::On : scene::GroundChoice::Off;
            }
        }
        if (!path->is_string() || path->get<std::string>().empty())
            refuse(source, "a scene must be a file path or \"default\", got " + path->dump());
        const std::filesystem::path p = path->get<std::string>();
        scene.path = p == "default" || p.is_absolute() ? p : base / p;
        if (scene.path != "default" && !std::filesystem::is_regular_file(scene.path))
            refuse(source, "scene file '" + scene.path.string() + "' does not exist");
        s.scenes.push_back(std::move(scene));
    }
    if (!doc.contains("configurations") || !doc["configurations"].is_array() ||
        doc["configurations"].empty())
        refuse(source, "\"configurations\" must be a non-empty array");
    std::set<std::string> names;
    for (const Json& j : doc["configurations"]) {
        SweepEntry e = parseEntry(source, j);
        if (!names.insert(e.name).second)
            refuse(source, "two configurations are named '" + e.name + "'");
        if (j.contains("set")) {
            for (const auto& [k, v] : j["set"].items()) {
                const std::string name = qualified(e.technique, k);
                e.sets.emplace_back(name, valueText(source, e.technique, name, v));
            }
        }
        if (j.contains("scenes")) e.scenes = parseEntryScenes(source, j["scenes"], e.name, s, base);
        if (j.contains("sweep")) {
            if (!j["sweep"].is_object())
                refuse(source, "\"sweep\" of '" + e.name + "' must be an object");
            for (const auto& [k, v] : j["sweep"].items()) {
                const std::string name = qualified(e.technique, k);
                if (!v.is_array() || v.empty())
                    refuse(source,
                           "range of " + name + " in '" + e.name + "' must be a non-empty array");
                std::vector<std::string> values;
                for (const Json& x : v) values.push_back(valueText(source, e.technique, name, x));
                e.ranges.emplace_back(name, std::move(values));
            }
        }
        s.entries.push_back(std::move(e));
    }
    for (const Sweep::Scene& scene : s.scenes)
        if (std::none_of(s.entries.begin(), s.entries.end(),
                         [&](const SweepEntry& e) { return e.runsOn(scene.path); }))
            refuse(source, "no configuration runs on scene '" + scene.path.string() + "'");
    const auto combinations = [](const SweepEntry& e) {
        size_t n = 1;
        for (const auto& [name, values] : e.ranges) n *= values.size();
        return n;
    };
    for (const SweepEntry& e : s.entries) {
        if (e.duality.empty()) continue;
        auto other = std::find_if(s.entries.begin(), s.entries.end(),
                                  [&](const SweepEntry& o) { return o.name == e.duality; });
        if (other == s.entries.end())
            refuse(source,
                   "\"duality\" of '" + e.name + "' names no configuration ('" + e.duality + "')");
        if (other->scenes != e.scenes)
            refuse(source, "'" + e.name + "' and its duality partner '" + e.duality +
                               "' must run on the same \"scenes\"");
        if (combinations(*other) != combinations(e))
            refuse(source, "'" + e.name + "' and its duality partner '" + e.duality +
                               "' have different numbers of combinations (" +
                               std::to_string(combinations(e)) + " and " +
                               std::to_string(combinations(*other)) + ")");
    }
    return s;
}

Sweep readSweepFile(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument("sweep '" + path.string() + "': cannot be read.");
    Json doc;
    try {
        doc = Json::parse(in);
    } catch (const std::exception& e) {
        refuse(path.string(), std::string("is not valid JSON (") + e.what() + ")");
    }
    return parseSweep(doc, path.string(), path.parent_path());
}

Sweep defaultSweep() {
    // assets/sweeps/default.json, embedded at build time (the binary needs no file to run it).
    Json doc = Json::parse(kDefaultSweepJson);
    const std::filesystem::path sweeps =
        std::filesystem::path(SHADOWLAB_ASSET_DIR).parent_path() / "sweeps";
    // A view whose file is not there (a binary run away from its source tree) is left out.
    Json scenes = Json::array();
    for (const Json& j : doc["scenes"]) {
        const std::string path = j.is_object() ? j.value("path", "") : j.get<std::string>();
        if (path == "default" || std::filesystem::is_regular_file(sweeps / path))
            scenes.push_back(j);
    }
    doc["scenes"] = scenes;
    // Every registered technique the file does not name runs at its defaults: a new technique
    // folder is swept without an edit here or in the file. The judge is no contender.
    std::set<std::string> named;
    for (const Json& c : doc["configurations"]) named.insert(c.value("technique", ""));
    for (const shadow::TechniqueInfo* t : shadow::Registry::instance().all()) {
        if (named.count(t->name) || t->name == shadow::kJudgeTechnique) continue;
        doc["configurations"].push_back({{"name", t->name}, {"technique", t->name}});
    }
    return parseSweep(doc, "built-in", sweeps);
}

std::string SequenceSpec::key() const {
    if (frames == 0) return "";
    char text[96];
    std::snprintf(text, sizeof text, " sequence=%d@%.17g sun=%.17g", frames, fps,
                  sunDegreesPerSecond);
    return text;
}

std::vector<std::string> RunSpec::assignments() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : params) out.push_back(k + "=" + v);
    return out;
}

std::string hex64(uint64_t value) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
    return text;
}

uint64_t fnv1a(const std::string& text, uint64_t seed) {
    uint64_t h = seed;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

Plan expandSweep(const Sweep& sweep) {
    Plan plan;
    plan.sweep = sweep;
    // A run's id depends on its own inputs only (and the protocol), so a changed entry leaves
    // the other runs' results reusable.
    const uint64_t protocol =
        fnv1a("frames=" + std::to_string(sweep.frames) + " warmup=" + std::to_string(sweep.warmup) +
              " truth=" + std::to_string(sweep.truthRays));
    uint64_t hash = protocol;
    for (const Sweep::Scene& scene : sweep.scenes) {
        for (auto [w, h] : scene.sizes.empty() ? sweep.sizes : scene.sizes) {
            ViewSpec v{"v" + std::to_string(plan.views.size()),
                       scene.path,
                       w,
                       h,
                       scene.sequence,
                       scene.ground};
            // A still view's key is what it always was, so its runs keep their ids; a ground
            // forced on or off is a different view, and so is a bare model on its stage
            // (model_stage.h), which an earlier report measured without one.
            const char* ground = scene.ground == scene::GroundChoice::On    ? " ground=on"
                                 : scene.ground == scene::GroundChoice::Off ? " ground=off"
                                 : scene::isModelFile(scene.path)           ? " staged"
                                                                            : "";
            const std::string viewKey = v.scene.string() + " " + std::to_string(w) + "x" +
                                        std::to_string(h) + scene.sequence.key() + ground;
            std::map<std::string, std::vector<size_t>> runsOf;  // this view's, per configuration
            for (const SweepEntry& e : sweep.entries) {
                if (!e.runsOn(scene.path)) continue;
                // The Cartesian product of the ranges, the last range varying fastest.
                std::vector<size_t> at(e.ranges.size(), 0);
                while (true) {
                    RunSpec r;
                    r.index = plan.runs.size();
                    r.view = plan.views.size();
                    r.configuration = e.name;
                    r.technique = e.technique;
                    shadow::ParamSet p = shadow::Registry::instance().defaults(e.technique);
                    for (const auto& [k, val] : e.sets) p.set(k, val);
                    r.label = e.name;
                    for (size_t i = 0; i < e.ranges.size(); ++i) {
                        const auto& [k, values] = e.ranges[i];
                        p.set(k, values[at[i]]);
                        r.swept.emplace_back(k, values[at[i]]);
                        r.label += " " + k.substr(k.find('.') + 1) + "=" + values[at[i]];
                    }
                    // A combination the technique never runs is refused here, before any
                    // device starts, not as a failed run of the report.
                    try {
                        shadow::Registry::instance().check(p);
                    } catch (const std::invalid_argument& err) {
                        throw std::invalid_argument(sweep.source + ": configuration '" + r.label +
                                                    "': " + err.what());
                    }
                    for (const shadow::ParamDecl& d : p.decls())
                        r.params[e.technique + "." + d.name] = d.valueText(p.value(d.name));
                    // The techniques' instrumentation switch is their "stats" parameter.
                    const auto stats = r.params.find(e.technique + ".stats");
                    r.debug = e.debug.value_or(stats != r.params.end() && stats->second == "true");
                    std::string key = viewKey + " " + e.name + " " + e.technique;
                    for (const std::string& a : r.assignments()) key += " " + a;
                    const uint64_t runHash = fnv1a(key, protocol);
                    char prefix[16];
                    std::snprintf(prefix, sizeof prefix, "r%04zu-", r.index);
                    r.id = prefix + hex64(runHash).substr(0, 8);
                    hash = fnv1a(r.id, hash);
                    runsOf[e.name].push_back(plan.runs.size());
                    plan.runs.push_back(std::move(r));
                    size_t i = e.ranges.size();
                    while (i > 0 && ++at[i - 1] == e.ranges[i - 1].second.size()) at[--i] = 0;
                    if (i == 0) break;
                }
            }
            for (const SweepEntry& e : sweep.entries) {
                if (e.duality.empty() || !e.runsOn(scene.path)) continue;
                const std::vector<size_t>& mine = runsOf[e.name];
                const std::vector<size_t>& theirs = runsOf[e.duality];
                for (size_t k = 0; k < mine.size(); ++k)
                    plan.runs[mine[k]].dualityWith = plan.runs[theirs[k]].id;
            }
            hash = fnv1a(viewKey, hash);
            plan.views.push_back(std::move(v));
        }
    }
    plan.hash = hex64(hash);
    return plan;
}

std::pair<size_t, size_t> parseShard(const std::string& text) {
    unsigned k = 0, n = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%u/%u%c", &k, &n, &tail) != 2 || n == 0 || k == 0 || k > n)
        throw std::invalid_argument("--shard expects K/N with 1 <= K <= N, got '" + text + "'");
    return {k, n};
}

}  // namespace shadowlab::compare
