#pragma once
// The option grammar every shadowlab command shares, declared once per command so that its
// parser, its `--help` and its usage errors cannot disagree:
//   --opt VALUE and --opt=VALUE alike; a switch takes no value, or one of the boolean spellings
//   (--floor=no); -h / --help anywhere print the help; a list option (--merge DIR ...) takes the
//   arguments up to the next option; any other argument is an error.
// CLI11 (libcli11-dev) was considered: it has this grammar, but its messages ("The following
// argument was not expected", "Could not convert") and its help layout would each need a
// custom formatter to stay one sentence naming the option and one line per option with the
// default, so it would save less than it costs as a dependency.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace shadowlab::app {

// The command line itself is wrong (an unknown option, a malformed value, an extra argument,
// parameters that contradict each other): exit code 2, one line, and a pointer to `--help`.
// Everything else that fails (a file, the device, a run) exits 1.
class UsageError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

struct OptionSpec {
    std::string name;                               // "--width"
    std::string valueName;                          // "W"; empty: a switch (sets *flag)
    std::string help;                               // one line, for --help
    std::string defaultText;                        // shown as "default: ..."; empty: nothing shown
    std::function<void(const std::string&)> apply;  // a value option's value, never empty
    bool* flag = nullptr;                           // a switch's target
    bool list = false;  // takes every argument up to the next option (at least one)
};

struct CommandSpec {
    std::string name;                   // "render"
    std::string summary;                // one line: what the command does
    std::vector<std::string> synopsis;  // after "shadowlab ", one line each
    std::vector<OptionSpec> options;
    std::vector<std::string> notes;  // lines printed after the options
};

// A command as the dispatcher runs it: its options (bound to the option struct the closures
// share), the checks that need nothing but those options (their refusals are usage errors, and
// they run before any file is read or any device is started), and the command itself.
struct Command {
    CommandSpec spec;
    std::function<void()> check;
    std::function<int()> run;  // the exit code
};

// Applies `args` (after the command's name) in order. Returns false when -h / --help asked for
// the help instead (nothing else is applied then). Throws UsageError.
bool parseOptions(const CommandSpec& command, const std::vector<std::string>& args);

// Usage lines, then one line per option with its default.
std::string helpText(const CommandSpec& command);

// Value parsers; each refusal names the option and what it expects.
uint32_t parseCount(const std::string& option, const std::string& text, uint32_t min, uint32_t max);
// "WxH" with both in 1..16384.
std::pair<uint32_t, uint32_t> parseSize(const std::string& option, const std::string& text);
// "NAME=V1,V2,...": the name and its (non-empty) values.
std::pair<std::string, std::vector<std::string>> parseSweepList(const std::string& option,
                                                                const std::string& text);

}  // namespace shadowlab::app
