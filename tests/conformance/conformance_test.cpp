// The conformance suite: every registered technique (shadow::Registry::all(), no per-technique
// code), every value of every parameter it declares (the default, the range's ends, every
// choice), alone:
//   - the value round-trips as the same text through --set, a sweep file and a viewer config;
//   - the technique is created and renders a frame whose visibility is finite and in [0, 1],
//     or refuses the value in one sentence; a refusal of the parameters alone
//     (std::invalid_argument) is also TechniqueInfo::check's, which needs no device;
//   - every declared parameter is read by at least one of those configurations (an unused
//     declaration fails, as Mitsuba's unqueried parameters do);
//   - every counter and debug image it produces is declared (TechniqueInfo::outputs), and
//     every declared one is produced under its `when`.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <gtest/gtest.h>

#include "apps/compare/sweep_file.h"
#include "apps/viewer/viewer_config.h"
#include "framework/shadow/registry.h"
#include "tests/gpu/gpu_test_env.h"
#include "tests/shadow/technique_test_util.h"

namespace shadowlab::test {

namespace {

using shadow::ParamDecl;
using shadow::ParamType;
using shadow::ParamValue;

// The values a declaration is exercised with, as values.
std::vector<ParamValue> valuesOf(const ParamDecl& d) {
    switch (d.type) {
        case ParamType::Bool:
            return {true, false};
        case ParamType::Int:
            return {d.defaultValue, int64_t(d.min), int64_t(d.max)};
        case ParamType::Resolution:
            return {int64_t(0), int64_t(d.min), int64_t(d.max)};
        case ParamType::Float:
            return {d.defaultValue, d.min, d.max};
        case ParamType::Enum: {
            std::vector<ParamValue> v;
            for (const std::string& c : d.choices) v.push_back(c);
            return v;
        }
    }
    return {};
}

// The value as a sweep file or a viewer config spells it: JSON booleans, numbers, strings
// ("auto" for a resolution of 0).
nlohmann::json jsonOf(const ParamDecl& d, const ParamValue& v) {
    if (auto* b = std::get_if<bool>(&v)) return *b;
    if (auto* i = std::get_if<int64_t>(&v))
        return d.type == ParamType::Resolution && *i == 0 ? nlohmann::json("auto")
                                                          : nlohmann::json(*i);
    if (auto* f = std::get_if<double>(&v)) return *f;
    return std::get<std::string>(v);
}

void expectRoundTrips(const std::string& technique, const ParamDecl& d, const ParamValue& v) {
    const std::string name = technique + "." + d.name, text = d.valueText(v);
    SCOPED_TRACE(name + "=" + text);
    shadow::ParamSet p = shadow::Registry::instance().defaults(technique);
    p.assign(name + "=" + text);
    EXPECT_EQ(d.valueText(p.value(d.name)), text) << "--set";

    nlohmann::ordered_json sweep = {
        {"scenes", {"default"}},
        {"sizes", {"64x36"}},
        {"configurations",
         {{{"name", "c"}, {"technique", technique}, {"set", {{name, jsonOf(d, v)}}}}}}};
    // A value the technique's check refuses (with the defaults) is refused by the sweep's plan,
    // with the same sentence; any other reads back as written.
    std::string refused;
    try {
        shadow::Registry::instance().check(p);
    } catch (const std::invalid_argument& e) {
        refused = e.what();
    }
    const compare::Sweep parsed = compare::parseSweep(sweep, "conformance", ".");
    if (!refused.empty()) {
        try {
            (void)compare::expandSweep(parsed);
            ADD_FAILURE() << "the sweep's plan took what the check refuses: " << refused;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(refused), std::string::npos) << e.what();
        }
    } else {
        const compare::Plan plan = compare::expandSweep(parsed);
        ASSERT_EQ(plan.runs.size(), 1u);
        EXPECT_EQ(plan.runs[0].params.at(name), text) << "sweep file";
    }

