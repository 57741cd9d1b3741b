// Every test registered in this build tree runs with a reference cache of its own binary
// (tests/CMakeLists.txt): read from ctest's own listing, so a test registered without
// shadowlab_gtest() / shadowlab_test_environment(), or whose environment CMake dropped, fails.

#include <cstdio>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace shadowlab::test {

namespace {

std::string run(const std::string& command) {
    std::string out;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return out;
    char buf[1 << 16];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
    ::pclose(pipe);
    return out;
}

// The values of a test's list property `name` (ctest gives a string or a list).
std::vector<std::string> propertyValues(const nlohmann::json& test, const std::string& name) {
    std::vector<std::string> values;
    for (const auto& p : test.value("properties", nlohmann::json::array())) {
        if (p.value("name", "") != name) continue;
        if (p["value"].is_array()) {
            for (const auto& v : p["value"]) values.push_back(v.get<std::string>());
        } else {
            values.push_back(p["value"].get<std::string>());
        }
    }
    return values;
}

}  // namespace

TEST(TestIsolation, EveryTestHasItsOwnCache) {
    const std::string build = SHADOWLAB_BUILD_DIR;
    const std::string listing =
        run("'" SHADOWLAB_CTEST "' --test-dir '" + build + "' --show-only=json-v1 2>/dev/null");
    const nlohmann::json doc = nlohmann::json::parse(listing, nullptr, false);
    ASSERT_FALSE(doc.is_discarded()) << "ctest's listing is not JSON: " << listing.substr(0, 200);
    ASSERT_TRUE(doc.contains("tests"));
    const std::string prefix = "SHADOWLAB_CACHE=set:" + build + "/test-cache/";
    std::map<std::string, std::set<std::string>> programsOfCache, cachesOfProgram;
    size_t tests = 0;
    for (const auto& t : doc["tests"]) {
        const std::string name = t.value("name", "");
        ++tests;
        for (const std::string& e : propertyValues(t, "ENVIRONMENT"))
            EXPECT_NE(e.rfind("SHADOWLAB_CACHE=", 0), 0u) << name << ": set in ENVIRONMENT";
        std::string cache;
        for (const std::string& m : propertyValues(t, "ENVIRONMENT_MODIFICATION"))
            if (m.rfind("SHADOWLAB_CACHE=", 0) == 0) cache = m;
        ASSERT_EQ(cache.rfind(prefix, 0), 0u) << name << " has no cache of its own: '" << cache
                                              << "' (register it with shadowlab_gtest)";
        const std::string dir = cache.substr(prefix.size());
        EXPECT_FALSE(dir.empty() || dir.find('/') != std::string::npos) << name << ": " << dir;
        const std::string program = t.contains("command") && !t["command"].empty()
                                        ? t["command"][0].get<std::string>()
                                        : "";
        programsOfCache[dir].insert(program);
        // Programs outside the build tree (the compiler, bash) run several unrelated tests.
        if (program.rfind(build + "/", 0) == 0) cachesOfProgram[program].insert(dir);
    }
    EXPECT_GT(tests, 1u) << "this test at least is registered";
    for (const auto& [dir, programs] : programsOfCache)
        EXPECT_EQ(programs.size(), 1u) << "cache '" << dir << "' is shared by several programs";
    for (const auto& [program, dirs] : cachesOfProgram)
        EXPECT_EQ(dirs.size(), 1u) << program << " has several caches";
    EXPECT_TRUE(cachesOfProgram.count(build + "/tests/reference/reference_tests"))
        << "this binary's own tests are in the listing";
}

}  // namespace shadowlab::test
