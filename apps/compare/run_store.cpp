#include "apps/compare/run_store.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "apps/compare/cost_model.h"
#include "apps/compare/duality.h"
#include "apps/compare/results.h"
#include "framework/metrics/atomic_file.h"
#include "framework/shadow/registry.h"

namespace shadowlab::compare {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

size_t viewNumber(const std::string& id) {
    return std::stoul(id.substr(1));
}

// The studies (framework/shadow/study.h) of the techniques that ran, in the registry's order,
// so that the report draws them from results.json alone.
json declaredStudies(const json& runs) {
    json out = json::array();
    for (const shadow::TechniqueInfo* info : shadow::Registry::instance().all()) {
        const bool ran = std::any_of(runs.begin(), runs.end(), [&](const json& run) {
            return run.value("technique", "") == info->name;
        });
        if (!ran) continue;
        for (const shadow::StudyDecl& study : info->studies)
            out.push_back(shadow::toJson(info->name, study));
    }
    return out;
}

// results.json from the records: views by number, runs by index (the sweep's order, however
// the records were made: in order, resumed, or by shards).
json assemble(json header, const std::map<std::string, json>& views,
              const std::map<std::string, json>& runs, size_t total, bool complete) {
    std::vector<const json*> v, r;
    for (const auto& [id, j] : views) v.push_back(&j);
    for (const auto& [id, j] : runs) r.push_back(&j);
    std::sort(v.begin(), v.end(), [](const json* a, const json* b) {
        return viewNumber((*a)["id"]) < viewNumber((*b)["id"]);
    });
    std::sort(r.begin(), r.end(),
              [](const json* a, const json* b) { return (*a)["index"] < (*b)["index"]; });
    json doc = {{"format", kResultsFormat},
                {"header", std::move(header)},
                {"total", total},
                {"done", runs.size()},
                {"failed", 0},
                {"complete", complete},
                {"views", json::array()},
                {"runs", json::array()}};
    size_t failed = 0;
    for (const json* j : r) {
        failed += j->value("failed", false) ? 1 : 0;
        doc["runs"].push_back(*j);
    }
    for (const json* j : v) doc["views"].push_back(*j);
    doc["failed"] = failed;
    // Derived from the runs alone, so a resumed, sharded or merged document gets the same one.
    if (json model = costModel(doc); !model.empty()) doc["cost_model"] = std::move(model);
    if (json studies = declaredStudies(doc["runs"]); !studies.empty())
        doc["studies"] = std::move(studies);
    return doc;
}

std::map<std::string, json> readRecords(const fs::path& folder) {
    std::map<std::string, json> out;
    if (!fs::is_directory(folder)) return out;
    for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
        // *.json.tmp is a write a kill interrupted: never a result.
        if (e.path().extension() != ".json") continue;
        json j = readJsonFile(e.path());
        if (!j.contains("id") || !j["id"].is_string()) continue;
        const std::string id = j["id"];
        out[id] = std::move(j);
    }
    return out;
}

void writeRecord(const fs::path& folder, const json& record) {
    metrics::writeTextFileAtomic(folder / (record.at("id").get<std::string>() + ".json"),
                                 record.dump(1) + "\n");
}

void makeDirs(const fs::path& dir) {
    std::error_code ec;
    for (const char* sub : {"runs", "views", "images"}) fs::create_directories(dir / sub, ec);
    if (ec || !fs::is_directory(dir / "images"))
        throw std::runtime_error("cannot create the report directory '" + dir.string() +
                                 "': " + (ec ? ec.message() : "not a directory") + ".");
}

}  // namespace

json readJsonFile(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read '" + path.string() + "'.");
    try {
        return json::parse(in);
    } catch (const std::exception& e) {
        throw std::runtime_error("'" + path.string() + "' is not valid JSON (" + e.what() + ").");
    }
}

RunStore::RunStore(fs::path dir, const Plan& plan, json header, std::pair<size_t, size_t> shard)
    : m_dir(std::move(dir)), m_plan(plan), m_header(std::move(header)), m_shard(shard) {
    const fs::path results = m_dir / "results.json";
    if (fs::exists(results)) {
        const json old = readJsonFile(results);
        const std::string oldHash = old.value("header", json::object()).value("sweep_hash", "");
        if (oldHash != plan.hash)
            throw std::runtime_error("'" + m_dir.string() +
                                     "' holds the results of another sweep (" +
                                     (oldHash.empty() ? "no hash" : oldHash) + ", this one is " +
                                     plan.hash + "): choose another --out or remove it.");
        const std::string oldShard = old["header"].value("shard", "");
        const std::string newShard = m_header.value("shard", "");
        if (oldShard != newShard)
            throw std::runtime_error("'" + m_dir.string() + "' holds shard '" + oldShard +
                                     "' of this sweep, not '" + newShard + "'.");
    }
    makeDirs(m_dir);
    load();
}

