#pragma once
// A report directory's measured results, kept so that nothing measured is lost: every run (and
// every view's reference data) is its own file under runs/ (views/), written atomically as soon
// as it is measured, and results.json is rewritten from them after each one. Opening a directory
// that already holds the same sweep's results resumes it: the runs present are kept as they
// are and only the missing ones are measured.
//
//   <dir>/results.json       the document (results.h)
//   <dir>/runs/<id>.json     one run
//   <dir>/views/<id>.json    one view
//   <dir>/images/            PNGs of runs and views, and the EXR data the duality plot reads

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/compare/sweep_file.h"

namespace shadowlab::compare {

class RunStore {
  public:
    // Creates `dir` (and its folders) if needed. Refuses, with one sentence, a directory whose
    // results.json belongs to another sweep (another sweep_hash) or that cannot be written.
    // `header` is results.json's header; `shard` = {K, N}, {1, 1} for the whole sweep.
    RunStore(std::filesystem::path dir, const Plan& plan, nlohmann::json header,
             std::pair<size_t, size_t> shard = {1, 1});

    const std::filesystem::path& dir() const { return m_dir; }
    bool inShard(const RunSpec& run) const;
    bool hasRun(const std::string& id) const { return m_runs.count(id) != 0; }
    bool hasView(const std::string& id) const { return m_views.count(id) != 0; }
    const nlohmann::json& run(const std::string& id) const { return m_runs.at(id); }
    const nlohmann::json& view(const std::string& id) const { return m_views.at(id); }
    size_t done() const { return m_runs.size(); }
    size_t shardTotal() const;

    // Writes the record's file, then results.json. The record's "id" names it.
    void putRun(const nlohmann::json& run);
    void putView(const nlohmann::json& view);

    // results.json's content: views and runs in sweep order, counts, completeness.
    nlohmann::json document() const;
    void writeResults() const;
    // The last write: the document with the duality measurement (duality.h) added.
    nlohmann::json writeFinal() const;

  private:
    void load();

    std::filesystem::path m_dir;
    const Plan& m_plan;
    nlohmann::json m_header;
    std::pair<size_t, size_t> m_shard;
    std::map<std::string, nlohmann::json> m_runs, m_views;
};

// Joins shard directories (each made with --shard K/N of one sweep) into `out`: their run and
// view files and images are copied, and results.json is made as for one full run. Refuses
// directories of different sweeps, with one sentence. Returns the merged document.
nlohmann::json mergeReports(const std::vector<std::filesystem::path>& shards,
                            const std::filesystem::path& out, const std::string& command);

// Reads a JSON file; throws std::runtime_error naming the file when it cannot.
nlohmann::json readJsonFile(const std::filesystem::path& path);

}  // namespace shadowlab::compare
