#include "framework/shadow/params.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace shadowlab::shadow {

namespace {

std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

bool parseInt(const std::string& text, int64_t& out) {
    if (text.empty()) return false;
    size_t used = 0;
    try {
        long long v = std::stoll(text, &used, 10);
        out = v;
    } catch (const std::exception&) {
        return false;
    }
    return used == text.size();
}

bool parseFloat(const std::string& text, double& out) {
    if (text.empty()) return false;
    size_t used = 0;
    try {
        out = std::stod(text, &used);
    } catch (const std::exception&) {
        return false;
    }
    return used == text.size();
}

}  // namespace

std::optional<bool> parseBoolText(const std::string& text) {
    std::string lower = text;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (lower == "true" || lower == "1" || lower == "yes" || lower == "on") return true;
    if (lower == "false" || lower == "0" || lower == "no" || lower == "off") return false;
    return std::nullopt;
}

const char* toString(ParamType type) {
    switch (type) {
        case ParamType::Bool:
            return "bool";
        case ParamType::Int:
            return "int";
        case ParamType::Float:
            return "float";
        case ParamType::Enum:
            return "enum";
        case ParamType::Resolution:
            return "resolution";
    }
    return "?";
}

ParamDecl ParamDecl::boolean(std::string name, bool def, std::string help, bool reallocates) {
    ParamDecl d;
    d.name = std::move(name);
    d.type = ParamType::Bool;
    d.defaultValue = def;
    d.help = std::move(help);
    d.reallocates = reallocates;
    return d;
}

ParamDecl ParamDecl::integer(std::string name, int64_t def, int64_t min, int64_t max,
                             std::string help, bool reallocates) {
    ParamDecl d;
    d.name = std::move(name);
    d.type = ParamType::Int;
    d.defaultValue = def;
    d.min = double(min);
    d.max = double(max);
    d.help = std::move(help);
    d.reallocates = reallocates;
    return d;
}

ParamDecl ParamDecl::real(std::string name, double def, double min, double max, std::string help,
                          bool reallocates) {
    ParamDecl d;
    d.name = std::move(name);
    d.type = ParamType::Float;
    d.defaultValue = def;
    d.min = min;
    d.max = max;
    d.help = std::move(help);
    d.reallocates = reallocates;
    return d;
}

ParamDecl ParamDecl::choice(std::string name, std::string def, std::vector<std::string> choices,
                            std::string help, bool reallocates) {
    ParamDecl d;
    d.name = std::move(name);
    d.type = ParamType::Enum;
    d.defaultValue = std::move(def);
    d.choices = std::move(choices);
    d.help = std::move(help);
    d.reallocates = reallocates;
    return d;
}

ParamDecl ParamDecl::resolution(std::string name, int64_t def, int64_t min, int64_t max,
                                std::string help, bool reallocates) {
    ParamDecl d = integer(std::move(name), def, min, max, std::move(help), reallocates);
    d.type = ParamType::Resolution;
    return d;
}

ParamDecl ParamDecl::when(std::string param, std::vector<std::string> values) const {
    ParamDecl d = *this;
    d.appliesWhen = Condition{std::move(param), std::move(values)};
    return d;
}

std::string ParamDecl::conditionText() const {
    if (!appliesWhen) return "";
    std::string text = "applies when " + appliesWhen->param + "=";
    for (size_t i = 0; i < appliesWhen->values.size(); ++i)
        text += (i == 0 ? "" : " or ") + appliesWhen->values[i];
    return text;
}

