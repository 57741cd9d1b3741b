#pragma once
// The report's studies (framework/shadow/study.h): each technique's declared checks of its
// claims, read from results.json's "studies" and evaluated on its runs. Made from results.json
// alone, for the Cost model section's tables (report_html_cost.cpp) and one <name>.csv per study
// (report_csv.h).

#include <optional>
#include <string>
#include <vector>

#include "apps/compare/report_data.h"
#include "framework/shadow/study.h"

namespace shadowlab::compare {

// Every ratio is absent when its denominator is not > 0 (or the counter or timing is missing).
struct StudyRow {
    const Json* run = nullptr;
    std::optional<double> cut;                  // the baseline's cut counter / the run's
    std::vector<std::optional<double>> ratios;  // per declared ratio: the run's / the baseline's
    std::optional<double> time;                 // the run's timing.technique_ms / the baseline's
};

struct StudyGroup {
    const Json* view = nullptr;
    double samplesPerPixel = 1.0;
    const Json* baseline = nullptr;
    std::vector<StudyRow> rows;  // in document order, never empty
};

struct Study {
    std::string technique;
    shadow::StudyDecl decl;  // parameter names qualified, as results.json holds them
    std::vector<StudyGroup> groups;
};

// Per study in results.json (a malformed declaration is left out; one without groups kept), per
// view (document order) and samples-per-pixel value (ascending): the baseline is a measured run of
// the technique that passes every baseline test; where several do, the one whose parameters (the
// varied ones aside) differ least from the values most of the group's runs hold, as results.json
// does not say which values are defaults; the first on a tie. The rows are the group's other
// measured runs that pass a treatment test and hold the baseline's held parameters. Only runs with
// every counter the study divides take part; a group without a baseline or without rows is left
// out.
std::vector<Study> studies(const ReportIndex& index);

}  // namespace shadowlab::compare
