#pragma once
// Running the shadowlab binary from tests: fresh output folders, file contents, exit codes and
// stderr.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace shadowlab::test {

inline std::filesystem::path freshDir(const std::string& name) {
    std::filesystem::path p = std::filesystem::temp_directory_path() / ("shadowlab_test_" + name);
    std::filesystem::remove_all(p);
    return p;
}

// One folder for a whole test program (per process: ctest may run programs side by side),
// created empty on first use and removed when the program's tests end.
inline const std::filesystem::path& suiteDir(const std::string& name) {
    static const std::filesystem::path dir = [&] {
        std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("shadowlab_" + name + "_" + std::to_string(getpid()));
        std::filesystem::remove_all(p);
        std::filesystem::create_directories(p);
        struct Remove : ::testing::Environment {
            explicit Remove(std::filesystem::path p) : path(std::move(p)) {}
            void TearDown() override {
                std::error_code ec;
                std::filesystem::remove_all(path, ec);
            }
            std::filesystem::path path;
        };
        ::testing::AddGlobalTestEnvironment(new Remove(p));
        return p;
    }();
    return dir;
}

inline std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct CommandResult {
    int exitCode;
    std::string err;
    std::string out;  // stdout; with runCliLog, stdout and stderr as one file would hold them
};

#ifdef SHADOWLAB_BINARY
// `args` as a shell reads them (quotes work).
inline CommandResult runCli(const std::string& args) {
    // One file per process: ctest runs test cases in parallel processes.
    const std::filesystem::path tmp = std::filesystem::temp_directory_path();
    const std::string id = std::to_string(getpid());
    const std::filesystem::path err = tmp / ("shadowlab_test_stderr_" + id + ".txt");
    const std::filesystem::path out = tmp / ("shadowlab_test_stdout_" + id + ".txt");
    std::string cmd =
        std::string(SHADOWLAB_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string();
    int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(err), readFile(out)};
}

// Both streams into one file, as `shadowlab ... >log 2>&1` writes them (in `out`).
inline CommandResult runCliLog(const std::string& args) {
    const std::filesystem::path log = std::filesystem::temp_directory_path() /
                                      ("shadowlab_test_log_" + std::to_string(getpid()) + ".txt");
    std::string cmd = std::string(SHADOWLAB_BINARY) + " " + args + " >" + log.string() + " 2>&1";
    int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, "", readFile(log)};
}
#endif

}  // namespace shadowlab::test