std::string ParamDecl::rangeText() const {
    switch (type) {
        case ParamType::Bool:
            return "true or false";
        case ParamType::Int:
            return formatNumber(min) + ".." + formatNumber(max);
        case ParamType::Float:
            return formatNumber(min) + ".." + formatNumber(max);
        case ParamType::Resolution:
            return formatNumber(min) + ".." + formatNumber(max) + " or auto";
        case ParamType::Enum: {
            std::string s = "one of: ";
            for (size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
            return s;
        }
    }
    return "";
}

std::string ParamDecl::valueText(const ParamValue& v) const {
    if (auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    if (auto* i = std::get_if<int64_t>(&v)) {
        if (type == ParamType::Resolution && *i == 0) return "auto";
        return std::to_string(*i);
    }
    if (auto* f = std::get_if<double>(&v)) return formatNumber(*f);
    return std::get<std::string>(v);
}

void ParamDecl::validate(const ParamValue& v, const std::string& qualified) const {
    auto refuse = [&](const std::string& got) {
        throw ParamError("parameter '" + qualified + "' must be " + rangeText() + ", got " + got);
    };
    switch (type) {
        case ParamType::Bool:
            if (!std::holds_alternative<bool>(v)) refuse("a non-boolean value");
            return;
        case ParamType::Int:
        case ParamType::Resolution: {
            if (!std::holds_alternative<int64_t>(v)) refuse("a non-integer value");
            int64_t i = std::get<int64_t>(v);
            if (type == ParamType::Resolution && i == 0) return;
            if (double(i) < min || double(i) > max) refuse(std::to_string(i));
            return;
        }
        case ParamType::Float: {
            if (!std::holds_alternative<double>(v)) refuse("a non-number value");
            double f = std::get<double>(v);
            if (!std::isfinite(f) || f < min || f > max) refuse(formatNumber(f));
            return;
        }
        case ParamType::Enum: {
            if (!std::holds_alternative<std::string>(v)) refuse("a non-string value");
            const std::string& s = std::get<std::string>(v);
            if (std::find(choices.begin(), choices.end(), s) == choices.end())
                refuse("'" + s + "'");
            return;
        }
    }
}

ParamValue ParamDecl::parse(const std::string& text, const std::string& qualified) const {
    ParamValue v;
    auto bad = [&]() -> ParamValue {
        const std::string also = type == ParamType::Bool ? " (or 1/0, yes/no, on/off)" : "";
        throw ParamError("parameter '" + qualified + "' must be " + rangeText() + also + ", got '" +
                         text + "'");
    };
    switch (type) {
        case ParamType::Bool:
            if (const std::optional<bool> b = parseBoolText(text))
                v = *b;
            else
                return bad();
            break;
        case ParamType::Int:
        case ParamType::Resolution: {
            int64_t i = 0;
            if (type == ParamType::Resolution && text == "auto")
                i = 0;
            else if (!parseInt(text, i))
                return bad();
            v = i;
            break;
        }
        case ParamType::Float: {
            double f = 0;
            if (!parseFloat(text, f)) return bad();
            v = f;
            break;
        }
        case ParamType::Enum:
            v = text;
            break;
    }
    validate(v, qualified);
    return v;
}

ParamValue ParamDecl::fromJson(const nlohmann::json& j, const std::string& qualified) const {
    if (j.is_string()) return parse(j.get<std::string>(), qualified);
    // A number where text is expected reads as its text: 0/1 for a boolean, 32 for the enum
    // choice "32" (izb.spp), as on the command line.
    if ((type == ParamType::Bool || type == ParamType::Enum) && j.is_number_integer())
        return parse(j.dump(), qualified);
    ParamValue v;
    if (type == ParamType::Bool && j.is_boolean())
        v = j.get<bool>();
    else if ((type == ParamType::Int || type == ParamType::Resolution) && j.is_number_integer())
        v = j.get<int64_t>();
    else if (type == ParamType::Float && j.is_number())
        v = j.get<double>();
    else
        throw ParamError("parameter '" + qualified + "' must be " + rangeText() + ", got " +
                         j.dump());
    validate(v, qualified);
    return v;
}

ParamSet::ParamSet(std::string technique, const std::vector<ParamDecl>& decls)
    : m_technique(std::move(technique)), m_decls(decls) {
    for (const ParamDecl& d : m_decls) {
        d.validate(d.defaultValue,
                   m_technique + "." + d.name);  // a bad default is a programming error
        m_values[d.name] = d.defaultValue;
    }
    for (const ParamDecl& d : m_decls) checkCondition(d);
}

// A condition names a declared parameter other than its own and values valid for it: a
// programming error otherwise.
void ParamSet::checkCondition(const ParamDecl& d) const {
    if (!d.appliesWhen) return;
    const std::string where = m_technique + "." + d.name;
    const ParamDecl::Condition& c = *d.appliesWhen;
    const auto on = std::find_if(m_decls.begin(), m_decls.end(),
                                 [&](const ParamDecl& o) { return o.name == c.param; });
    if (on == m_decls.end() || c.param == d.name || c.values.empty())
        throw std::logic_error("parameter '" + where + "' applies when '" + c.param +
                               "' has some value, which is no other parameter of '" + m_technique +
                               "' (or no value is given)");
    for (const std::string& v : c.values) {
        try {
            (void)on->parse(v, m_technique + "." + c.param);
        } catch (const ParamError& e) {
            throw std::logic_error("parameter '" + where + "' applies when: " + e.what());
        }
    }
}

bool ParamSet::applies(const std::string& name) const {
    const ParamDecl& d = decl(name);
    if (!d.appliesWhen) return true;
    const ParamDecl& on = decl(d.appliesWhen->param);
    const ParamValue& now = m_values.at(on.name);
    const std::string qualified = m_technique + "." + on.name;
    // Values compared parsed, so "yes" in a condition means what --set yes means.
    return std::any_of(d.appliesWhen->values.begin(), d.appliesWhen->values.end(),
                       [&](const std::string& v) { return on.parse(v, qualified) == now; });
}

std::string ParamSet::localName(const std::string& name) const {
    std::string local = name;
    std::string prefix = m_technique + ".";
    if (name.rfind(prefix, 0) == 0) {
        local = name.substr(prefix.size());
    } else if (name.find('.') != std::string::npos) {
        throw ParamError("parameter '" + name + "' does not belong to technique '" + m_technique +
                         "'");
    }
    if (!m_values.count(local)) {
        std::string known;
        for (const ParamDecl& d : m_decls)
            known += (known.empty() ? "" : ", ") + m_technique + "." + d.name;
        throw ParamError("technique '" + m_technique + "' has no parameter '" + name + "'" +
                         (known.empty() ? " (it has none)" : " (known: " + known + ")"));
    }
    return local;
}

const ParamDecl& ParamSet::decl(const std::string& name) const {
    std::string local = localName(name);
    return *std::find_if(m_decls.begin(), m_decls.end(),
                         [&](const ParamDecl& d) { return d.name == local; });
}

void ParamSet::set(const std::string& name, const std::string& text) {
    const ParamDecl& d = decl(name);
    m_values[d.name] = d.parse(text, m_technique + "." + d.name);
}

void ParamSet::set(const std::string& name, const ParamValue& value) {
    const ParamDecl& d = decl(name);
    d.validate(value, m_technique + "." + d.name);
    m_values[d.name] = value;
}

void ParamSet::assign(const std::string& assignment) {
    size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
        throw ParamError("'" + assignment + "' is not of the form NAME=VALUE");
    }
    set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

const ParamValue& ParamSet::value(const std::string& name) const {
    const std::string local = localName(name);
    m_queried.insert(local);
    return m_values.at(local);
}

std::vector<std::string> ParamSet::unqueried() const {
    std::vector<std::string> out;
    for (const ParamDecl& d : m_decls)
        if (!m_queried.count(d.name)) out.push_back(d.name);
    return out;
}

bool ParamSet::getBool(const std::string& name) const {
    return std::get<bool>(value(name));
}
int64_t ParamSet::getInt(const std::string& name) const {
    return std::get<int64_t>(value(name));
}
double ParamSet::getFloat(const std::string& name) const {
    return std::get<double>(value(name));
}
const std::string& ParamSet::getEnum(const std::string& name) const {
    return std::get<std::string>(value(name));
}

nlohmann::json ParamSet::toJson() const {
    nlohmann::json j = nlohmann::json::object();
    for (const ParamDecl& d : m_decls) {
        const ParamValue& v = m_values.at(d.name);
        if (auto* b = std::get_if<bool>(&v))
            j[d.name] = *b;
        else if (auto* i = std::get_if<int64_t>(&v)) {
            if (d.type == ParamType::Resolution && *i == 0)
                j[d.name] = "auto";
            else
                j[d.name] = *i;
        } else if (auto* f = std::get_if<double>(&v))
            j[d.name] = *f;
        else
            j[d.name] = std::get<std::string>(v);
    }
    return j;
}

}  // namespace shadowlab::shadow
