#include "apps/compare/cost_model.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "apps/compare/report_data.h"

namespace shadowlab::compare {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A column whose diagonal in R falls below this fraction of its own norm is a combination of
// the columns before it: that subset is skipped (a smaller one reaches the same optimum).
constexpr double kRankTolerance = 1e-10;
// Residuals closer than this (relative to sum ms^2, i.e. 1e-12 in the residual's norm) are a
// tie, which the smaller subset wins; it is tried first.
constexpr double kTieTolerance = 1e-24;

using Columns = std::vector<std::vector<double>>;  // [feature][sample]

// Least squares of `y` on the columns `cols` of `a` by Householder QR. False when the columns are
// numerically dependent; else `x` holds one coefficient per column of `cols`.
bool leastSquares(const Columns& a, const std::vector<double>& y, const std::vector<size_t>& cols,
                  std::vector<double>& x) {
    const size_t n = y.size();
    const size_t p = cols.size();
    Columns m;
    for (size_t c : cols) m.push_back(a[c]);
    std::vector<double> b = y;
    for (size_t j = 0; j < p; ++j) {
        double norm = 0.0;
        double below = 0.0;  // the part of column j that reflection j acts on
        for (size_t i = 0; i < n; ++i) norm += m[j][i] * m[j][i];
        for (size_t i = j; i < n; ++i) below += m[j][i] * m[j][i];
        below = std::sqrt(below);
        if (below <= kRankTolerance * std::sqrt(norm)) return false;  // also a zero column
        // v = column - alpha e_j, alpha of the opposite sign to avoid cancellation.
        const double alpha = m[j][j] > 0.0 ? -below : below;
        std::vector<double> v(m[j].begin() + std::ptrdiff_t(j), m[j].end());
        v[0] -= alpha;
        double vv = 0.0;
        for (double e : v) vv += e * e;
        const auto reflect = [&](std::vector<double>& col) {
            double dot = 0.0;
            for (size_t i = j; i < n; ++i) dot += v[i - j] * col[i];
            const double f = 2.0 * dot / vv;
            for (size_t i = j; i < n; ++i) col[i] -= f * v[i - j];
        };
        for (size_t k = j; k < p; ++k) reflect(m[k]);
        reflect(b);
    }
    x.assign(p, 0.0);
    for (size_t j = p; j-- > 0;) {
        double s = b[j];
        for (size_t k = j + 1; k < p; ++k) s -= m[k][j] * x[k];
        x[j] = s / m[j][j];
    }
    return true;
}

double residual(const Columns& a, const std::vector<double>& y, const std::vector<size_t>& cols,
                const std::vector<double>& x) {
    double ss = 0.0;
    for (size_t i = 0; i < y.size(); ++i) {
        double r = y[i];
        for (size_t k = 0; k < cols.size(); ++k) r -= a[cols[k]][i] * x[k];
        ss += r * r;
    }
    return ss;
}

// 1 - SS_res / SS_tot with SS_tot about the mean; 1 when the fit is exact (to rounding), NaN
// when the times are constant and the fit is not exact (R^2 is undefined there).
double rSquared(const std::vector<double>& ms, double ssRes, double yy) {
    double mean = 0.0;
    for (double y : ms) mean += y;
    mean /= double(ms.size());
    double ssTot = 0.0;
    for (double y : ms) ssTot += (y - mean) * (y - mean);
    if (ssRes <= kTieTolerance * yy) return 1.0;
    return ssTot > kTieTolerance * yy ? 1.0 - ssRes / ssTot : kNaN;
}

std::string inputProblem(const std::vector<std::string>& features,
                         const std::vector<std::vector<double>>& rows,
                         const std::vector<double>& ms) {
    const std::string k = std::to_string(features.size());
    if (features.empty()) return "there is no feature to fit.";
    if (features.size() > kMaxCostFeatures)
        return k + " features are more than the exhaustive fit takes (" +
               std::to_string(kMaxCostFeatures) + ").";
    if (rows.size() != ms.size())
        return std::to_string(rows.size()) + " rows of features for " + std::to_string(ms.size()) +
               " times.";
    if (rows.empty()) return "there is no sample to fit.";
    if (rows.size() < features.size())
        return std::to_string(rows.size()) + " samples for " + k +
               " features: the fit needs at least as many samples as features.";
    for (size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].size() != features.size())
            return "sample " + std::to_string(i) + " has " + std::to_string(rows[i].size()) +
                   " values for " + k + " features.";
        const bool finite =
            std::isfinite(ms[i]) &&
            std::all_of(rows[i].begin(), rows[i].end(), [](double v) { return std::isfinite(v); });
        if (!finite) return "sample " + std::to_string(i) + " has a value that is not finite.";
    }
    return "";
}

}  // namespace

