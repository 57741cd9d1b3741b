#include "apps/viewer/viewer_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <optional>
#include <stdexcept>

#include "framework/metrics/atomic_file.h"
#include "framework/shadow/registry.h"
#include "generated/default_panes.h"

namespace shadowlab::viewer {

namespace {

using nlohmann::json;

constexpr double kDegrees = 3.14159265358979323846 / 180.0;
constexpr uint32_t kMaxWindowSide = 16384;
constexpr double kMinSplit = 0.05, kMaxSplit = 0.95;
// A written forward/up is unit and orthogonal to float precision; within this it is kept as
// written, so that a saved camera reloads bit for bit instead of drifting by an ulp per save.
constexpr double kUnitTolerance = 1e-6;

// Refusals name the file and the JSON path of the value ("panes[1].set"), as scene files do.
class Reader {
  public:
    explicit Reader(const std::string& source) : m_source(source) {}

    [[noreturn]] void fail(const std::string& where, std::string problem) const {
        while (!problem.empty() && (problem.back() == '.' || problem.back() == '\n'))
            problem.pop_back();
        throw std::invalid_argument("viewer config '" + m_source +
                                    "': " + (where.empty() ? "" : where + ": ") + problem + ".");
    }

    static std::string at(const std::string& where, const std::string& key) {
        return where.empty() ? key : where + "." + key;
    }

    void object(const json& o, const std::string& where,
                std::initializer_list<const char*> keys) const {
        if (!o.is_object()) fail(where, "expected an object, got " + o.dump());
        for (const auto& [key, value] : o.items())
            if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
                fail(where, "unknown key '" + key + "'");
    }

    double number(const json& v, const std::string& where) const {
        if (!v.is_number()) fail(where, "expected a number, got " + v.dump());
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(where, "expected a finite number");
        return d;
    }

    // A float member: finite also after the conversion (1e300 is not a usable angle).
    float real(const json& v, const std::string& where) const {
        const double d = number(v, where);
        if (!std::isfinite(float(d))) fail(where, "the number is too large");
        return float(d);
    }

    // A boolean as parameters take one (true, 1, "yes", "on", ...: shadow::parseBoolText).
    bool boolean(const json& v, const std::string& where) const {
        if (v.is_boolean()) return v.get<bool>();
        const std::optional<bool> b = v.is_string() ? shadow::parseBoolText(v.get<std::string>())
                                      : v.is_number_integer() ? shadow::parseBoolText(v.dump())
                                                              : std::nullopt;
        if (!b) fail(where, "expected true or false (or 1/0, yes/no, on/off), got " + v.dump());
        return *b;
    }

    std::string string(const json& v, const std::string& where) const {
        if (!v.is_string()) fail(where, "expected a string, got " + v.dump());
        return v.get<std::string>();
    }

    glm::dvec3 vec3(const json& v, const std::string& where) const {
        if (!v.is_array() || v.size() != 3) fail(where, "expected an array of 3 numbers");
        glm::dvec3 out;
        for (int i = 0; i < 3; ++i)
            out[i] = number(v[size_t(i)], where + "[" + std::to_string(i) + "]");
        return out;
    }

    view::Camera camera(const json& o, const std::string& where) const;
    // Each key given replaces `base`'s (a technique named clears base's parameters).
    PaneConfig pane(const json& o, const std::string& where, PaneConfig base) const;