    const nlohmann::json config = {
        {"layout", "one"},
        {"panes", {{{"technique", technique}, {"set", {{name, jsonOf(d, v)}}}}}}};
    const viewer::ViewerConfig c = viewer::parseViewerConfig(config, "conformance");
    ASSERT_EQ(c.panes.size(), 1u);
    const auto& sets = c.panes[0].sets;
    auto it =
        std::find_if(sets.begin(), sets.end(), [&](const auto& s) { return s.first == name; });
    ASSERT_NE(it, sets.end()) << "viewer config";
    EXPECT_EQ(it->second, text) << "viewer config";
}

// The names a frame produced, counters and debug images apart.
struct Produced {
    std::set<std::string> counters, images;
};

Produced producedBy(const shadow::FrameResult& r) {
    Produced p;
    for (const auto& [name, value] : r.counters) p.counters.insert(name);
    for (const auto& [name, image] : r.debugImages) p.images.insert(name);
    return p;
}

void expectDeclared(const shadow::TechniqueInfo& info, const Produced& p) {
    using Kind = shadow::OutputDecl::Kind;
    auto declared = [&](const std::string& name, Kind kind) {
        return std::any_of(info.outputs.begin(), info.outputs.end(),
                           [&](const auto& o) { return o.kind == kind && o.matches(name); });
    };
    for (const std::string& c : p.counters)
        EXPECT_TRUE(declared(c, Kind::Counter)) << "counter " << c << " is not declared";
    for (const std::string& i : p.images)
        EXPECT_TRUE(declared(i, Kind::DebugImage)) << "debug image " << i << " is not declared";
}

class ConformanceTest : public GpuTest {};

}  // namespace

TEST_F(ConformanceTest, EveryParameterOfEveryTechnique) {
    Fixture f(device(), 64, 36);
    const render::FrameView view = f.view(sun({-0.6f, -0.65f, -0.45f}));
    for (const shadow::TechniqueInfo* info : shadow::Registry::instance().all()) {
        SCOPED_TRACE(info->name);
        std::set<std::string> read;
        // Defaults first, then each value of each parameter alone.
        std::vector<std::pair<std::string, std::string>> variations = {{"", ""}};
        for (const ParamDecl& d : info->params) {
            for (const ParamValue& v : valuesOf(d)) {
                expectRoundTrips(info->name, d, v);
                variations.push_back({d.name, d.valueText(v)});
            }
        }
        auto noteRead = [&](const shadow::ParamSet& p) {
            const std::vector<std::string> unread = p.unqueried();
            for (const ParamDecl& d : info->params)
                if (std::find(unread.begin(), unread.end(), d.name) == unread.end())
                    read.insert(d.name);
        };
        size_t rendered = 0;
        for (const auto& [name, text] : variations) {
            SCOPED_TRACE(name + "=" + text);
            shadow::ParamSet p = shadow::Registry::instance().defaults(info->name);
            if (!name.empty()) p.set(name, text);
            metrics::ImageF vis;
            // What the technique refuses of its parameters alone, it refuses without a device.
            std::string checked;
            try {
                shadow::Registry::instance().check(p);
            } catch (const std::invalid_argument& e) {
                checked = e.what();
            }
            try {
                auto technique = info->create(device(), p);
                shadow::FrameOutputs out;
                out.visibility = out.debug = true;
                const shadow::FrameResult r = f.runner.run(view, technique.get(), out);
                vis = r.visibility;
                expectDeclared(*info, producedBy(r));
            } catch (const std::exception& e) {
                const std::string why = e.what();
                // std::runtime_error: what the device lacks, which no check can know.
                if (dynamic_cast<const std::invalid_argument*>(&e)) {
                    EXPECT_EQ(checked, why) << "refused only once a device exists";
                }
                EXPECT_TRUE(!why.empty() && why.find('\n') == std::string::npos)
                    << "a refusal is one sentence: " << why;
                if (name.empty()) ADD_FAILURE() << "the defaults are refused: " << why;
                noteRead(p);
                continue;
            }
            ++rendered;
            EXPECT_EQ(checked, "") << "refused by the check but rendered";
            size_t bad = 0;
            for (float x : vis.data) bad += !(std::isfinite(x) && x >= 0.0f && x <= 1.0f);
            EXPECT_EQ(bad, 0u) << "visibility outside [0, 1] or not finite";
            noteRead(p);
        }
        std::printf("[ INFO     ] %-10s %zu of %zu configurations render, the others are refused\n",
                    info->name.c_str(), rendered, variations.size());
        EXPECT_GT(rendered, 0u) << "not even the defaults render";
        for (const ParamDecl& d : info->params)
            EXPECT_TRUE(read.count(d.name)) << d.name << " is declared but never read";
        // Every declared output appears under its `when`.
        for (const shadow::OutputDecl& o : info->outputs) {
            SCOPED_TRACE(o.name);
            shadow::ParamSet p = shadow::Registry::instance().defaults(info->name);
            for (const std::string& a : o.when) p.assign(a);
            auto technique = info->create(device(), p);
            shadow::FrameOutputs out;
            out.debug = true;
            const Produced produced = producedBy(f.runner.run(view, technique.get(), out));
            const auto& names =
                o.kind == shadow::OutputDecl::Kind::Counter ? produced.counters : produced.images;
            EXPECT_TRUE(std::any_of(names.begin(), names.end(), [&](const std::string& n) {
                return o.matches(n);
            })) << "declared but not produced";
        }
    }
}

}  // namespace shadowlab::test
