// The command-line conventions of every shadowlab command, through the binary as a user runs
// it: help and version, both option forms, usage errors (exit code 2, one line, a pointer to
// --help), refusals before any scene or device, and messages that say what is wrong. Nothing
// here starts a device.

#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "tests/apps/cli_test_util.h"

namespace shadowlab::test {
namespace {

namespace fs = std::filesystem;

const char* const kCommands[] = {"render", "bench", "compare", "techniques", "devices"};

size_t lines(const std::string& text) {
    return size_t(std::count(text.begin(), text.end(), '\n'));
}

// A usage error: exit code 2, nothing on stdout, one line on stderr naming the problem and
// ending with the pointer to the command's help.
void expectUsageError(const std::string& args, const std::string& fragment,
                      const std::string& helpOf) {
    SCOPED_TRACE(args);
    const CommandResult r = runCli(args);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    const std::string pointer = "; see 'shadowlab" + helpOf + " --help'\n";
    EXPECT_TRUE(r.err.size() >= pointer.size() &&
                r.err.compare(r.err.size() - pointer.size(), pointer.size(), pointer) == 0)
        << r.err;
}

TEST(Cli, EveryCommandHasHelpThreeWays) {
    for (const std::string command : kCommands) {
        SCOPED_TRACE(command);
        const CommandResult help = runCli(command + " --help");
        EXPECT_EQ(help.exitCode, 0) << help.err;
        EXPECT_EQ(help.err, "");
        EXPECT_EQ(help.out.rfind("usage: shadowlab " + command, 0), 0u) << help.out;
        EXPECT_NE(help.out.find("-h, --help"), std::string::npos) << help.out;
        EXPECT_EQ(runCli(command + " -h").out, help.out);
        EXPECT_EQ(runCli("help " + command).out, help.out);
        // Help wins over the other arguments, right or wrong.
        EXPECT_EQ(runCli(command + " --bogus --help").out, help.out);
    }
}

// One line per option, each with its default where it has one.
TEST(Cli, HelpListsEveryOptionWithItsDefault) {
    const std::string render = runCli("render --help").out;
    for (const char* line :
         {"--out DIR ", "output folder (default: out)", "(default: 1280)", "(default: 720)",
          "(default: reference)", "(default: 3)", "(default: 1)", "none (no shadows)",
          "--set NAME=VALUE", "--validation", "--ground on|off",
          "(default: on for a bare model, else the scene file's)"}) {
        EXPECT_NE(render.find(line), std::string::npos) << line << " not in:\n" << render;
    }
    for (const char* option : {"--scene", "--out", "--width", "--height", "--device", "--technique",
                               "--set", "--frames", "--warmup", "--validation"}) {
        const std::regex row(std::string("\n  ") + option + "[ =A-Z.,]*  +[^\n]+\n");
        EXPECT_TRUE(std::regex_search(render, row)) << option << " not on one line:\n" << render;
    }
    const std::string bench = runCli("help bench").out;
    for (const char* line : {"(default: bench.json)", "(default: 1280x720)", "--sweep NAME=V1,V2",
                             "--ablate-at V", "--floor", "--fit-cost", "--ground on|off"})
        EXPECT_NE(bench.find(line), std::string::npos) << line << " not in:\n" << bench;
    const std::string compare = runCli("help compare").out;
    for (const char* line :
         {"(default: report)", "--merge DIR ...", "--shard K/N", "--png-plots", "--ground on|off"})
        EXPECT_NE(compare.find(line), std::string::npos) << line << " not in:\n" << compare;
}

TEST(Cli, OverviewAndVersion) {
    const CommandResult overview = runCli("--help");
    EXPECT_EQ(overview.exitCode, 0);
    for (const std::string command : kCommands)
        EXPECT_NE(overview.out.find("shadowlab " + command), std::string::npos) << command;
    EXPECT_NE(overview.out.find("shadowlab help COMMAND"), std::string::npos);
    EXPECT_NE(overview.out.find("--version"), std::string::npos);
    EXPECT_EQ(runCli("-h").out, overview.out);
    EXPECT_EQ(runCli("help").out, overview.out);
    EXPECT_EQ(runCli("--help render").out, runCli("render --help").out);

    const CommandResult version = runCli("--version");
    EXPECT_EQ(version.exitCode, 0) << version.err;
    EXPECT_TRUE(
        std::regex_match(version.out, std::regex("shadowlab [0-9.]+ \\(commit [^ ()]+\\)\n")))
        << version.out;
}

TEST(Cli, UsageErrorsExitTwoWithOneLineAndAPointerToHelp) {
    struct Case {
        const char* args;
        const char* fragment;
        const char* helpOf;
    };
    const Case cases[] = {
        {"", "no command given", ""},
        {"nosuchcommand", "unknown command 'nosuchcommand'", ""},
        {"help nosuch", "unknown command 'nosuch'", ""},
        {"help render bench", "help takes one command", ""},
        {"--version extra", "--version takes no arguments", ""},
        {"render --frobnicate", "unknown option '--frobnicate' for render", " render"},
        {"render -x", "unknown option '-x' for render", " render"},
        {"render extra", "unexpected argument 'extra'", " render"},
        {"techniques extra", "unexpected argument 'extra'", " techniques"},
        {"techniques --bogus", "unknown option '--bogus' for techniques", " techniques"},
        {"devices --bogus", "unknown option '--bogus' for devices", " devices"},
        {"render --width", "--width needs a value", " render"},
        {"render --out --validation", "--out needs a value", " render"},
        {"render --out ''", "--out needs a non-empty DIR", " render"},
        {"render --out=", "--out needs a non-empty DIR", " render"},
        {"render --width abc", "--width expects an integer", " render"},
        {"render --width=abc", "--width expects an integer", " render"},
        {"render --height -3", "--height expects an integer", " render"},
        {"render --width 0", "--width expects an integer in 1..16384, got '0'", " render"},
        {"render --width=20000", "--width expects an integer in 1..16384", " render"},
        {"render --frames 0", "--frames expects an integer in 1..1000000", " render"},
        {"render --warmup=-1", "--warmup expects an integer in 0..1000000", " render"},
        {"render --validation=maybe", "--validation is a switch", " render"},
        {"render --technique nosuch", "unknown technique 'nosuch'", " render"},
        {"render --technique izb --set izb.cull=maybe", "true or false (or 1/0, yes/no, on/off)",
         " render"},
        {"render --technique=izb --set=izb.grid=10", "64..8192 or auto, got 10;", " render"},
        {"render --technique none --set izb.grid=64", "--set needs a --technique other", " render"},
        {"bench --size 160x90x3", "--size expects WxH with both in 1..16384, got '160x90x3'",
         " bench"},
        {"bench --size=64", "--size expects WxH", " bench"},
        {"bench --sweep izb.grid=", "--sweep expects NAME=V1,V2,..., got 'izb.grid=' (no values)",
         " bench"},
        {"bench --sweep izb.grid=64,,128", "(an empty value)", " bench"},
        {"bench --sweep izb.grid=64 --ablate-at 128 --ablate izb.cull=false",
         "--ablate-at 128 is not one of the sweep values", " bench"},
        {"bench", "bench needs a technique", " bench"},
        {"bench --floor=yes --floor=no --fit-cost=1 --technique izb --bogus", "'--bogus'",
         " bench"},
        {"compare --shard 3/2", "--shard expects K/N", " compare"},
        {"compare --merge", "--merge needs at least one DIR", " compare"},
        {"compare --merge a b", "--merge needs --out DIR", " compare"},
        {"compare --merge a --out b --shard 1/2", "--merge takes shard directories", " compare"},
        {"compare --size 0x5", "--size expects WxH", " compare"},
        {"render --ground maybe", "--ground expects on or off, got 'maybe'", " render"},
        {"bench --ground=", "--ground needs a non-empty on|off", " bench"},
        {"compare --ground 2", "--ground expects on or off, got '2'", " compare"},
        {"compare --merge a --out b --ground off", "--merge takes shard directories", " compare"},
    };
    for (const Case& c : cases) expectUsageError(c.args, c.fragment, c.helpOf);
}

// A combination the technique never runs is refused from the options alone: before the scene
// is read and before any device is asked for (either would fail first here).
TEST(Cli, CombinationRefusalsComeBeforeTheSceneAndTheDevice) {
    const std::string elsewhere = " --scene /no/such/scene.glb --device no-such-device-xyz";
    expectUsageError("render --technique cascades --set cascades.splits=sdsm" + elsewhere,
                     "cascades.splits=sdsm needs cascades.fit=samples", " render");
    expectUsageError("bench --technique cascades --set cascades.splits=sdsm" + elsewhere,
                     "cascades.splits=sdsm needs cascades.fit=samples", " bench");
    expectUsageError("bench --floor --technique reference" + elsewhere,
                     "--floor needs a technique with a light-space grid", " bench");
    expectUsageError("bench --floor --technique shadowmap" + elsewhere, "'shadowmap' has none",
                     " bench");
}

TEST(Cli, NoneIsListedAmongTheTechniques) {
    const CommandResult r = runCli("techniques");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\nnone: no shadows"), std::string::npos) << r.out;
}

// Runtime failures exit 1 with one line that says what is wrong in the user's terms.
TEST(Cli, SceneRefusalsSayWhatIsWrong) {
    const fs::path dir = suiteDir("cli");
    std::ofstream(dir / "empty.glb").close();
    std::ofstream(dir / "bad.obj") << "v 0 0 0\nv 0 0 1\nv 1 0 1\nf 1 2 3\nf 1 2 9\n";
    fs::create_directories(dir / "folder");
    struct Case {
        fs::path scene;
        const char* fragment;
    };
    const Case cases[] = {
        {dir / "empty.glb", "empty.glb: the file is empty."},
        {dir / "folder", "is a folder, not a scene file"},
        {dir / "bad.obj", "face 2 of shape '' uses vertex 9"},
        {dir / "missing.gltf", "missing.gltf: the file does not exist"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.scene);
        const fs::path out = dir / "out";
        const CommandResult r = runCli("render --scene " + c.scene.string() + " --out " +
                                       out.string() + " --device no-such-device-xyz");
        EXPECT_EQ(r.exitCode, 1) << r.err;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_EQ(r.err.rfind("shadowlab: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(c.fragment), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("--help"), std::string::npos) << "not a usage error: " << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
}

}  // namespace
}  // namespace shadowlab::test
