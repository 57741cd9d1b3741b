// Study declarations (framework/shadow/study.h): parameter tests read numbers as numbers, the
// JSON form qualifies names and refuses malformed declarations, and every registered study
// names counters its technique declares.

#include <gtest/gtest.h>

#include "framework/shadow/registry.h"
#include "framework/shadow/study.h"

namespace shadowlab::shadow {
namespace {

TEST(Study, ParamTestsCompareNumbersAsNumbers) {
    const ParamTest zero{"hotspot", ParamTest::Op::Equal, "0"};
    EXPECT_TRUE(zero.holds("0"));
    EXPECT_TRUE(zero.holds("0.0"));
    EXPECT_TRUE(zero.holds("0e3"));
    EXPECT_FALSE(zero.holds("2"));
    EXPECT_FALSE(zero.holds(""));  // a missing value is no number and not "0"
    const ParamTest on{"hotspot", ParamTest::Op::NotEqual, "0"};
    EXPECT_TRUE(on.holds("16"));
    EXPECT_FALSE(on.holds("0.0"));
    const ParamTest fit{"fit", ParamTest::Op::Equal, "samples"};
    EXPECT_TRUE(fit.holds("samples"));
    EXPECT_FALSE(fit.holds("Samples"));
}

TEST(Study, JsonQualifiesNamesAndRefusesMalformed) {
    const StudyDecl s{"cut",
                      "A cut",
                      "The claim.",
                      {{"a", ParamTest::Op::Equal, "1"}},
                      {{"b", ParamTest::Op::NotEqual, "x"}},
                      {"c"},
                      {"a", "b"},
                      {"work", "work"},
                      {{"more", "more"}}};
    const nlohmann::json j = toJson("t", s);
    const StudyDecl back = studyFromJson(j);
    EXPECT_EQ(back.baseline[0].param, "t.a");
    EXPECT_EQ(back.treatment[0].op, ParamTest::Op::NotEqual);
    EXPECT_EQ(back.held, std::vector<std::string>{"t.c"});
    EXPECT_EQ(back.varied, (std::vector<std::string>{"t.a", "t.b"}));
    EXPECT_EQ(back.cut.counter, "work");
    EXPECT_EQ(back.ratios.size(), 1u);
    for (const char* key : {"name", "baseline", "held", "cut", "ratios"}) {
        nlohmann::json bad = j;
        bad.erase(key);
        EXPECT_THROW(studyFromJson(bad), std::invalid_argument) << key;
    }
    nlohmann::json badOp = j;
    badOp["baseline"][0]["op"] = "<";
    EXPECT_THROW(studyFromJson(badOp), std::invalid_argument);
}

// A study divides counters and tests parameters: each must be one its technique declares, or
// the report's table would be empty on every report.
TEST(Study, RegisteredStudiesNameDeclaredCountersAndParameters) {
    for (const TechniqueInfo* info : Registry::instance().all()) {
        const auto counterDeclared = [&](const std::string& name) {
            for (const OutputDecl& o : info->outputs)
                if (o.kind == OutputDecl::Kind::Counter && o.matches(name)) return true;
            return false;
        };
        const auto paramDeclared = [&](const std::string& name) {
            for (const ParamDecl& p : info->params)
                if (p.name == name) return true;
            return false;
        };
        for (const StudyDecl& s : info->studies) {
            EXPECT_TRUE(counterDeclared(s.cut.counter)) << info->name << ": " << s.cut.counter;
            for (const StudyCounter& c : s.ratios)
                EXPECT_TRUE(counterDeclared(c.counter)) << info->name << ": " << c.counter;
            for (const auto* tests : {&s.baseline, &s.treatment})
                for (const ParamTest& t : *tests)
                    EXPECT_TRUE(paramDeclared(t.param)) << info->name << ": " << t.param;
            for (const auto* names : {&s.held, &s.varied})
                for (const std::string& p : *names)
                    EXPECT_TRUE(paramDeclared(p)) << info->name << ": " << p;
        }
    }
}

}  // namespace
}  // namespace shadowlab::shadow
