#pragma once
// Running the report's helper programs (gnuplot, ffmpeg): found on PATH, run in a folder with
// stdin from /dev/null, their output collected for the one sentence a failure gives.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace shadowlab::compare {

struct ProcessResult {
    int execErrno = 0;   // errno of a failed exec; -errno of a failed chdir; 0 when it ran
    int status = 0;      // waitpid status
    std::string output;  // stdout and stderr together, the first 64 KiB
};

// Runs `program args` (args[0] is the program's name) with `folder` as its working directory.
// Throws std::runtime_error "cannot start <name>: ..." when no process could be made.
ProcessResult runIn(const std::filesystem::path& folder, const std::filesystem::path& program,
                    const std::vector<std::string>& args, std::string_view name);

// The first executable `program` on PATH; empty when there is none.
std::filesystem::path findOnPath(const std::string& program);

// "exit status N", "killed by signal N" or "stopped".
std::string describeStatus(int status);

// A program's output as a clause of one sentence, cut to 1500 characters (a runaway script
// must not make a page); "it printed nothing" when empty.
std::string messageClause(std::string text);

// A regular file with at least one byte.
bool nonEmptyFile(const std::filesystem::path& p);

}  // namespace shadowlab::compare