  private:
    std::string m_source;
};

// The rules of scene files' CAMERA (framework/scene/scene_file.cpp keeps its reader private).
view::Camera Reader::camera(const json& o, const std::string& where) const {
    object(o, where, {"position", "target", "forward", "up", "fovY", "near", "far"});
    view::Camera c;
    if (!o.contains("position")) fail(where, "missing required key 'position'");
    c.position = vec3(o["position"], at(where, "position"));
    const bool hasTarget = o.contains("target"), hasForward = o.contains("forward");
    if (hasTarget == hasForward) fail(where, "give exactly one of 'target' and 'forward'");
    const glm::dvec3 f = hasForward ? vec3(o["forward"], at(where, "forward"))
                                    : vec3(o["target"], at(where, "target")) - c.position;
    if (glm::length(f) <= 1e-12) fail(where, "the camera looks nowhere (target at position)");
    c.forward = std::abs(glm::length(f) - 1.0) <= kUnitTolerance ? glm::vec3(f)
                                                                 : glm::vec3(glm::normalize(f));
    const glm::dvec3 fwd = glm::normalize(glm::dvec3(c.forward));
    const glm::dvec3 up = o.contains("up") ? vec3(o["up"], at(where, "up")) : glm::dvec3(0, 1, 0);
    const glm::dvec3 ortho = up - fwd * glm::dot(up, fwd);
    if (glm::length(ortho) <= 1e-9) fail(at(where, "up"), "up is parallel to the view direction");
    const bool upKept = std::abs(glm::dot(up, fwd)) <= kUnitTolerance &&
                        std::abs(glm::length(up) - 1.0) <= kUnitTolerance;
    c.up = upKept ? glm::vec3(up) : glm::vec3(glm::normalize(ortho));
    if (o.contains("fovY")) {
        const double fov = number(o["fovY"], at(where, "fovY"));
        if (fov <= 0.0 || fov >= 180.0) fail(at(where, "fovY"), "must be in (0, 180) degrees");
        c.fovY = float(fov * kDegrees);
    }
    if (o.contains("near")) c.nearPlane = real(o["near"], at(where, "near"));
    if (o.contains("far")) c.farPlane = real(o["far"], at(where, "far"));
    if (!(c.nearPlane > 0.0f && c.farPlane > c.nearPlane)) fail(where, "need 0 < near < far");
    return c;
}

bool validShow(const std::string& show) {
    if (show == "lit" || show == "visibility" || show == "error" || show == "flicker") return true;
    const std::string prefix = "debug:";
    if (show.rfind(prefix, 0) != 0 || show.size() == prefix.size()) return false;
    return show.find_first_not_of(
               "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-",
               prefix.size()) == std::string::npos;
}

// The first of `image`'s conditions ("izb.stats=true") the pane's parameters do not meet, or
// "" when it is drawn with them.
std::string unmetCondition(const shadow::OutputDecl& image, const PaneConfig& p) {
    shadow::ParamSet params = shadow::Registry::instance().defaults(p.technique);
    for (const auto& [name, value] : p.sets) params.set(name, value);
    for (const std::string& w : image.when) {
        const size_t eq = w.find('=');
        if (eq == std::string::npos) continue;
        const std::string name = w.substr(0, eq);
        const shadow::ParamDecl& d = params.decl(name);
        if (!(d.parse(w.substr(eq + 1), name) == params.value(name))) return w;
    }
    return "";
}

PaneConfig Reader::pane(const json& o, const std::string& where, PaneConfig base) const {
    object(o, where, {"technique", "set", "show"});
    PaneConfig p = std::move(base);
    if (o.contains("technique")) {
        p.technique = string(o["technique"], at(where, "technique"));
        p.sets.clear();
    }
    if (o.contains("set")) p.sets.clear();
    if (p.technique != shadow::kUnshadowed) {
        try {
            shadow::Registry::instance().get(p.technique);
        } catch (const std::exception& e) {
            fail(at(where, "technique"), e.what());
        }
    }
    if (o.contains("set")) {
        const std::string sw = at(where, "set");
        const json& set = o["set"];
        if (!set.is_object()) fail(sw, "expected an object, got " + set.dump());
        if (p.technique == shadow::kUnshadowed && !set.empty())
            fail(sw, "technique '" + p.technique + "' has no parameters");
        shadow::ParamSet params = p.technique == shadow::kUnshadowed
                                      ? shadow::ParamSet{}
                                      : shadow::Registry::instance().defaults(p.technique);
        for (const auto& [name, value] : set.items()) {
            try {
                const shadow::ParamDecl& decl = params.decl(name);  // names the known ones
                const std::string qualified = p.technique + "." + decl.name;
                const shadow::ParamValue v = decl.fromJson(value, qualified);  // names the range
                params.set(qualified, v);
                if (std::any_of(p.sets.begin(), p.sets.end(),
                                [&](const auto& s) { return s.first == qualified; }))
                    fail(sw, "'" + qualified + "' is set twice");
                p.sets.emplace_back(qualified, decl.valueText(v));
            } catch (const shadow::ParamError& e) {
                fail(sw, e.what());
            }
        }
        // Canonical order: a JSON object's keys come back sorted, and "grid" / "izb.grid" may
        // sort differently before qualification.
        std::sort(p.sets.begin(), p.sets.end());
    }
    if (o.contains("show")) {
        p.show = string(o["show"], at(where, "show"));
        if (!validShow(p.show))
            fail(at(where, "show"),
                 "'" + p.show + "' is not one of lit, visibility, error, flicker, debug:<name>");
    }
    // Checked after the technique is known (a pane may inherit either): a debug image the
    // technique never draws, or does not draw with the pane's parameters, would be a blank pane.
    if (p.show.rfind("debug:", 0) == 0) {
        const std::string image = p.show.substr(6);
        const shadow::TechniqueInfo* info = shadow::Registry::instance().find(p.technique);
        std::string known;
        const shadow::OutputDecl* declared = nullptr;
        static const std::vector<shadow::OutputDecl> kNone;
        for (const shadow::OutputDecl& d : info ? info->outputs : kNone) {  // a reference, kept
            if (d.kind != shadow::OutputDecl::Kind::DebugImage) continue;
            if (d.matches(image)) declared = &d;
            known += (known.empty() ? "" : ", ") + d.name;
        }
        if (declared) {
            const std::string unmet = unmetCondition(*declared, p);
            if (!unmet.empty())
                fail(at(where, "show"), "debug image '" + image + "' needs " + unmet +
                                            "; add it to the pane's \"set\"");
        }
        if (!declared)
            fail(at(where, "show"), "technique '" + p.technique + "' has no debug image '" + image +
                                        "' (" +
                                        (known.empty() ? "it has none" : "it has: " + known) + ")");
    }
    return p;
}

// The shortest decimal that reads back as exactly `target` through `toFloat` (the conversion the
// reader applies), so that files say 0.95 and 45 rather than 0.949999988079071 and
// 45.00000125223908, and still round-trip bit for bit.
json exactNumber(double value, float target, const std::function<float(double)>& toFloat) {
    char buf[64];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, value);
        const double d = std::strtod(buf, nullptr);
        if (toFloat(d) == target) return d;
    }
    return value;
}

