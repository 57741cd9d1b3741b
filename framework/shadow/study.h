#pragma once
// A study a technique declares: the comparison report's check of one of its claims, made from
// a report's runs alone. Per view and samples per pixel, runs that apply a treatment (some
// parameters off their baseline values) are set against one baseline run of the same technique
// with the same held parameters, and their work counters divided. The IZB's "layers and hot
// spot" (techniques/izb/izb_technique.cpp) is one; a technique declares its own in its
// TechniqueInfo, and results.json carries the declarations so that a report needs no
// technique's code to draw them.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadowlab::shadow {

// A test of one parameter's value as results.json holds it. Values that both read as numbers
// compare as numbers ("0" and "0.0" are equal), others as strings.
struct ParamTest {
    enum class Op { Equal, NotEqual };
    std::string param;  // unqualified ("fit"); qualified in toJson ("izb.fit")
    Op op = Op::Equal;
    std::string value;
    bool holds(const std::string& actual) const;
};

// A work counter a study divides, with the short name its columns use ("warp_steps").
struct StudyCounter {
    std::string counter;  // as the technique's counters name it: "simt_steps_w32"
    std::string label;    // "warp_steps": the CSV's <label>_cut / <label>_ratio, the page's words
};

struct StudyDecl {
    std::string name;   // lower-case: the CSV's file name (<name>.csv) and the page's anchor
    std::string title;  // the page's heading
    std::string claim;  // one paragraph: what the numbers test
    std::vector<ParamTest> baseline;   // a baseline run passes every test
    std::vector<ParamTest> treatment;  // a row's run passes at least one
    std::vector<std::string> held;     // a row holds the baseline's value of each
    // What a treatment changes by design: a baseline is chosen by how little its other
    // parameters differ from the group's common values, these left out. Shown after `held`.
    std::vector<std::string> varied;
    StudyCounter cut;                  // reported as baseline / run: the cost it should cut
    std::vector<StudyCounter> ratios;  // reported as run / baseline: what the cut costs
};

// {"technique", "name", "title", "claim", "baseline": [{"param", "op", "value"}], "treatment",
// "held", "varied", "cut": {"counter", "label"}, "ratios"}, parameter names qualified.
nlohmann::json toJson(const std::string& technique, const StudyDecl& study);
// Throws std::invalid_argument naming what is missing or malformed.
StudyDecl studyFromJson(const nlohmann::json& j);

}  // namespace shadowlab::shadow
