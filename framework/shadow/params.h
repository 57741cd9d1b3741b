#pragma once
// Technique parameters, declared once. A declaration carries everything the viewer panel, the
// command line (`--set izb.grid=2048`), scene/sweep files and report columns need, so no other
// place repeats a parameter's name, type or range.

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadowlab::shadow {

enum class ParamType {
    Bool,
    Int,
    Float,
    Enum,
    Resolution,  // a light-space (or map) resolution in texels; 0 = "auto" (technique decides)
};
const char* toString(ParamType type);

using ParamValue = std::variant<bool, int64_t, double, std::string>;

// The spellings of a boolean everywhere a user writes one (--set, sweep files, viewer configs,
// command-line switches): true/false, 1/0, yes/no, on/off, in any case. Empty when `text` is
// none of them.
std::optional<bool> parseBoolText(const std::string& text);

struct ParamDecl {
    std::string name;  // technique-local ("grid"); qualified as "<technique>.<name>"
    ParamType type = ParamType::Int;
    ParamValue defaultValue;
    double min = 0.0;  // Int, Float, Resolution (auto is always allowed for Resolution)
    double max = 0.0;
    std::vector<std::string> choices;  // Enum
    std::string help;
    bool reallocates = false;  // a change re-creates GPU resources (the viewer shows it)
    // The parameter applies only while parameter `param` of the same technique holds one of
    // `values` (as valueText writes them); elsewhere it is kept but read by nobody's code path.
    // The viewer hides it then, and `shadowlab techniques` says "applies when filter=pcf".
    // ParamSet's constructor checks that `param` is declared and every value is valid for it.
    struct Condition {
        std::string param;
        std::vector<std::string> values;
    };
    std::optional<Condition> appliesWhen;

    static ParamDecl boolean(std::string name, bool def, std::string help,
                             bool reallocates = false);
    static ParamDecl integer(std::string name, int64_t def, int64_t min, int64_t max,
                             std::string help, bool reallocates = false);
    static ParamDecl real(std::string name, double def, double min, double max, std::string help,
                          bool reallocates = false);
    static ParamDecl choice(std::string name, std::string def, std::vector<std::string> choices,
                            std::string help, bool reallocates = false);
    // An enum parameter whose choices are the names of a C++ enum E, declared once beside it
    // by `enumNames(E)` (found by argument-dependent lookup; see "Typed enums" below).
    template <typename E>
    static ParamDecl enumeration(std::string name, E def, std::string help,
                                 bool reallocates = false);
    // The same, offering only `values` of E (a technique that handles a subset).
    template <typename E>
    static ParamDecl enumerationOf(std::string name, E def, const std::vector<E>& values,
                                   std::string help, bool reallocates = false);
    static ParamDecl resolution(std::string name, int64_t def, int64_t min, int64_t max,
                                std::string help, bool reallocates = true);

    // This declaration with appliesWhen = {param, values}: ParamDecl::real(...).when("filter",
    // {"pcf"}).
    [[nodiscard]] ParamDecl when(std::string param, std::vector<std::string> values) const;
    // "applies when filter=pcf or poisson"; empty without a condition.
    std::string conditionText() const;

    // "64..8192 or auto", "one of: a, b", "true or false": used in every refusal message.
    std::string rangeText() const;
    std::string valueText(const ParamValue& v) const;
    // Parses and validates; throws ParamError naming `qualifiedName` and the valid range.
    ParamValue parse(const std::string& text, const std::string& qualifiedName) const;
    ParamValue fromJson(const nlohmann::json& j, const std::string& qualifiedName) const;
    void validate(const ParamValue& v, const std::string& qualifiedName) const;
};

class ParamError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

// The values of one technique's parameters, starting at the defaults.
class ParamSet {
  public:
    ParamSet() = default;
    ParamSet(std::string technique, const std::vector<ParamDecl>& decls);

    const std::string& technique() const { return m_technique; }
    const std::vector<ParamDecl>& decls() const { return m_decls; }

    // `name` is local ("grid") or qualified ("izb.grid"). Throws ParamError for an unknown name
    // (listing the known ones) or an invalid value (with the range).
    void set(const std::string& name, const std::string& text);
    void set(const std::string& name, const ParamValue& value);
    // "izb.grid=2048" or "grid=2048".
    void assign(const std::string& assignment);

    bool getBool(const std::string& name) const;
    // An enumeration<E> parameter as E. A choice with no value of E (a declaration made with
    // choice() and names E does not have) throws std::logic_error: never a silent default.
    template <typename E>
    E get(const std::string& name) const;
    int64_t getInt(const std::string& name) const;  // Int and Resolution
    double getFloat(const std::string& name) const;
    const std::string& getEnum(const std::string& name) const;
    const ParamValue& value(const std::string& name) const;
    // Whether `name`'s declared condition (ParamDecl::appliesWhen) holds for the current values;
    // true without one. Reads without marking anything queried (unqueried() stays exact).
    bool applies(const std::string& name) const;

    nlohmann::json toJson() const;  // {"grid": 2048, ...}, local names
    const ParamDecl& decl(const std::string& name) const;

    // The declared parameters no get*/value call has read from this set (or a copy it was
    // made from), in declaration order: Mitsuba's `unqueried`. The conformance suite fails a
    // parameter that no configuration of its technique reads.
    std::vector<std::string> unqueried() const;

  private:
    std::string localName(const std::string& name) const;
    void checkCondition(const ParamDecl& d) const;
    std::string m_technique;
    std::vector<ParamDecl> m_decls;
    std::map<std::string, ParamValue> m_values;
    mutable std::set<std::string> m_queried;  // local names read
};

// Declaration lists joined in order (a technique's own declarations around a shared block such
// as the shadow maps' filter parameters).
inline std::vector<ParamDecl> concatParams(std::vector<ParamDecl> a,
                                           const std::vector<ParamDecl>& b,
                                           const std::vector<ParamDecl>& c = {},
                                           const std::vector<ParamDecl>& d = {}) {
    for (const std::vector<ParamDecl>* part : {&b, &c, &d})
        a.insert(a.end(), part->begin(), part->end());
    return a;
}

// Typed enums. Beside the enum, in its namespace, one function gives every value its name:
//   enum class Filter { Hard, Pcf };
//   constexpr std::array<std::pair<Filter, const char*>, 2> enumNames(Filter) {
//       return {{{Filter::Hard, "hard"}, {Filter::Pcf, "pcf"}}};
//   }
// ParamDecl::enumeration<Filter>("filter", Filter::Pcf, "help") declares the choices from it and
// ParamSet::get<Filter>("filter") reads the value. Code that acts on the value switches over
// the enum without a default, so a value nobody handles is a compile error (-Werror=switch).
template <typename E>
ParamDecl ParamDecl::enumeration(std::string name, E def, std::string help, bool reallocates) {
    std::vector<std::string> choices;
    std::string defName;
    for (const auto& [value, text] : enumNames(E{})) {
        choices.emplace_back(text);
        if (value == def) defName = text;
    }
    return choice(std::move(name), defName, std::move(choices), std::move(help), reallocates);
}

template <typename E>
ParamDecl ParamDecl::enumerationOf(std::string name, E def, const std::vector<E>& values,
                                   std::string help, bool reallocates) {
    ParamDecl d = enumeration<E>(std::move(name), def, std::move(help), reallocates);
    d.choices.clear();
    for (const auto& [value, text] : enumNames(E{}))
        if (std::find(values.begin(), values.end(), value) != values.end())
            d.choices.emplace_back(text);
    return d;
}

template <typename E>
E ParamSet::get(const std::string& name) const {
    const std::string& text = getEnum(name);
    for (const auto& [value, n] : enumNames(E{}))
        if (text == n) return value;
    throw std::logic_error("parameter '" + m_technique + "." + name + "' holds '" + text +
                           "', which its enum has no value for");
}

}  // namespace shadowlab::shadow
