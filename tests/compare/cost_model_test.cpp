// The non-negative least-squares cost model (apps/compare/cost_model.h) and the "cost_model"
// a results document gets from it, without a GPU.

#include "apps/compare/cost_model.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "apps/compare/results.h"

namespace shadowlab::compare {
namespace {

using nlohmann::json;
using Rows = std::vector<std::vector<double>>;

// Deterministic values in [lo, hi): the tests must not depend on a library's generator.
class Lcg {
  public:
    double next(double lo, double hi) {
        m_state = m_state * 6364136223846793005ull + 1442695040888963407ull;
        return lo + (hi - lo) * double(m_state >> 11) / double(1ull << 53);
    }

  private:
    uint64_t m_state = 12345;
};

std::vector<double> times(const Rows& rows, const std::vector<double>& coefficients) {
    std::vector<double> ms;
    for (const auto& row : rows) {
        double t = 0.0;
        for (size_t f = 0; f < row.size(); ++f) t += row[f] * coefficients[f];
        ms.push_back(t);
    }
    return ms;
}

double residual(const Rows& rows, const std::vector<double>& ms, const std::vector<double>& c) {
    const std::vector<double> fitted = times(rows, c);
    double ss = 0.0;
    for (size_t i = 0; i < ms.size(); ++i) ss += (ms[i] - fitted[i]) * (ms[i] - fitted[i]);
    return ss;
}

// Ordinary least squares on the columns `cols` by the normal equations and Gaussian elimination
// with partial pivoting: a second, independent solver to check the fit against. Empty when
// singular.
std::vector<double> normalEquations(const Rows& rows, const std::vector<double>& ms,
                                    const std::vector<size_t>& cols) {
    const size_t p = cols.size();
    std::vector<std::vector<double>> m(p, std::vector<double>(p + 1, 0.0));
    for (size_t i = 0; i < rows.size(); ++i) {
        for (size_t a = 0; a < p; ++a) {
            for (size_t b = 0; b < p; ++b) m[a][b] += rows[i][cols[a]] * rows[i][cols[b]];
            m[a][p] += rows[i][cols[a]] * ms[i];
        }
    }
    for (size_t c = 0; c < p; ++c) {
        size_t pivot = c;
        for (size_t r = c + 1; r < p; ++r)
            if (std::abs(m[r][c]) > std::abs(m[pivot][c])) pivot = r;
        std::swap(m[c], m[pivot]);
        if (std::abs(m[c][c]) < 1e-300) return {};
        for (size_t r = 0; r < p; ++r) {
            if (r == c) continue;
            const double f = m[r][c] / m[c][c];
            for (size_t k = c; k <= p; ++k) m[r][k] -= f * m[c][k];
        }
    }
    std::vector<double> x(p);
    for (size_t c = 0; c < p; ++c) x[c] = m[c][p] / m[c][c];
    return x;
}

// The constrained optimum by brute force: every subset solved unconstrained, the feasible one
// of least residual.
std::vector<double> bruteForce(const Rows& rows, const std::vector<double>& ms, size_t k) {
    std::vector<double> best(k, 0.0);
    double bestSs = residual(rows, ms, best);
    for (unsigned mask = 1; mask < (1u << k); ++mask) {
        std::vector<size_t> cols;
        for (size_t f = 0; f < k; ++f)
            if (mask & (1u << f)) cols.push_back(f);
        const std::vector<double> x = normalEquations(rows, ms, cols);
        if (x.empty() || std::any_of(x.begin(), x.end(), [](double v) { return v < 0.0; }))
            continue;
        std::vector<double> c(k, 0.0);
        for (size_t i = 0; i < cols.size(); ++i) c[cols[i]] = x[i];
        const double ss = residual(rows, ms, c);
        if (ss < bestSs) {
            bestSs = ss;
            best = c;
        }
    }
    return best;
}

const std::vector<std::string> kFour = {"triangles_drawn", "traverse_fragments", "simt_steps_wN",
                                        "samples_inserted"};

TEST(CostModel, RecoversKnownCoefficientsOfExactData) {
    // Counters of very different magnitudes, as the IZB's are; ms per unit of each.
    const std::vector<double> truth = {2e-6, 5e-7, 3e-8, 1e-6};
    Lcg lcg;
    Rows rows;
    for (int i = 0; i < 12; ++i) {
        rows.push_back(
            {lcg.next(1e4, 1e5), lcg.next(1e5, 2e6), lcg.next(1e6, 5e7), lcg.next(1e4, 3e5)});
    }
    const CostFit fit = fitNonNegative(kFour, rows, times(rows, truth));
    ASSERT_EQ(fit.status, "");
    EXPECT_EQ(fit.samples, 12u);
    EXPECT_EQ(fit.features, kFour);
    ASSERT_EQ(fit.coefficients.size(), 4u);
    for (size_t f = 0; f < 4; ++f)
        EXPECT_NEAR(fit.coefficients[f], truth[f], 1e-9 * truth[f]) << kFour[f];
    EXPECT_NEAR(fit.r2, 1.0, 1e-12);
}

TEST(CostModel, AZeroCoefficientIsExactlyZero) {
    const std::vector<double> truth = {0.5, 0.0, 0.25};
    const Rows rows = {{1, 2, 3}, {2, 1, 5}, {4, 4, 1}, {3, 7, 2}, {5, 1, 1}};
    const CostFit fit = fitNonNegative({"a", "b", "c"}, rows, times(rows, truth));
    ASSERT_EQ(fit.status, "");
    EXPECT_EQ(fit.coefficients[1], 0.0);
    EXPECT_NEAR(fit.coefficients[0], 0.5, 1e-12);
    EXPECT_NEAR(fit.coefficients[2], 0.25, 1e-12);
}

TEST(CostModel, NegativeUnconstrainedCoefficientGivesTheConstrainedOptimum) {
    // time grows with a and falls with b: unconstrained, b's coefficient is negative.
    Lcg lcg;
    Rows rows;
    std::vector<double> ms;
    for (int i = 0; i < 10; ++i) {
        const double a = lcg.next(1, 10), b = lcg.next(1, 10), c = lcg.next(0, 3);
        rows.push_back({a, b, c});
        ms.push_back(2.0 * a - 0.7 * b + 0.3 * c + lcg.next(-0.05, 0.05));
    }
    const std::vector<double> unconstrained = normalEquations(rows, ms, {0, 1, 2});
    ASSERT_EQ(unconstrained.size(), 3u);
    ASSERT_LT(unconstrained[1], 0.0);

    const CostFit fit = fitNonNegative({"a", "b", "c"}, rows, ms);
    ASSERT_EQ(fit.status, "");
    EXPECT_EQ(fit.coefficients[1], 0.0);
    const std::vector<double> expected = bruteForce(rows, ms, 3);
    for (size_t f = 0; f < 3; ++f) EXPECT_NEAR(fit.coefficients[f], expected[f], 1e-9) << f;
    // No feasible point does better (KKT by sampling around the optimum and far from it).
    const double ss = residual(rows, ms, fit.coefficients);
    for (int t = 0; t < 2000; ++t) {
        std::vector<double> c = fit.coefficients;
        const double radius = t < 1000 ? 1e-3 : 3.0;
        for (double& v : c) v = std::max(0.0, v + lcg.next(-radius, radius));
        EXPECT_GE(residual(rows, ms, c), ss * (1.0 - 1e-12));
    }
}

TEST(CostModel, MatchesBruteForceOnRandomProblems) {
    Lcg lcg;
    for (int problem = 0; problem < 50; ++problem) {
        const size_t k = 1 + size_t(problem % 5);
        Rows rows;
        std::vector<double> ms;
        for (size_t i = 0; i < k + 4; ++i) {
            std::vector<double> row;
            for (size_t f = 0; f < k; ++f) row.push_back(lcg.next(0, 100));
            rows.push_back(row);
            ms.push_back(lcg.next(-10, 100));
        }
        std::vector<std::string> names;
        for (size_t f = 0; f < k; ++f) names.push_back("f" + std::to_string(f));
        const CostFit fit = fitNonNegative(names, rows, ms);
        ASSERT_EQ(fit.status, "") << problem;
        const std::vector<double> expected = bruteForce(rows, ms, k);
        EXPECT_NEAR(residual(rows, ms, fit.coefficients), residual(rows, ms, expected),
                    1e-9 * (1.0 + residual(rows, ms, expected)))
            << problem;
        for (double c : fit.coefficients) EXPECT_GE(c, 0.0) << problem;
    }
}

TEST(CostModel, RSquaredByHand) {
    // time = c * x over (1, 1), (2, 2), (3, 4): c = 17/14, SS_res = 5/14, SS_tot = 14/3.
    const CostFit fit = fitNonNegative({"x"}, {{1}, {2}, {3}}, {1, 2, 4});
    ASSERT_EQ(fit.status, "");
    EXPECT_NEAR(fit.coefficients[0], 17.0 / 14.0, 1e-14);
    EXPECT_NEAR(fit.r2, 181.0 / 196.0, 1e-14);
    // Exact data: 1.
    EXPECT_NEAR(fitNonNegative({"x"}, {{1}, {2}, {3}}, {2, 4, 6}).r2, 1.0, 1e-15);
    // Constant times that the model cannot reach: undefined.
    EXPECT_TRUE(std::isnan(fitNonNegative({"x"}, {{1}, {2}, {3}}, {5, 5, 5}).r2));
}

TEST(CostModel, RefusesWithOneSentence) {
    const auto refused = [](const CostFit& fit) {
        EXPECT_FALSE(fit.status.empty());
        EXPECT_EQ(fit.status.back(), '.') << fit.status;
        EXPECT_TRUE(fit.coefficients.empty()) << fit.status;
        EXPECT_TRUE(std::isnan(fit.r2)) << fit.status;
        return fit.status;
    };
    EXPECT_NE(refused(fitNonNegative(kFour, {{1, 2, 3, 4}, {2, 3, 4, 5}}, {1, 2})).find("samples"),
              std::string::npos);
    EXPECT_EQ(fitNonNegative(kFour, {{1, 2, 3, 4}, {2, 3, 4, 5}}, {1, 2}).samples, 2u);
    refused(fitNonNegative(kFour, {}, {}));
    refused(fitNonNegative({}, {{}}, {1}));
    refused(fitNonNegative({"a"}, {{1}, {2}}, {1}));
    refused(fitNonNegative({"a", "b"}, {{1, 2}, {2}}, {1, 2}));
    refused(fitNonNegative({"a"}, {{1}, {std::numeric_limits<double>::infinity()}}, {1, 2}));
}

TEST(CostModel, ZeroColumnGetsZero) {
    const CostFit fit = fitNonNegative({"a", "never"}, {{1, 0}, {2, 0}, {3, 0}}, {3, 6, 9});
    ASSERT_EQ(fit.status, "");
    EXPECT_NEAR(fit.coefficients[0], 3.0, 1e-14);
    EXPECT_EQ(fit.coefficients[1], 0.0);
}

// A run as results.json holds it, with the IZB's counters and exact linear times.
json izbRun(int index, double tri, double frag, double steps, double samples) {
    const double traverse = 1e-6 * tri + 2e-7 * frag + 4e-8 * steps;
    const double build = 5e-7 * samples;
    return {{"id", "r" + std::to_string(index)},
            {"index", index},
            {"technique", "izb"},
            {"failed", false},
            {"timing",
             {{"technique_ms", traverse + build},
              {"passes",
               {{{"name", "izb.build"}, {"median_ms", build}},
                {{"name", "izb.traverse"}, {"median_ms", traverse}}}}}},
            {"counters",
             {{"triangles_drawn", tri},
              {"traverse_fragments", frag},
              {"simt_steps_wN", steps},
              {"simt_steps_w32", steps * 2},
              {"subgroup_size", 32},
              {"samples_inserted", samples}}}};
}

json documentWithCounters() {
    json runs = json::array();
    Lcg lcg;
    for (int i = 0; i < 8; ++i) {
        runs.push_back(izbRun(i, lcg.next(1e3, 1e5), lcg.next(1e4, 1e6), lcg.next(1e5, 1e7),
                              lcg.next(1e4, 1e5)));
    }
    runs.push_back({{"id", "r8"}, {"index", 8}, {"technique", "izb"}, {"failed", true}});
    json old = izbRun(9, 1, 1, 1, 1);  // a record from before the counters: left out
    old["counters"].erase("samples_inserted");
    old["timing"]["technique_ms"] = 1e3;
    runs.push_back(old);
    runs.push_back({{"id", "r10"},
                    {"index", 10},
                    {"technique", "shadowmap"},
                    {"failed", false},
                    {"timing", {{"technique_ms", 1.0}}},
                    {"counters", {{"texels", 4}}}});
    json extra = izbRun(11, 2e4, 2e5, 2e6, 0);  // no build pass: its build fit skips it
    extra["timing"]["passes"].erase(0);
    runs.push_back(extra);
    return {{"header", {{"device", "Test GPU"}}}, {"runs", runs}};
}

TEST(CostModel, DocumentFitsEveryPassOfTheTechniqueWithCounters) {
    const json model = costModel(documentWithCounters());
    ASSERT_EQ(model.size(), 1u) << model.dump(1);  // the shadow map has no counters
    const json& izb = model[0];
    EXPECT_EQ(izb["technique"], "izb");
    EXPECT_EQ(izb["device"], "Test GPU");
    EXPECT_EQ(izb["features"], json(kFour));
    EXPECT_EQ(izb["subgroup_size"], 32);
    ASSERT_EQ(izb["fits"].size(), 3u);
    const json& total = izb["fits"][0];
    EXPECT_EQ(total["pass"], "technique");
    EXPECT_EQ(total["runs"], 9);
    EXPECT_EQ(total["status"], "");
    EXPECT_NEAR(total["r2"].get<double>(), 1.0, 1e-12);
    const std::map<std::string, double> expected = {{"triangles_drawn", 1e-6},
                                                    {"traverse_fragments", 2e-7},
                                                    {"simt_steps_wN", 4e-8},
                                                    {"samples_inserted", 5e-7}};
    for (const auto& [name, ms] : expected)
        EXPECT_NEAR(total["coefficients"][name].get<double>(), ms, 1e-9 * ms) << name;

    EXPECT_EQ(izb["fits"][1]["pass"], "izb.build");
    EXPECT_EQ(izb["fits"][1]["runs"], 8);
    EXPECT_NEAR(izb["fits"][1]["coefficients"]["samples_inserted"].get<double>(), 5e-7, 1e-15);
    EXPECT_EQ(izb["fits"][1]["coefficients"]["triangles_drawn"], 0.0);
    EXPECT_EQ(izb["fits"][2]["pass"], "izb.traverse");
    EXPECT_EQ(izb["fits"][2]["runs"], 9);
    EXPECT_EQ(izb["fits"][2]["coefficients"]["samples_inserted"], 0.0);

    json noCounters = documentWithCounters();
    for (json& run : noCounters["runs"]) run.erase("counters");
    EXPECT_TRUE(costModel(noCounters).empty());
    EXPECT_TRUE(costModel(json::object()).empty());
}

TEST(CostModel, DocumentRefusesTooFewRunsAndMixedDevices) {
    json doc = documentWithCounters();
    doc["runs"] = json::array({doc["runs"][0], doc["runs"][1]});
    const json few = costModel(doc)[0]["fits"][0];
    EXPECT_EQ(few["runs"], 2);
    EXPECT_TRUE(few["r2"].is_null());
    EXPECT_TRUE(few["coefficients"].empty());
    EXPECT_NE(few["status"].get<std::string>().find("samples"), std::string::npos);

    json merged = documentWithCounters();
    merged["header"]["merged_from"] = {{{"dir", "a"}, {"device", "GPU A"}},
                                       {{"dir", "b"}, {"device", "GPU B"}}};
    for (const json& fit : costModel(merged)[0]["fits"]) {
        EXPECT_NE(fit["status"].get<std::string>().find("2 devices"), std::string::npos);
        EXPECT_TRUE(fit["coefficients"].empty());
    }
}

TEST(CostModel, WithoutTimingsDropsTheModel) {
    json doc = documentWithCounters();
    doc["cost_model"] = costModel(doc);
    EXPECT_FALSE(withoutTimings(doc).contains("cost_model"));
}

}  // namespace
}  // namespace shadowlab::compare