CostFit fitNonNegative(const std::vector<std::string>& features,
                       const std::vector<std::vector<double>>& rows,
                       const std::vector<double>& ms) {
    CostFit fit;
    fit.features = features;
    fit.samples = rows.size();
    fit.r2 = kNaN;
    fit.status = inputProblem(features, rows, ms);
    if (!fit.status.empty()) return fit;

    // Columns scaled to a maximum magnitude of 1: counters differ by orders of magnitude
    // (triangles against list steps), which would otherwise dominate the conditioning.
    const size_t k = features.size();
    Columns a(k, std::vector<double>(rows.size()));
    std::vector<double> scale(k, 1.0);
    for (size_t f = 0; f < k; ++f) {
        double top = 0.0;
        for (const auto& row : rows) top = std::max(top, std::abs(row[f]));
        if (top > 0.0) scale[f] = top;
        for (size_t i = 0; i < rows.size(); ++i) a[f][i] = rows[i][f] / scale[f];
    }
    double yy = 0.0;
    for (double y : ms) yy += y * y;

    // Subsets by size, so that on a tie the smaller (more zeros) is already the best.
    std::vector<unsigned> masks;
    for (unsigned mask = 0; mask < (1u << k); ++mask) masks.push_back(mask);
    std::stable_sort(masks.begin(), masks.end(),
                     [](unsigned l, unsigned r) { return std::popcount(l) < std::popcount(r); });
    std::vector<double> best(k, 0.0);
    double bestSs = yy;  // the empty subset: every coefficient 0
    for (unsigned mask : masks) {
        if (mask == 0) continue;
        std::vector<size_t> cols;
        for (size_t f = 0; f < k; ++f)
            if (mask & (1u << f)) cols.push_back(f);
        std::vector<double> x;
        if (!leastSquares(a, ms, cols, x)) continue;
        if (std::any_of(x.begin(), x.end(), [](double v) { return v < 0.0; })) continue;
        const double ss = residual(a, ms, cols, x);
        if (ss < bestSs - kTieTolerance * yy) {
            bestSs = ss;
            std::fill(best.begin(), best.end(), 0.0);
            for (size_t c = 0; c < cols.size(); ++c) best[cols[c]] = x[c];
        }
    }
    fit.coefficients.resize(k);
    for (size_t f = 0; f < k; ++f) fit.coefficients[f] = best[f] / scale[f];

    std::vector<size_t> all(k);
    std::iota(all.begin(), all.end(), size_t(0));
    fit.r2 = rSquared(ms, residual(a, ms, all, best), yy);
    return fit;
}

