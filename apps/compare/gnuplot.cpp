#include "apps/compare/gnuplot.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "framework/metrics/atomic_file.h"

namespace shadowlab::compare {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMissingGnuplot =
    "cannot draw the report's plots: gnuplot was not found (install gnuplot-nox).";
// gnuplot's messages go into one sentence; a runaway script must not make it a page.
constexpr size_t kMaxMessage = 1500;

struct ProcessResult {
    int execErrno = 0;   // errno of a failed exec; -errno of a failed chdir; 0 when it ran
    int status = 0;      // waitpid status
    std::string output;  // stdout and stderr together
};

// Runs `program args` with `folder` as its working directory, stdin from /dev/null. Everything
// the child needs is prepared before fork, so the child only makes async-signal-safe calls.
ProcessResult runIn(const fs::path& folder, const fs::path& program,
                    const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const std::string dir = folder.string();
    const std::string exe = program.string();

    int output[2];
    int failure[2];  // carries errno from a failed chdir/exec; closes unread on exec success
    if (::pipe2(output, O_CLOEXEC) != 0) {
        throw std::runtime_error(std::string("cannot start gnuplot: ") + std::strerror(errno));
    }
    if (::pipe2(failure, O_CLOEXEC) != 0) {
        const int err = errno;
        ::close(output[0]);
        ::close(output[1]);
        throw std::runtime_error(std::string("cannot start gnuplot: ") + std::strerror(err));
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
        throw std::runtime_error(std::string("cannot start gnuplot: ") + std::strerror(forkErrno));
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

}  // namespace

std::string gnuplotString(std::string_view text) {
    std::string out = "'";
    for (char c : text) {
        if (c == '\'') {
            out += "''";
        } else if (c == '\n' || c == '\r') {
            out += ' ';
        } else {
            out += c;
        }
    }
    out += '\'';
    return out;
}

std::string safeFileName(std::string_view text) {
    std::string out;
    for (unsigned char c : text) {
        const bool safe = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                          (c >= '0' && c <= '9') || c == '_' || c == '-';
        out += safe ? char(c) : '_';
    }
    return out.empty() ? "_" : out;
}

std::string PlotNames::unique(std::string_view base) {
    const std::string safe = safeFileName(base);
    std::string name = safe;
    for (int k = 2; !m_used.insert(name).second; ++k) name = safe + "_" + std::to_string(k);
    return name;
}

std::string gnuplotScriptText(const PlotScript& plot) {
    const int pngHeight =
        int(std::lround(double(kPngWidth) * plot.height / std::max(plot.width, 1)));
    std::string s;
    s +=
        "# " + plot.name + ": drawn by shadowlab's comparison report from " + plot.name + ".dat.\n";
    s += "# Redraw: cd plots && gnuplot " + plot.name + ".gp (add -e \"png_output='" + plot.name +
         ".png'\" for a PNG too).\n";
    s += "if (!exists(\"svg_output\")) svg_output = " + gnuplotString(plot.name + ".svg") + "\n";
    s += "if (!exists(\"png_output\")) png_output = ''\n";
    s += "set encoding utf8\n";
    s += "set terminal svg size " + std::to_string(plot.width) + "," + std::to_string(plot.height) +
         " fixed font 'sans,10' noenhanced background rgb 'white'\n";
    s += "set output svg_output\n";
    s += plot.settings;
    s += plot.plot + "\n";
    s += "if (png_output ne '') {\n";
    s += "    set terminal pngcairo size " + std::to_string(kPngWidth) + "," +
         std::to_string(pngHeight) + " font 'sans,10' noenhanced background rgb 'white'\n";
    s += "    set output png_output\n";
    s += "    replot\n";
    s += "}\n";
    s += "unset output\n";
    return s;
}

Gnuplot::Gnuplot() : m_executable(findOnPath("gnuplot")) {
    if (m_executable.empty()) throw std::runtime_error(kMissingGnuplot);
}

void Gnuplot::draw(const fs::path& folder, const PlotScript& plot, bool png) const {
    metrics::writeTextFileAtomic(folder / (plot.name + ".dat"), plot.data);
    metrics::writeTextFileAtomic(folder / (plot.name + ".gp"), gnuplotScriptText(plot));

    const fs::path svg = folder / (plot.name + ".svg");
    const fs::path pngPath = folder / (plot.name + ".png");
    const fs::path svgTemp = metrics::atomicTempPath(svg);
    const fs::path pngTemp = metrics::atomicTempPath(pngPath);
    std::error_code ec;
    fs::remove(svgTemp, ec);
    fs::remove(pngTemp, ec);

    const std::string outputs =
        "svg_output=" + gnuplotString(svgTemp.filename().string()) +
        "; png_output=" + gnuplotString(png ? pngTemp.filename().string() : std::string());
    const ProcessResult run =
        runIn(folder, m_executable, {"gnuplot", "-e", outputs, plot.name + ".gp"});
    if (run.execErrno == ENOENT) throw std::runtime_error(kMissingGnuplot);
    const auto fail = [&](const std::string& why) {
        fs::remove(svgTemp, ec);
        fs::remove(pngTemp, ec);
        throw std::runtime_error("cannot draw plot '" + svg.string() + "': " + why + ".");
    };
    if (run.execErrno < 0) {
        fail("gnuplot could not enter folder '" + folder.string() + "' (" +
             std::strerror(-run.execErrno) + ")");
    }
    if (run.execErrno > 0) {
        fail("gnuplot could not be started (" + std::string(std::strerror(run.execErrno)) + ")");
    }
    if (!WIFEXITED(run.status) || WEXITSTATUS(run.status) != 0) {
        fail("gnuplot failed (" + describeStatus(run.status) + "): " + messageClause(run.output));
    }
    if (!nonEmptyFile(svgTemp) || (png && !nonEmptyFile(pngTemp))) {
        fail("gnuplot wrote no image: " + messageClause(run.output));
    }
    // gnuplot already wrote the temporary names, so publishing is writeFileAtomic's flush and
    // rename with nothing left to write.
    const auto alreadyWritten = [](const fs::path&) {};
    metrics::writeFileAtomic(svg, "plot", alreadyWritten);
    if (png) metrics::writeFileAtomic(pngPath, "plot", alreadyWritten);
}

}  // namespace shadowlab::compare
