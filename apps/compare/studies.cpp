#include "apps/compare/studies.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace shadowlab::compare {

namespace {

using shadow::ParamTest;
using shadow::StudyDecl;

std::string param(const Json& run, const std::string& name) {
    return textAt(run, {"params", name});
}

bool passes(const Json& run, const ParamTest& test) {
    return test.holds(param(run, test.param));
}

bool isBaseline(const StudyDecl& s, const Json& run) {
    return std::all_of(s.baseline.begin(), s.baseline.end(),
                       [&](const ParamTest& t) { return passes(run, t); });
}

bool isTreated(const StudyDecl& s, const Json& run) {
    return std::any_of(s.treatment.begin(), s.treatment.end(),
                       [&](const ParamTest& t) { return passes(run, t); });
}

std::optional<double> counter(const Json& run, const std::string& name) {
    return numberAt(run, {"counters", name});
}

// A measured run of the study's technique with every counter the study divides.
bool takesPart(const Study& study, const Json& run) {
    if (runFailed(run) || textAt(run, {"technique"}) != study.technique) return false;
    if (!numberAt(run, {"samples_per_pixel"})) return false;
    if (!counter(run, study.decl.cut.counter)) return false;
    return std::all_of(study.decl.ratios.begin(), study.decl.ratios.end(),
                       [&](const shadow::StudyCounter& c) { return counter(run, c.counter); });
}

std::optional<double> ratio(std::optional<double> numerator, std::optional<double> denominator) {
    if (!numerator || !denominator || *denominator <= 0.0) return std::nullopt;
    return *numerator / *denominator;
}

// The value of each parameter most of `group` holds (the smallest such value on a tie, so the
// choice does not depend on the order of the runs).
std::map<std::string, std::string> commonValues(const std::vector<const Json*>& group) {
    std::map<std::string, std::map<std::string, int>> counts;
    for (const Json* run : group) {
        for (const auto& [name, value] : stringPairs(*run, "params")) ++counts[name][value];
    }
    std::map<std::string, std::string> common;
    for (const auto& [name, values] : counts) {
        const auto most = std::max_element(values.begin(), values.end(),
                                           [](auto& a, auto& b) { return a.second < b.second; });
        common[name] = most->first;
    }
    return common;
}

const Json* chooseBaseline(const StudyDecl& s, const std::vector<const Json*>& group) {
    const std::map<std::string, std::string> common = commonValues(group);
    const Json* best = nullptr;
    size_t bestDifferences = 0;
    for (const Json* run : group) {
        if (!isBaseline(s, *run)) continue;
        size_t differences = 0;
        for (const auto& [name, value] : common) {
            const bool varied = std::find(s.varied.begin(), s.varied.end(), name) != s.varied.end();
            if (!varied && param(*run, name) != value) ++differences;
        }
        if (!best || differences < bestDifferences) {
            best = run;
            bestDifferences = differences;
        }
    }
    return best;
}

StudyRow row(const StudyDecl& s, const Json& run, const Json& baseline) {
    StudyRow r;
    r.run = &run;
    r.cut = ratio(counter(baseline, s.cut.counter), counter(run, s.cut.counter));
    for (const shadow::StudyCounter& c : s.ratios)
        r.ratios.push_back(ratio(counter(run, c.counter), counter(baseline, c.counter)));
    r.time = ratio(numberAt(run, {"timing", "technique_ms"}),
                   numberAt(baseline, {"timing", "technique_ms"}));
    return r;
}

bool holdsBaseline(const StudyDecl& s, const Json& run, const Json& baseline) {
    return std::all_of(s.held.begin(), s.held.end(),
                       [&](const std::string& p) { return param(run, p) == param(baseline, p); });
}

std::optional<StudyGroup> group(const StudyDecl& s, const Json& view,
                                const std::vector<const Json*>& runs, double spp) {
    StudyGroup out{&view, spp, chooseBaseline(s, runs), {}};
    if (!out.baseline) return std::nullopt;
    for (const Json* run : runs) {
        if (run == out.baseline || !isTreated(s, *run) || !holdsBaseline(s, *run, *out.baseline))
            continue;
        out.rows.push_back(row(s, *run, *out.baseline));
    }
    if (out.rows.empty()) return std::nullopt;
    return out;
}

void evaluate(const ReportIndex& index, Study& study) {
    for (const Json* view : index.views) {
        std::map<double, std::vector<const Json*>> bySpp;  // ascending samples per pixel
        for (const Json* run : index.runsOf(textAt(*view, {"id"}))) {
            if (takesPart(study, *run))
                bySpp[*numberAt(*run, {"samples_per_pixel"})].push_back(run);
        }
        for (const auto& [spp, runs] : bySpp) {
            if (auto g = group(study.decl, *view, runs, spp)) study.groups.push_back(std::move(*g));
        }
    }
}

}  // namespace

std::vector<Study> studies(const ReportIndex& index) {
    std::vector<Study> out;
    const Json* declared = findAt(*index.results, {"studies"});
    if (!declared || !declared->is_array()) return out;
    for (const Json& j : *declared) {
        Study study;
        try {
            study.decl = shadow::studyFromJson(j);
        } catch (const std::invalid_argument&) {
            continue;  // a hand-edited document: the other studies still show
        }
        study.technique = textAt(j, {"technique"});
        evaluate(index, study);
        out.push_back(std::move(study));
    }
    return out;
}

}  // namespace shadowlab::compare