json floatJson(float f) {
    return exactNumber(double(f), f, [](double d) { return float(d); });
}

json vecJson(const glm::vec3& v) {
    return {floatJson(v.x), floatJson(v.y), floatJson(v.z)};
}

json cameraJson(const view::Camera& c) {
    return {
        {"position", {c.position.x, c.position.y, c.position.z}},
        {"forward", vecJson(c.forward)},
        {"up", vecJson(c.up)},
        {"fovY", exactNumber(double(c.fovY) / kDegrees, c.fovY,
                             [](double deg) { return float(deg * kDegrees); })},
        {"near", floatJson(c.nearPlane)},
        {"far", floatJson(c.farPlane)},
    };
}

// A set value as JSON of its declared type (1024, true, "auto", "pcf"); text when the
// technique or parameter is unknown here, which the reader accepts for every type.
json setValueJson(const std::string& technique, const std::string& name, const std::string& text) {
    try {
        const shadow::TechniqueInfo* info = shadow::Registry::instance().find(technique);
        if (!info) return text;
        const shadow::ParamSet params(technique, info->params);
        const shadow::ParamDecl& decl = params.decl(name);
        const shadow::ParamValue v = decl.parse(text, name);
        if (decl.type == shadow::ParamType::Resolution && std::get<int64_t>(v) == 0) return text;
        return std::visit([](const auto& x) { return json(x); }, v);
    } catch (const std::exception&) {
        return text;
    }
}

}  // namespace