void RunStore::load() {
    // Records of runs the plan no longer has (an edited sweep file) are left on disk, unused.
    std::map<std::string, json> runs = readRecords(m_dir / "runs");
    for (const RunSpec& r : m_plan.runs) {
        auto it = runs.find(r.id);
        if (it != runs.end() && inShard(r)) m_runs[r.id] = std::move(it->second);
    }
    std::map<std::string, json> views = readRecords(m_dir / "views");
    for (const ViewSpec& v : m_plan.views) {
        auto it = views.find(v.id);
        if (it != views.end() && it->second.value("scene_path", "") == v.scene.string())
            m_views[v.id] = std::move(it->second);
    }
}

bool RunStore::inShard(const RunSpec& run) const {
    return run.index % m_shard.second == m_shard.first - 1;
}

size_t RunStore::shardTotal() const {
    return size_t(std::count_if(m_plan.runs.begin(), m_plan.runs.end(),
                                [&](const RunSpec& r) { return inShard(r); }));
}

void RunStore::putRun(const json& run) {
    writeRecord(m_dir / "runs", run);
    m_runs[run.at("id")] = run;
    writeResults();
}

void RunStore::putView(const json& view) {
    writeRecord(m_dir / "views", view);
    m_views[view.at("id")] = view;
    writeResults();
}

json RunStore::document() const {
    return assemble(m_header, m_views, m_runs, m_plan.runs.size(), m_runs.size() == shardTotal());
}

void RunStore::writeResults() const {
    metrics::writeTextFileAtomic(m_dir / "results.json", document().dump(1) + "\n");
}

json RunStore::writeFinal() const {
    json doc = document();
    addDuality(doc, m_dir);
    metrics::writeTextFileAtomic(m_dir / "results.json", doc.dump(1) + "\n");
    return doc;
}

json mergeReports(const std::vector<fs::path>& shards, const fs::path& out,
                  const std::string& command) {
    if (shards.empty()) throw std::invalid_argument("--merge needs at least one directory.");
    json header;
    size_t total = 0;
    std::map<std::string, json> runs, views;
    json from = json::array();
    for (const fs::path& dir : shards) {
        const json doc = readJsonFile(dir / "results.json");
        if (doc.value("format", "") != kResultsFormat)
            throw std::runtime_error("'" + (dir / "results.json").string() +
                                     "' is not a shadowlab compare results file.");
        if (header.is_null()) {
            header = doc["header"];
            total = doc.value("total", size_t(0));
        } else if (doc["header"].value("sweep_hash", "") != header.value("sweep_hash", "")) {
            throw std::runtime_error("'" + dir.string() + "' holds another sweep (" +
                                     doc["header"].value("sweep_hash", "") + ") than '" +
                                     shards.front().string() + "' (" +
                                     header.value("sweep_hash", "") + ").");
        }
        // Shards may run on different machines: each one's device stays on record, and a mix
        // is named in the header, since times from different devices do not compare.
        const json& h = doc["header"];
        from.push_back({{"dir", dir.string()},
                        {"device", h.value("device", "")},
                        {"driver", h.value("driver", "")},
                        {"date", h.value("date", "")}});
        const std::string device = h.value("device", "");
        const std::string known = header.value("device", "");
        if (known.find(device) == std::string::npos) header["device"] = known + "; " + device;
        for (auto& [id, j] : readRecords(dir / "runs")) runs.emplace(id, std::move(j));
        for (auto& [id, j] : readRecords(dir / "views")) views.emplace(id, std::move(j));
    }
    makeDirs(out);
    // Images first: a record present in `out` means its images are there too.
    for (const fs::path& dir : shards) {
        if (!fs::is_directory(dir / "images")) continue;
        for (const fs::directory_entry& e : fs::directory_iterator(dir / "images")) {
            if (e.path().extension() == ".tmp") continue;
            std::error_code ec;
            fs::copy_file(e.path(), out / "images" / e.path().filename(),
                          fs::copy_options::overwrite_existing, ec);
            if (ec)
                throw std::runtime_error("cannot copy '" + e.path().string() + "' into '" +
                                         out.string() + "': " + ec.message() + ".");
        }
    }
    for (const auto& [id, j] : runs) writeRecord(out / "runs", j);
    for (const auto& [id, j] : views) writeRecord(out / "views", j);
    header.erase("shard");
    header["merged_from"] = from;
    header["command"] = command;
    json doc = assemble(header, views, runs, total, runs.size() == total);
    addDuality(doc, out);
    metrics::writeTextFileAtomic(out / "results.json", doc.dump(1) + "\n");
    return doc;
}

}  // namespace shadowlab::compare
