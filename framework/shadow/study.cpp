#include "framework/shadow/study.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace shadowlab::shadow {

namespace {

using nlohmann::json;

std::optional<double> asNumber(const std::string& text) {
    if (text.empty()) return std::nullopt;
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::string text(const json& j, const char* key) {
    if (!j.contains(key) || !j[key].is_string())
        throw std::invalid_argument(std::string("a study has no string '") + key + "'");
    return j[key].get<std::string>();
}

json testsJson(const std::string& prefix, const std::vector<ParamTest>& tests) {
    json out = json::array();
    for (const ParamTest& t : tests) {
        out.push_back({{"param", prefix + t.param},
                       {"op", t.op == ParamTest::Op::Equal ? "==" : "!="},
                       {"value", t.value}});
    }
    return out;
}

std::vector<ParamTest> testsFrom(const json& j, const char* key) {
    if (!j.contains(key) || !j[key].is_array())
        throw std::invalid_argument(std::string("a study has no list '") + key + "'");
    std::vector<ParamTest> out;
    for (const json& t : j[key]) {
        if (!t.is_object()) throw std::invalid_argument("a study's parameter test is no object");
        const std::string op = text(t, "op");
        if (op != "==" && op != "!=")
            throw std::invalid_argument("a study's test has op '" + op + "', not == or !=");
        out.push_back({text(t, "param"),
                       op == "==" ? ParamTest::Op::Equal : ParamTest::Op::NotEqual,
                       text(t, "value")});
    }
    return out;
}

std::vector<std::string> namesFrom(const json& j, const char* key) {
    if (!j.contains(key) || !j[key].is_array())
        throw std::invalid_argument(std::string("a study has no list '") + key + "'");
    std::vector<std::string> out;
    for (const json& n : j[key]) {
        if (!n.is_string())
            throw std::invalid_argument(std::string("a study's '") + key +
                                        "' holds something other than names");
        out.push_back(n.get<std::string>());
    }
    return out;
}

StudyCounter counterFrom(const json& j) {
    if (!j.is_object()) throw std::invalid_argument("a study's counter is no object");
    return {text(j, "counter"), text(j, "label")};
}

}  // namespace

bool ParamTest::holds(const std::string& actual) const {
    const auto a = asNumber(actual);
    const auto b = asNumber(value);
    const bool equal = a && b ? *a == *b : actual == value;
    return op == Op::Equal ? equal : !equal;
}

json toJson(const std::string& technique, const StudyDecl& s) {
    const std::string prefix = technique + ".";
    json held = json::array(), varied = json::array(), ratios = json::array();
    for (const std::string& p : s.held) held.push_back(prefix + p);
    for (const std::string& p : s.varied) varied.push_back(prefix + p);
    for (const StudyCounter& r : s.ratios)
        ratios.push_back({{"counter", r.counter}, {"label", r.label}});
    return {{"technique", technique},
            {"name", s.name},
            {"title", s.title},
            {"claim", s.claim},
            {"baseline", testsJson(prefix, s.baseline)},
            {"treatment", testsJson(prefix, s.treatment)},
            {"held", held},
            {"varied", varied},
            {"cut", {{"counter", s.cut.counter}, {"label", s.cut.label}}},
            {"ratios", ratios}};
}

StudyDecl studyFromJson(const json& j) {
    if (!j.is_object()) throw std::invalid_argument("a study is no object");
    StudyDecl s;
    s.name = text(j, "name");
    s.title = text(j, "title");
    s.claim = text(j, "claim");
    s.baseline = testsFrom(j, "baseline");
    s.treatment = testsFrom(j, "treatment");
    s.held = namesFrom(j, "held");
    s.varied = namesFrom(j, "varied");
    if (!j.contains("cut")) throw std::invalid_argument("a study has no 'cut'");
    s.cut = counterFrom(j["cut"]);
    if (!j.contains("ratios") || !j["ratios"].is_array())
        throw std::invalid_argument("a study has no list 'ratios'");
    for (const json& r : j["ratios"]) s.ratios.push_back(counterFrom(r));
    return s;
}

}  // namespace shadowlab::shadow