namespace {

using nlohmann::json;

// The run's kCostFeatures from its counters, or nothing when one is missing.
std::optional<std::vector<double>> featuresOf(const json& run) {
    std::vector<double> values;
    for (const char* name : kCostFeatures) {
        const auto v = numberAt(run, {"counters", name});
        if (!v) return std::nullopt;
        values.push_back(*v);
    }
    return values;
}

// The run's median time of the pass `name` (summed when it runs more than once), or nothing when
// it has no such pass: a run that skips a pass (izb.cull=false) says nothing about its cost.
std::optional<double> passMs(const json& run, const std::string& name) {
    const json* passes = findAt(run, {"timing", "passes"});
    if (!passes || !passes->is_array()) return std::nullopt;
    std::optional<double> total;
    for (const json& pass : *passes) {
        if (textAt(pass, {"name"}) != name) continue;
        const auto ms = numberAt(pass, {"median_ms"});
        if (!ms) return std::nullopt;
        total = total.value_or(0.0) + *ms;
    }
    return total;
}

// Why no fit of this document's times is made at all: a merge of shards measured on different
// devices (header.merged_from), whose times do not compare. "" when they all agree.
std::string deviceProblem(const json& results) {
    const json* from = findAt(results, {"header", "merged_from"});
    if (!from || !from->is_array()) return "";
    std::set<std::string> devices;
    for (const json& shard : *from) devices.insert(textAt(shard, {"device"}));
    if (devices.size() < 2) return "";
    std::string names;
    for (const std::string& d : devices) names += (names.empty() ? "" : "; ") + d;
    return "the runs were measured on " + std::to_string(devices.size()) + " devices (" + names +
           "), whose times do not compare.";
}

struct FeatureRun {
    const json* run = nullptr;
    std::vector<double> features;
};

json fitJson(const std::string& pass, const std::vector<FeatureRun>& runs,
             const std::function<std::optional<double>(const json&)>& time,
             const std::string& refusal) {
    std::vector<std::vector<double>> rows;
    std::vector<double> ms;
    for (const FeatureRun& r : runs) {
        if (const auto t = time(*r.run)) {
            rows.push_back(r.features);
            ms.push_back(*t);
        }
    }
    const std::vector<std::string> names(kCostFeatures.begin(), kCostFeatures.end());
    CostFit fit;
    if (refusal.empty()) {
        fit = fitNonNegative(names, rows, ms);
    } else {
        fit.samples = rows.size();
        fit.status = refusal;
    }
    json coefficients = json::object();
    for (size_t f = 0; f < fit.coefficients.size(); ++f)
        coefficients[names[f]] = fit.coefficients[f];
    return {{"pass", pass},
            {"coefficients", coefficients},
            {"r2", fit.status.empty() && std::isfinite(fit.r2) ? json(fit.r2) : json(nullptr)},
            {"runs", fit.samples},
            {"status", fit.status}};
}

json techniqueModel(const json& results, const std::string& technique,
                    const std::vector<FeatureRun>& runs) {
    json entry = {
        {"technique", technique},
        {"device", textAt(results, {"header", "device"})},
        {"features", json(std::vector<std::string>(kCostFeatures.begin(), kCostFeatures.end()))}};
    // The width simt_steps_wN counts in, when every run agrees on it (kept as the runs wrote it).
    std::set<json> widths;
    for (const FeatureRun& r : runs) {
        const json* width = findAt(*r.run, {"counters", "subgroup_size"});
        widths.insert(width && width->is_number() ? *width : json(nullptr));
    }
    if (widths.size() == 1 && !widths.begin()->is_null()) entry["subgroup_size"] = *widths.begin();

    std::vector<std::string> passes;  // union, in the order the runs execute them
    for (const FeatureRun& r : runs) {
        const json* list = findAt(*r.run, {"timing", "passes"});
        if (!list || !list->is_array()) continue;
        for (const json& pass : *list) {
            const std::string name = textAt(pass, {"name"});
            if (std::find(passes.begin(), passes.end(), name) == passes.end())
                passes.push_back(name);
        }
    }
    const std::string refusal = deviceProblem(results);
    const auto techniqueMs = [](const json& run) {
        return numberAt(run, {"timing", "technique_ms"});
    };
    json fits = json::array({fitJson("technique", runs, techniqueMs, refusal)});
    for (const std::string& pass : passes) {
        const auto ms = [&](const json& run) { return passMs(run, pass); };
        fits.push_back(fitJson(pass, runs, ms, refusal));
    }
    entry["fits"] = std::move(fits);
    return entry;
}

}  // namespace

json costModel(const json& results) {
    // Techniques in the order their first run appears; their runs with every feature. Runs
    // without the counters (an older record a resume kept, a path that does not count) are
    // left out rather than dropping the whole technique.
    std::vector<std::string> order;
    std::map<std::string, std::vector<FeatureRun>> byTechnique;
    const json* runs = findAt(results, {"runs"});
    if (runs && runs->is_array()) {
        for (const json& run : *runs) {
            if (!run.is_object() || runFailed(run)) continue;
            auto features = featuresOf(run);
            if (!features) continue;
            const std::string technique = textAt(run, {"technique"});
            if (!byTechnique.count(technique)) order.push_back(technique);
            byTechnique[technique].push_back({&run, std::move(*features)});
        }
    }
    json model = json::array();
    for (const std::string& technique : order)
        model.push_back(techniqueModel(results, technique, byTechnique[technique]));
    return model;
}

}  // namespace shadowlab::compare
