#pragma once
// A synthetic results.json (apps/compare/results.h) for the report writer's tests, with the
// images it names, so the report can be made and checked without a GPU or a scene. It covers
// what a real sweep produces: several views (two image sizes of one scene, a second scene, a
// view without runs), configurations with a sweep over izb.grid, an exact technique (zero
// error), a failed run, labels that need quoting and escaping, and a duality entry.

#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "framework/metrics/image.h"
#include "framework/metrics/image_io.h"

namespace shadowlab::compare::testing {

// A report file's bytes.
inline std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Needs CSV quoting (comma and quote) and survives gnuplot's string rules.
inline constexpr const char* kCommaQuoteLabel = "sm \"pcf\", 3x3 it's \\ok_1";
// Needs HTML escaping.
inline constexpr const char* kMarkupLabel = "cascades <4> & blend";
inline constexpr const char* kFailedError =
    "izb.grid=8192 exceeds the device's limit <4096> & cannot run.";

// A fresh folder under the system temp folder, removed with the object.
class TempDir {
  public:
    TempDir() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "shadowlab_report_XXXXXX").string();
        if (::mkdtemp(pattern.data())) m_path = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        if (!m_path.empty()) std::filesystem::remove_all(m_path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }

  private:
    std::filesystem::path m_path;
};

namespace detail {

inline nlohmann::json view(const std::string& id, const std::string& scene, int width, int height,
                           int triangles, bool withDuality = false) {
    nlohmann::json v = {
        {"id", id},
        {"scene", scene},
        {"view", "default"},
        {"scene_path", "assets/scenes/" + scene + ".json"},
        {"triangles", triangles},
        {"width", width},
        {"height", height},
        {"reference_ms", {{"same", 12.5}, {"truth", 0}}},
        {"images",
         {{"lit", "images/" + id + "_lit.png"}, {"truth", "images/" + id + "_truth.png"}}}};
    if (withDuality) {
        v["duality"] = nlohmann::json::array(
            {{{"list_run", "r0001-izb1024"},
              {"density_run", "r0004-casc"},
              {"correlation", 0.93},
              {"pixels", 2400},
              {"bins",
               {{{"density", 0.5}, {"mean_list_length", 0.6}, {"pixels", 800}},
                {{"density", 1.5}, {"mean_list_length", 1.4}, {"pixels", 1000}},
                {{"density", 2.5}, {"mean_list_length", 2.7}, {"pixels", 600}}}}}});
    }
    return v;
}

// A successful run; `scale` makes the numbers differ between views.
inline nlohmann::json run(const std::string& id, const std::string& viewId,
                          const std::string& configuration, const std::string& technique,
                          const std::string& label, nlohmann::json swept, double ms, double mae,
                          double scale) {
    const std::string stem = "images/" + id;
    nlohmann::json params = swept;
    params[technique + ".stats"] = "true";
    nlohmann::json passes = nlohmann::json::array();
    if (technique == "izb") {
        passes = {{{"name", "izb.cull"}, {"median_ms", 0.1 * ms}},
                  {{"name", "izb.traverse"}, {"median_ms", 0.7 * ms}},
                  {{"name", "izb.resolve"}, {"median_ms", 0.2 * ms}}};
    } else if (technique != "reference") {
        passes = {{{"name", technique + ".depth"}, {"median_ms", 0.6 * ms}},
                  {{"name", technique + ".filter"}, {"median_ms", 0.4 * ms}}};
    }
    for (auto& p : passes) {
        p["min_ms"] = p["median_ms"].get<double>() * 0.9;
        p["max_ms"] = p["median_ms"].get<double>() * 1.2;
    }
    const auto error = [&](double m) {
        const nlohmann::json s = {{"mae", m},
                                  {"rmse", 2 * m},
                                  {"max", 1.0},
                                  {"wrong_fraction", 3 * m},
                                  {"false_lit_fraction", m},
                                  {"false_shadowed_fraction", 2 * m},
                                  {"pixels", 3072},
                                  {"wrong_pixels", int(3072 * 3 * m)}};
        nlohmann::json edge = s;
        edge["mae"] = 4 * m;
        edge["wrong_fraction"] = 10 * m;
        return nlohmann::json{{"all", s}, {"edge", edge}, {"interior", s}};
    };
    nlohmann::json images = {{"lit", stem + "_lit.png"},
                             {"visibility", stem + "_visibility.png"},
                             {"error", stem + "_error.png"},
                             {"inset_lit", stem + "_inset_lit.png"},
                             {"inset_visibility", stem + "_inset_visibility.png"},
                             {"inset_error", stem + "_inset_error.png"}};
    if (technique == "izb") images["debug_pixel_list_length"] = stem + "_debug_pll.png";
    return {{"id", id},
            {"index", 0},
            {"view", viewId},
            {"configuration", configuration},
            {"technique", technique},
            {"label", label},
            {"params", params},
            {"swept", swept},
            {"failed", false},
            {"samples_per_pixel", 1},
            {"timing",
             {{"technique_ms", ms * scale},
              {"technique_min_ms", 0.9 * ms * scale},
              {"technique_max_ms", 1.3 * ms * scale},
              {"frame_ms", ms * scale + 1.0},
              {"passes", passes}}},
            {"error_same", error(mae / 2)},
            {"error_truth", error(mae)},
            {"counters", {{"list_max", 12}, {"texels", 4096.5}}},
            {"memory_bytes", 3 * 1024 * 1024 + 12345},
            {"images", images},
            {"inset", {{"x", 8}, {"y", 4}, {"size", 16}}}};
}

}  // namespace detail

