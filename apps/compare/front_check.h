#pragma once
// What the Pareto fronts of a report say about exactness, as checks a reader (or a test) can
// run on any report: on every main view (a still view), the front by the same-samples wrong
// fraction (interior and edge pixels) holds an IZB run, and the front by the shadow-only MAE
// holds an IZB run at 32 samples per pixel. Both follow from the IZB being exact on its
// samples, so a failing check means a measurement or a technique went wrong.

#include <string>
#include <vector>

#include "apps/compare/report_data.h"

namespace shadowlab::compare {

struct FrontCheck {
    std::string viewId;
    std::string metric;  // the error-time column (metrics_decl.h)
    std::string wanted;  // "izb", "izb at 32 spp"
    bool holds = false;  // a wanted run is on the (strict) Pareto front
    // A wanted run is weakly Pareto-optimal: no other run is strictly better in both time and
    // error. Differs from `holds` when a faster run ties its error (two exact techniques).
    bool weakly = false;
    std::vector<std::string> front;  // labels of the front's runs, by time
};

// Whether the Pareto front (costFront: debug runs left out) of `metric` over `runs` holds a
// run of `technique` with `spp` samples per pixel (0: any); the front's labels in `front`.
bool frontHolds(const std::vector<const Json*>& runs, const std::string& metric,
                const std::string& technique, int spp, std::vector<std::string>* front = nullptr);

// Whether a run of `technique` at `spp` (0: any) is weakly Pareto-optimal for `metric`.
bool weaklyOptimal(const std::vector<const Json*>& runs, const std::string& metric,
                   const std::string& technique, int spp);

// The three checks above on every still view of the report that has runs of the metric.
std::vector<FrontCheck> exactnessChecks(const ReportIndex& index);

}  // namespace shadowlab::compare