size_t paneCount(Layout l) {
    switch (l) {
        case Layout::One:
            return 1;
        case Layout::Two:
            return 2;
        case Layout::Grid:
            return 4;
    }
    return 1;
}

const char* toString(Layout l) {
    switch (l) {
        case Layout::One:
            return "one";
        case Layout::Two:
            return "two";
        case Layout::Grid:
            return "grid";
    }
    return "?";
}

bool ViewerConfig::operator==(const ViewerConfig& o) const {
    auto sameCamera = [](const view::Camera& a, const view::Camera& b) {
        return a.position == b.position && a.forward == b.forward && a.up == b.up &&
               a.fovY == b.fovY && a.nearPlane == b.nearPlane && a.farPlane == b.farPlane;
    };
    return scene == o.scene && ground == o.ground && camera.has_value() == o.camera.has_value() &&
           (!camera || sameCamera(*camera, *o.camera)) && lightAzimuthDeg == o.lightAzimuthDeg &&
           lightElevationDeg == o.lightElevationDeg && lightFromScene == o.lightFromScene &&
           layout == o.layout && split == o.split && panes == o.panes && overlays == o.overlays &&
           width == o.width && height == o.height;
}

const std::vector<PaneConfig>& defaultPanes() {
    static const std::vector<PaneConfig> panes = [] {
        const std::string source = "the built-in panes (assets/viewer/default_panes.json)";
        const json j = json::parse(kDefaultPanesJson);
        const Reader r(source);
        std::vector<PaneConfig> out;
        for (const json& o : j.at("panes"))
            out.push_back(r.pane(o, "panes[" + std::to_string(out.size()) + "]", PaneConfig{}));
        if (out.empty()) throw std::logic_error(source + " name no pane");
        return out;
    }();
    return panes;
}

PaneConfig defaultPane(size_t index) {
    const std::vector<PaneConfig>& panes = defaultPanes();
    return panes[index % panes.size()];
}