// The document. complete = false gives a partial one (the INCOMPLETE banner).
inline nlohmann::json syntheticResults(bool complete) {
    using detail::run;
    using nlohmann::json;
    json runs = json::array();
    // v0 (boxes 64x48): every kind of run.
    runs.push_back(run("r0000-ref", "v0", "reference", "reference", "reference", json::object(),
                       9.0, 0.0, 1.0));
    runs.push_back(run("r0001-izb1024", "v0", "izb", "izb", "izb izb.grid=1024",
                       {{"izb.grid", "1024"}}, 2.0, 0.004, 1.0));
    runs.push_back(run("r0002-izb512", "v0", "izb", "izb", "izb izb.grid=512",
                       {{"izb.grid", "512"}}, 1.0, 0.012, 1.0));
    runs.push_back(run("r0003-sm", "v0", "shadowmap", "shadowmap", kCommaQuoteLabel,
                       {{"shadowmap.filter", "pcf"}}, 0.5, 0.03, 1.0));
    runs.push_back(run("r0004-casc", "v0", "cascades", "cascades", kMarkupLabel, json::object(),
                       0.8, 0.05, 1.0));  // dominated by the shadow map: off the front
    runs.push_back({{"id", "r0005-izb8192"},
                    {"index", 5},
                    {"view", "v0"},
                    {"configuration", "izb"},
                    {"technique", "izb"},
                    {"label", "izb izb.grid=8192"},
                    {"params", {{"izb.grid", "8192"}}},
                    {"swept", {{"izb.grid", "8192"}}},
                    {"failed", true},
                    {"error", kFailedError}});
    // v1 (city 64x48, more triangles) and v2 (boxes 128x96): the izb sweep again, for the
    // triangle and pixel scaling plots.
    for (const char* viewId : {"v1", "v2"}) {
        const double scale = std::string(viewId) == "v1" ? 3.0 : 2.0;
        const std::string v = viewId;
        runs.push_back(run("r1-" + v + "-izb1024", v, "izb", "izb", "izb izb.grid=1024",
                           {{"izb.grid", "1024"}}, 2.0, 0.005, scale));
        runs.push_back(run("r1-" + v + "-izb512", v, "izb", "izb", "izb izb.grid=512",
                           {{"izb.grid", "512"}}, 1.0, 0.011, scale));
    }
    int index = 0;
    for (auto& r : runs) r["index"] = index++;
    return {{"format", "shadowlab-compare-1"},
            {"header",
             {{"device", "Test GPU <synthetic>"},
              {"driver", "1.2.3"},
              {"build", "abc123 Release"},
              {"date", "2024-05-01T12:00:00Z"},
              {"command", "shadowlab compare --sweep sweep.json --out report"},
              {"sweep", "sweep.json"},
              {"sweep_hash", "0123456789abcdef"},
              {"frames", 20},
              {"warmup", 5},
              {"truth_rays", 256}}},
            {"total", runs.size() + (complete ? 0 : 3)},
            {"done", runs.size()},
            {"failed", 1},
            {"complete", complete},
            {"views", json::array({detail::view("v0", "boxes", 64, 48, 1200, true),
                                   detail::view("v1", "city", 64, 48, 250000),
                                   detail::view("v2", "boxes", 128, 96, 1200),
                                   detail::view("v3", "empty", 32, 32, 10)})},
            {"runs", runs}};
}

// Writes a small, non-uniform PNG for every image the document names.
inline void writeReferencedImages(const nlohmann::json& results,
                                  const std::filesystem::path& directory) {
    size_t n = 0;
    const auto write = [&](const nlohmann::json& images) {
        if (!images.is_object()) return;
        for (const auto& [key, value] : images.items()) {
            const std::filesystem::path path = directory / value.get<std::string>();
            std::filesystem::create_directories(path.parent_path());
            metrics::ImageF image(16, 12, 3);
            for (uint32_t y = 0; y < image.height; ++y) {
                for (uint32_t x = 0; x < image.width; ++x) {
                    image.at(x, y, 0) = float(x) / 15.0f;
                    image.at(x, y, 1) = float(y) / 11.0f;
                    image.at(x, y, 2) = float((n * 37) % 10) / 9.0f;
                }
            }
            metrics::writePng8(path, image);
            ++n;
        }
    };
    for (const auto& v : results.value("views", nlohmann::json::array())) {
        write(v.value("images", nlohmann::json::object()));
    }
    for (const auto& r : results.value("runs", nlohmann::json::array())) {
        write(r.value("images", nlohmann::json::object()));
    }
}

}  // namespace shadowlab::compare::testing
