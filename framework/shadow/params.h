#pragma once
// Technique parameters, declared once. A declaration carries everything the viewer panel, the
// command line (`--set izb.grid=2048`), scene/sweep files and report columns need, so no other
// place repeats a parameter's name, type or range.

#include <cstdint>
#include <map>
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

struct ParamDecl {
    std::string name;  // technique-local ("grid"); qualified as "<technique>.<name>"
    ParamType type = ParamType::Int;
    ParamValue defaultValue;
    double min = 0.0;  // Int, Float, Resolution (auto is always allowed for Resolution)
    double max = 0.0;
    std::vector<std::string> choices;  // Enum
    std::string help;
    bool reallocates = false;  // a change re-creates GPU resources (the viewer shows it)

    static ParamDecl boolean(std::string name, bool def, std::string help,
                             bool reallocates = false);
    static ParamDecl integer(std::string name, int64_t def, int64_t min, int64_t max,
                             std::string help, bool reallocates = false);
    static ParamDecl real(std::string name, double def, double min, double max, std::string help,
                          bool reallocates = false);
    static ParamDecl choice(std::string name, std::string def, std::vector<std::string> choices,
                            std::string help, bool reallocates = false);
    static ParamDecl resolution(std::string name, int64_t def, int64_t min, int64_t max,
                                std::string help, bool reallocates = true);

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
    int64_t getInt(const std::string& name) const;  // Int and Resolution
    double getFloat(const std::string& name) const;
    const std::string& getEnum(const std::string& name) const;
    const ParamValue& value(const std::string& name) const;

    nlohmann::json toJson() const;  // {"grid": 2048, ...}, local names
    const ParamDecl& decl(const std::string& name) const;

  private:
    std::string localName(const std::string& name) const;
    std::string m_technique;
    std::vector<ParamDecl> m_decls;
    std::map<std::string, ParamValue> m_values;
};

}  // namespace shadowlab::shadow