ViewerConfig parseViewerConfig(const json& j, const std::string& source) {
    const Reader r(source);
    r.object(j, "", {"scene", "ground", "camera", "light", "layout", "split", "panes", "window",
                     "overlays"});
    ViewerConfig c;
    if (j.contains("overlays")) c.overlays = r.boolean(j["overlays"], "overlays");
    if (j.contains("scene")) {
        c.scene = r.string(j["scene"], "scene");
        if (c.scene.empty()) r.fail("scene", "expected a scene file path or \"default\"");
    }
    if (j.contains("ground")) {
        c.ground =
            r.boolean(j["ground"], "ground") ? scene::GroundChoice::On : scene::GroundChoice::Off;
    }
    if (j.contains("camera")) c.camera = r.camera(j["camera"], "camera");
    if (j.contains("light")) {
        const json& l = j["light"];
        if (l.is_string()) {
            if (l.get<std::string>() != "scene")
                r.fail("light",
                       "expected \"scene\" or {\"azimuth\", \"elevation\"}, got " + l.dump());
        } else {
            r.object(l, "light", {"azimuth", "elevation", "fromScene"});
            c.lightFromScene = false;
            if (l.contains("azimuth")) c.lightAzimuthDeg = r.real(l["azimuth"], "light.azimuth");
            if (l.contains("elevation"))
                c.lightElevationDeg = r.real(l["elevation"], "light.elevation");
            if (c.lightElevationDeg < -90.0f || c.lightElevationDeg > 90.0f)
                r.fail("light.elevation", "must be in [-90, 90] degrees");
            if (l.contains("fromScene"))
                c.lightFromScene = r.boolean(l["fromScene"], "light.fromScene");
        }
    }
    if (j.contains("layout")) {
        const std::string name = r.string(j["layout"], "layout");
        if (name == "one")
            c.layout = Layout::One;
        else if (name == "two")
            c.layout = Layout::Two;
        else if (name == "grid")
            c.layout = Layout::Grid;
        else
            r.fail("layout", "'" + name + "' is not one of one, two, grid");
    }
    if (j.contains("split")) {
        const double split = r.number(j["split"], "split");
        if (split < kMinSplit || split > kMaxSplit) r.fail("split", "must be in [0.05, 0.95]");
        c.split = float(split);
    }
    if (j.contains("panes")) {
        const json& panes = j["panes"];
        if (!panes.is_array()) r.fail("panes", "expected an array, got " + panes.dump());
        if (panes.size() > paneCount(c.layout))
            r.fail("panes", "layout '" + std::string(toString(c.layout)) + "' has " +
                                std::to_string(paneCount(c.layout)) + " pane(s), got " +
                                std::to_string(panes.size()));
        for (size_t i = 0; i < panes.size(); ++i)
            c.panes.push_back(r.pane(panes[i], "panes[" + std::to_string(i) + "]", defaultPane(i)));
    }
    while (c.panes.size() < paneCount(c.layout)) c.panes.push_back(defaultPane(c.panes.size()));
    if (j.contains("window")) {
        const json& w = j["window"];
        auto side = [&](size_t i) {
            const json& v = w[i];
            if (!v.is_number_integer() || v.get<int64_t>() < 1 || v.get<int64_t>() > kMaxWindowSide)
                r.fail("window", "expected [width, height], each an integer in 1..16384");
            return uint32_t(v.get<int64_t>());
        };
        if (!w.is_array() || w.size() != 2)
            r.fail("window", "expected [width, height], got " + w.dump());
        c.width = side(0);
        c.height = side(1);
    }
    return c;
}

ViewerConfig readViewerConfig(const std::filesystem::path& file) {
    const Reader r(file.string());
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) r.fail("", "the file does not exist");
    std::ifstream in(file, std::ios::binary);
    if (!in) r.fail("", "the file cannot be read");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::exception& e) {
        // "[json.exception.parse_error.101] parse error at line 2, ...": the tag says nothing.
        std::string what = e.what();
        if (const size_t close = what.find("] ");
            what.rfind("[json.", 0) == 0 && close != what.npos)
            what = what.substr(close + 2);
        r.fail("", "the file is not valid JSON (" + what + ")");
    }
    return parseViewerConfig(j, file.string());
}

json toJson(const ViewerConfig& c) {
    json j;
    j["scene"] = c.scene;
    if (c.ground != scene::GroundChoice::SceneDefault)
        j["ground"] = c.ground == scene::GroundChoice::On;
    if (c.camera) j["camera"] = cameraJson(*c.camera);
    const ViewerConfig defaults;
    if (c.lightFromScene && c.lightAzimuthDeg == defaults.lightAzimuthDeg &&
        c.lightElevationDeg == defaults.lightElevationDeg) {
        j["light"] = "scene";
    } else {
        j["light"] = {{"azimuth", floatJson(c.lightAzimuthDeg)},
                      {"elevation", floatJson(c.lightElevationDeg)}};
        if (c.lightFromScene) j["light"]["fromScene"] = true;
    }
    j["layout"] = toString(c.layout);
    j["split"] = floatJson(c.split);
    j["panes"] = json::array();
    for (const PaneConfig& p : c.panes) {
        json set = json::object();
        for (const auto& [name, text] : p.sets) set[name] = setValueJson(p.technique, name, text);
        j["panes"].push_back({{"technique", p.technique}, {"set", set}, {"show", p.show}});
    }
    j["window"] = {c.width, c.height};
    j["overlays"] = c.overlays;
    return j;
}

void writeViewerConfig(const std::filesystem::path& file, const ViewerConfig& c) {
    metrics::writeTextFileAtomic(file, toJson(c).dump(2) + "\n");
}

}  // namespace shadowlab::viewer
