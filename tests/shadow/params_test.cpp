#include <gtest/gtest.h>

#include "framework/shadow/params.h"

namespace shadowlab::shadow {

namespace {
ParamSet sample() {
    return ParamSet("izb", {ParamDecl::resolution("grid", 0, 64, 8192, "light-space grid"),
                            ParamDecl::boolean("cull", true, "culling prepass"),
                            ParamDecl::real("epsilon", 1e-5, 0.0, 1e-2, "self-shadow epsilon"),
                            ParamDecl::integer("spp", 1, 1, 32, "samples per pixel"),
                            ParamDecl::choice("fit", "samples", {"scene", "samples"}, "fitting")});
}

std::string errorOf(ParamSet& p, const std::string& assignment) {
    try {
        p.assign(assignment);
    } catch (const ParamError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(Params, DefaultsAndTypedAccess) {
    ParamSet p = sample();
    EXPECT_EQ(p.getInt("grid"), 0);  // auto
    EXPECT_TRUE(p.getBool("cull"));
    EXPECT_DOUBLE_EQ(p.getFloat("epsilon"), 1e-5);
    EXPECT_EQ(p.getEnum("fit"), "samples");
    EXPECT_EQ(p.toJson()["grid"], "auto");
}

TEST(Params, QualifiedAndLocalAssignments) {
    ParamSet p = sample();
    p.assign("izb.grid=2048");
    p.assign("cull=false");
    p.assign("izb.fit=scene");
    p.assign("epsilon=0.001");
    p.assign("grid=auto");
    EXPECT_EQ(p.getInt("izb.grid"), 0);
    EXPECT_FALSE(p.getBool("cull"));
    EXPECT_EQ(p.getEnum("fit"), "scene");
    EXPECT_DOUBLE_EQ(p.getFloat("epsilon"), 0.001);
    p.assign("grid=4096");
    EXPECT_EQ(p.toJson()["grid"], 4096);
}

TEST(Params, InvalidValuesAreRefusedWithTheRange) {
    ParamSet p = sample();
    EXPECT_NE(errorOf(p, "grid=0x10").find("64..8192 or auto"), std::string::npos);
    EXPECT_NE(errorOf(p, "grid=16").find("64..8192 or auto"), std::string::npos);
    EXPECT_NE(errorOf(p, "grid=9000").find("izb.grid"), std::string::npos);
    EXPECT_NE(errorOf(p, "cull=maybe").find("true or false"), std::string::npos);
    EXPECT_NE(errorOf(p, "epsilon=nan").find("0..0.01"), std::string::npos);
    EXPECT_NE(errorOf(p, "epsilon=1").find("0..0.01"), std::string::npos);
    EXPECT_NE(errorOf(p, "spp=33").find("1..32"), std::string::npos);
    EXPECT_NE(errorOf(p, "fit=cascades").find("one of: scene, samples"), std::string::npos);
    EXPECT_NE(errorOf(p, "nosuch=1").find("known: izb.grid"), std::string::npos);
    EXPECT_NE(errorOf(p, "shadowmap.size=1").find("does not belong"), std::string::npos);
    EXPECT_NE(errorOf(p, "grid").find("NAME=VALUE"), std::string::npos);
    EXPECT_EQ(p.getInt("grid"), 0) << "a refused value must not change the set";
}

TEST(Params, JsonValuesAreValidatedToo) {
    const ParamSet set = sample();  // decl() refers into it
    const ParamDecl& grid = set.decl("grid");
    EXPECT_EQ(std::get<int64_t>(grid.fromJson(nlohmann::json(1024), "izb.grid")), 1024);
    EXPECT_EQ(std::get<int64_t>(grid.fromJson(nlohmann::json("auto"), "izb.grid")), 0);
    EXPECT_THROW(grid.fromJson(nlohmann::json(1.5), "izb.grid"), ParamError);
    EXPECT_THROW(grid.fromJson(nlohmann::json(true), "izb.grid"), ParamError);
}

// Every spelling of a boolean a user may write, on the command line and in JSON files alike.
TEST(Params, BooleansAcceptEverySpelling) {
    ParamSet p = sample();
    for (const char* yes : {"true", "1", "yes", "on", "YES", "True"}) {
        p.assign("cull=false");
        p.assign(std::string("cull=") + yes);
        EXPECT_TRUE(p.getBool("cull")) << yes;
    }
    for (const char* no : {"false", "0", "no", "off", "Off"}) {
        p.assign("cull=true");
        p.assign(std::string("cull=") + no);
        EXPECT_FALSE(p.getBool("cull")) << no;
    }
    const std::string refusal = errorOf(p, "cull=maybe");
    EXPECT_NE(refusal.find("yes/no"), std::string::npos) << refusal;
    const ParamDecl& cull = p.decl("cull");
    EXPECT_TRUE(std::get<bool>(cull.fromJson(nlohmann::json("yes"), "izb.cull")));
    EXPECT_FALSE(std::get<bool>(cull.fromJson(nlohmann::json(0), "izb.cull")));
    EXPECT_THROW(cull.fromJson(nlohmann::json(2), "izb.cull"), ParamError);
}

// A JSON number names the enum choice that is its text (izb.spp: "1" or "32"), as `--set
// izb.spp=32` does.
TEST(Params, NumbersNameNumericEnumChoices) {
    const ParamDecl spp = ParamDecl::choice("spp", "1", {"1", "32"}, "samples per pixel");
    EXPECT_EQ(std::get<std::string>(spp.fromJson(nlohmann::json(32), "izb.spp")), "32");
    EXPECT_EQ(std::get<std::string>(spp.fromJson(nlohmann::json("32"), "izb.spp")), "32");
    try {
        spp.fromJson(nlohmann::json(7), "izb.spp");
        ADD_FAILURE() << "7 is no choice";
    } catch (const ParamError& e) {
        EXPECT_NE(std::string(e.what()).find("one of: 1, 32, got '7'"), std::string::npos)
            << e.what();
    }
}

TEST(Params, BadDefaultIsAProgrammingError) {
    EXPECT_THROW(ParamSet("t", {ParamDecl::integer("n", 100, 0, 10, "")}), ParamError);
}

// A declared condition: the parameter applies while another one holds one of the values, read
// without marking either queried; the text `techniques` prints; conditions on undeclared
// parameters, on themselves or with invalid values are programming errors.
TEST(Params, ConditionsSayWhenAParameterApplies) {
    ParamSet p("t", {ParamDecl::choice("filter", "pcf", {"hard", "pcf", "poisson"}, ""),
                     ParamDecl::integer("kernel", 3, 2, 9, "").when("filter", {"pcf"}),
                     ParamDecl::real("radius", 1.5, 0.5, 8, "").when("filter", {"poisson", "pcf"}),
                     ParamDecl::boolean("stats", false, ""),
                     ParamDecl::integer("bins", 8, 1, 64, "").when("stats", {"yes"})});
    EXPECT_TRUE(p.applies("kernel"));
    EXPECT_TRUE(p.applies("t.radius"));
    EXPECT_TRUE(p.applies("filter"));  // no condition
    EXPECT_FALSE(p.applies("bins"));
    p.assign("filter=hard");
    p.assign("stats=on");
    EXPECT_FALSE(p.applies("kernel"));
    EXPECT_FALSE(p.applies("radius"));
    EXPECT_TRUE(p.applies("bins"));       // "yes" in the condition, "on" set: both true
    EXPECT_EQ(p.unqueried().size(), 5u);  // applies() reads nothing on the technique's behalf
    EXPECT_EQ(p.decl("radius").conditionText(), "applies when filter=poisson or pcf");
    EXPECT_EQ(p.decl("filter").conditionText(), "");
    EXPECT_THROW(ParamSet("t", {ParamDecl::integer("n", 1, 0, 9, "").when("m", {"1"})}),
                 std::logic_error);
    EXPECT_THROW(ParamSet("t", {ParamDecl::integer("n", 1, 0, 9, "").when("n", {"1"})}),
                 std::logic_error);
    EXPECT_THROW(ParamSet("t", {ParamDecl::choice("f", "a", {"a", "b"}, ""),
                                ParamDecl::integer("n", 1, 0, 9, "").when("f", {"c"})}),
                 std::logic_error);
}

}  // namespace shadowlab::shadow
