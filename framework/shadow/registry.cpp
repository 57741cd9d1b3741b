#include "framework/shadow/registry.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace shadowlab::shadow {

Registry& Registry::instance() {
    static Registry registry;  // function-local: safe from static-initialisation order
    return registry;
}

bool Registry::add(TechniqueInfo info) {
    if (info.name.empty() || info.name.find_first_of(". =") != std::string::npos) {
        throw std::logic_error("technique name '" + info.name +
                               "' must be non-empty without '.', '=' or spaces");
    }
    if (find(info.name))
        throw std::logic_error("technique '" + info.name + "' is registered twice");
    if (!info.create) throw std::logic_error("technique '" + info.name + "' has no factory");
    ParamSet check(info.name, info.params);  // validates every default
    m_techniques.push_back(std::move(info));
    return true;
}

const TechniqueInfo* Registry::find(const std::string& name) const {
    for (const TechniqueInfo& t : m_techniques)
        if (t.name == name) return &t;
    return nullptr;
}

const TechniqueInfo& Registry::get(const std::string& name) const {
    if (const TechniqueInfo* t = find(name)) return *t;
    std::string known;
    for (const TechniqueInfo* t : all()) known += (known.empty() ? "" : ", ") + t->name;
    throw std::invalid_argument("unknown technique '" + name + "' (known: " + known + ")");
}

void Registry::check(const ParamSet& params) const {
    const TechniqueInfo& info = get(params.technique());
    if (info.check) info.check(params);
}

std::vector<const TechniqueInfo*> Registry::all() const {
    std::vector<const TechniqueInfo*> out;
    for (const TechniqueInfo& t : m_techniques) out.push_back(&t);
    std::sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->name < b->name; });
    return out;
}

void Registry::remove(const std::string& name) {
    m_techniques.erase(std::remove_if(m_techniques.begin(), m_techniques.end(),
                                      [&](const TechniqueInfo& t) { return t.name == name; }),
                       m_techniques.end());
}

bool OutputDecl::matches(const std::string& produced) const {
    const size_t star = name.find('*');
    if (star != std::string::npos) {
        // A family: the part before '*' is a prefix, the part after it a suffix.
        const std::string prefix = name.substr(0, star), suffix = name.substr(star + 1);
        return produced.size() >= prefix.size() + suffix.size() &&
               produced.compare(0, prefix.size(), prefix) == 0 &&
               produced.compare(produced.size() - suffix.size(), suffix.size(), suffix) == 0;
    }
    return produced == name;
}

bool debugImagePerPixel(const std::string& technique, const std::string& image) {
    for (const OutputDecl& d : Registry::instance().get(technique).outputs)
        if (d.kind == OutputDecl::Kind::DebugImage && d.matches(image))
            return d.space == OutputDecl::Space::Pixels;
    return true;
}

std::string describeTechniques() {
    std::ostringstream s;
    for (const TechniqueInfo* t : Registry::instance().all()) {
        s << t->name << ": " << t->description << "\n";
        for (const ParamDecl& p : t->params) {
            s << "  --set " << t->name << "." << p.name << "=<" << toString(p.type) << ">  default "
              << p.valueText(p.defaultValue) << ", " << p.rangeText()
              << (p.reallocates ? ", reallocates" : "")
              << (p.appliesWhen ? ", " + p.conditionText() : "") << "\n      " << p.help << "\n";
        }
        for (const OutputDecl& o : t->outputs) {
            s << "  " << (o.kind == OutputDecl::Kind::Counter ? "counter " : "debug image ")
              << o.name << (o.unit.empty() ? "" : " (" + o.unit + ")");
            if (!o.when.empty()) {
                s << ", with";
                for (const std::string& w : o.when) s << " " << w;
            }
            s << "\n      " << o.help << "\n";
        }
    }
    // Not registered, but accepted wherever a technique is named.
    s << kUnshadowed << ": no shadows (visibility 1 everywhere); no parameters\n";
    return s.str();
}

}  // namespace shadowlab::shadow
