#include "apps/compare/front_check.h"

#include <algorithm>

#include "apps/compare/metrics_decl.h"

namespace shadowlab::compare {

bool frontHolds(const std::vector<const Json*>& runs, const std::string& metric,
                const std::string& technique, int spp, std::vector<std::string>* front) {
    const std::vector<CostRun> points = costRuns(runs, &errorTimeMetricNamed(metric));
    bool holds = false;
    for (size_t i : costFront(points)) {
        const Json& run = *points[i].run;
        if (front) front->push_back(textAt(run, {"label"}));
        const int runSpp = int(numberAt(run, {"samples_per_pixel"}).value_or(1));
        if (textAt(run, {"technique"}) == technique && (spp == 0 || runSpp == spp)) holds = true;
    }
    return holds;
}

bool weaklyOptimal(const std::vector<const Json*>& runs, const std::string& metric,
                   const std::string& technique, int spp) {
    const std::vector<CostRun> points = costRuns(runs, &errorTimeMetricNamed(metric));
    for (const CostRun& p : points) {
        const int runSpp = int(numberAt(*p.run, {"samples_per_pixel"}).value_or(1));
        if (p.debug || textAt(*p.run, {"technique"}) != technique || (spp && runSpp != spp))
            continue;
        const bool beaten = std::any_of(points.begin(), points.end(), [&](const CostRun& o) {
            return !o.debug && o.cost.time < p.cost.time && o.cost.error < p.cost.error;
        });
        if (!beaten) return true;
    }
    return false;
}

std::vector<FrontCheck> exactnessChecks(const ReportIndex& index) {
    struct Wanted {
        const char* metric;
        int spp;
        const char* text;
    };
    constexpr Wanted kChecks[] = {{"same_interior_wrong_fraction", 0, "izb"},
                                  {"same_edge_wrong_fraction", 0, "izb"},
                                  {"shadow_all_mae", 32, "izb at 32 spp"}};
    std::vector<FrontCheck> checks;
    for (const Json* view : index.views) {
        if (findAt(*view, {"sequence"})) continue;
        const std::string id = textAt(*view, {"id"});
        for (const Wanted& w : kChecks) {
            FrontCheck c{id, w.metric, w.text, false, {}};
            c.holds = frontHolds(index.runsOf(id), w.metric, "izb", w.spp, &c.front);
            c.weakly = weaklyOptimal(index.runsOf(id), w.metric, "izb", w.spp);
            if (!c.front.empty()) checks.push_back(std::move(c));
        }
    }
    return checks;
}

}  // namespace shadowlab::compare
