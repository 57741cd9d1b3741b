#include "apps/compare/process.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "framework/metrics/atomic_file.h"

namespace shadowlab::compare {

namespace fs = std::filesystem;

namespace {
constexpr size_t kMaxMessage = 1500;
}  // namespace

// Everything the child needs is prepared before fork, so the child only makes
// async-signal-safe calls.
ProcessResult runIn(const fs::path& folder, const fs::path& program,
                    const std::vector<std::string>& args, std::string_view name) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const std::string dir = folder.string();
    const std::string exe = program.string();

    int output[2];
    int failure[2];  // carries errno from a failed chdir/exec; closes unread on exec success
    if (::pipe2(output, O_CLOEXEC) != 0) {
        throw std::runtime_error("cannot start " + std::string(name) + ": " + std::strerror(errno));
    }
    if (::pipe2(failure, O_CLOEXEC) != 0) {
        const int err = errno;
        ::close(output[0]);
        ::close(output[1]);
        throw std::runtime_error("cannot start " + std::string(name) + ": " + std::strerror(err));
    }
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int devNull = ::open("/dev/null", O_RDONLY);
        if (devNull >= 0) ::dup2(devNull, 0);
        ::dup2(output[1], 1);
        ::dup2(output[1], 2);
        // A failed chdir is sent negated, so it is not mistaken for a missing program.
        int err = 0;
        if (::chdir(dir.c_str()) == 0) {
            ::execv(exe.c_str(), argv.data());
            err = errno;
        } else {
            err = -errno;
        }
        (void)!::write(failure[1], &err, sizeof err);
        ::_exit(127);
    }
    const int forkErrno = errno;
    ::close(output[1]);
    ::close(failure[1]);
    if (pid < 0) {
        ::close(output[0]);
        ::close(failure[0]);
        throw std::runtime_error("cannot start " + std::string(name) + ": " +
                                 std::strerror(forkErrno));
    }

    ProcessResult result;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(output[0], buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        if (result.output.size() < 64 * 1024) result.output.append(buffer, size_t(n));
    }
    ::close(output[0]);
    int err = 0;
    ssize_t got;
    do {
        got = ::read(failure[0], &err, sizeof err);
    } while (got < 0 && errno == EINTR);
    if (got == ssize_t(sizeof err)) result.execErrno = err;
    ::close(failure[0]);
    while (::waitpid(pid, &result.status, 0) < 0 && errno == EINTR) {
    }
    return result;
}

fs::path findOnPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::string_view rest = path ? path : "";
    while (true) {
        const size_t colon = rest.find(':');
        const std::string_view entry = rest.substr(0, colon);
        const fs::path candidate = fs::path(entry.empty() ? "." : std::string(entry)) / program;
        std::error_code ec;
        if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) {
            return candidate;
        }
        if (colon == std::string_view::npos) return {};
        rest.remove_prefix(colon + 1);
    }
}

std::string describeStatus(int status) {
    if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
    return "stopped";
}

std::string messageClause(std::string text) {
    if (text.size() > kMaxMessage) text = text.substr(0, kMaxMessage) + " ...";
    text = metrics::detail::asClause(text);
    return text.empty() ? "it printed nothing" : text;
}

bool nonEmptyFile(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && fs::file_size(p, ec) > 0 && !ec;
}

}  // namespace shadowlab::compare
