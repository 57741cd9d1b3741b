#pragma once
// A linear cost model of a technique's GPU time: time = sum over features of coefficient *
// feature, fitted by non-negative least squares to the runs of one report. The features are
// exact work counters (for the IZB: triangles drawn, fragments that walk a list, warp-model
// steps, samples inserted), so a coefficient is the time one unit of that work costs on the
// report's device. There is no intercept: work that no counter counts (launch overhead, fixed
// clears) is not modelled, and shows as a lower R^2 instead of hiding in a constant. Non-negative
// because no work can save time; an unconstrained fit of correlated counters would trade a
// large positive coefficient against a negative one.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadowlab::compare {

struct CostFit {
    std::vector<std::string> features;
    // ms per unit of each feature (>= 0), in `features`' order; empty when not fitted.
    std::vector<double> coefficients;
    // 1 - SS_res / SS_tot, SS_tot about the mean of the times (so with no intercept it can be
    // negative: the model is worse than the mean). NaN when undefined: every time equal and the
    // fit not exact, or not fitted.
    double r2 = 0.0;
    size_t samples = 0;
    std::string status;  // "" when fitted, else one sentence why not
};

// The exact non-negative least-squares fit of `ms` (one per sample) on `rows` (one per sample,
// one value per feature): minimises sum (ms - row . coefficients)^2 over coefficients >= 0.
// Exact by enumeration: the optimum is the unconstrained least-squares solution on the set of
// its positive coefficients, so every subset of features (at most kMaxCostFeatures) is solved
// (Householder QR on columns scaled by their maximum), and the feasible one of least residual is
// kept, the smallest subset on a tie, so a feature that adds nothing gets exactly 0.
// Refuses, in `status` and without throwing: no sample, fewer samples than features, no or too
// many features, rows of the wrong length, values that are not finite.
CostFit fitNonNegative(const std::vector<std::string>& features,
                       const std::vector<std::vector<double>>& rows, const std::vector<double>& ms);

inline constexpr size_t kMaxCostFeatures = 12;  // 4096 subsets: still instant

// The IZB's work counters the report's model uses (results.h: a run's "counters").
inline constexpr std::array<const char*, 4> kCostFeatures = {
    "triangles_drawn", "traverse_fragments", "simt_steps_wN", "samples_inserted"};

// results.json's "cost_model" (schema in results.h) for a results document: per technique with
// runs that have every feature of kCostFeatures in their counters, a fit of the technique's
// time and one of each of its passes. An empty array when no technique has them.
nlohmann::json costModel(const nlohmann::json& results);

}  // namespace shadowlab::compare
