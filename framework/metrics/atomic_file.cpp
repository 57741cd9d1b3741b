#include "framework/metrics/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace shadowlab::metrics {

namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) {
    return "'" + p.string() + "'";
}

std::string errnoText(int err) {
    return std::strerror(err);
}

// Flushes a finished file's data to disk so the rename never publishes a file whose content is
// still only in the page cache (a crash could otherwise leave an empty file under the final name).
void syncFile(const fs::path& p) {
    const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        throw std::runtime_error("cannot reopen " + quoted(p) + " to flush it (" +
                                 errnoText(errno) + ")");
    }
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0)
        throw std::runtime_error("flushing " + quoted(p) + " failed (" + errnoText(err) + ")");
}

// Best effort: makes the rename itself durable. Failure is not an error (some file systems
// refuse fsync on directories) because the file is already complete and in place.
void syncFolder(const fs::path& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    (void)::fsync(fd);
    ::close(fd);
}

void writeAll(const fs::path& p, std::string_view text) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        throw std::runtime_error("cannot create " + quoted(p) + " (" + errnoText(errno) + ")");
    size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int err = errno;
            ::close(fd);
            throw std::runtime_error("writing " + quoted(p) + " failed (" + errnoText(err) + ")");
        }
        done += static_cast<size_t>(n);
    }
    if (::close(fd) != 0) {
        throw std::runtime_error("closing " + quoted(p) + " failed (" + errnoText(errno) + ")");
    }
}

}  // namespace

std::string detail::asClause(std::string message) {
    for (char& c : message)
        if (c == '\n') c = ' ';
    while (!message.empty() && (message.back() == '.' || message.back() == ' ')) {
        message.pop_back();
    }
    for (size_t pos = message.find(". "); pos != std::string::npos; pos = message.find(". ", pos)) {
        message[pos] = ':';
    }
    return message;
}

fs::path atomicTempPath(const fs::path& path) {
    // Host and process in the name: shards on several machines (or two on one) that share a
    // reference cache may write the same entry at once, and one temporary name for both made
    // one rename fail.
    char host[256] = "host";
    if (gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "host");
    host[sizeof host - 1] = '\0';
    fs::path tmp = path;
    tmp += "." + std::string(host) + "." + std::to_string(getpid()) + ".tmp";
    return tmp;
}

void writeFileAtomic(const fs::path& path, std::string_view what,
                     const std::function<void(const fs::path& tempPath)>& writeTemp) {
    const std::string prefix = "cannot write " + std::string(what) + " " + quoted(path) + ": ";
    if (path.empty() || !path.has_filename()) {
        throw std::runtime_error(prefix + "the path does not name a file.");
    }
    fs::path dir = path.parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        throw std::runtime_error(prefix + "folder " + quoted(dir) + " does not exist.");
    }
    if (fs::is_directory(path, ec)) {
        throw std::runtime_error(prefix + "a folder of that name exists.");
    }

    const fs::path tmp = atomicTempPath(path);
    try {
        writeTemp(tmp);
        syncFile(tmp);
        fs::rename(tmp, path, ec);
        if (ec) {
            throw std::runtime_error("renaming " + quoted(tmp) + " over it failed (" +
                                     ec.message() + ")");
        }
    } catch (const std::exception& e) {
        fs::remove(tmp, ec);  // never leave a half-written temporary behind
        throw std::runtime_error(prefix + detail::asClause(e.what()) + ".");
    }
    syncFolder(dir);
}

void writeTextFileAtomic(const fs::path& path, std::string_view text) {
    writeFileAtomic(path, "text file", [&](const fs::path& tmp) { writeAll(tmp, text); });
}

void requireWritableFolder(const fs::path& dir, std::string_view what) {
    auto refuse = [&](const std::string& reason) {
        throw std::runtime_error("cannot write the " + std::string(what) + " " + quoted(dir) +
                                 ": " + reason + ".");
    };
    fs::path existing = fs::absolute(dir);
    std::error_code ec;
    while (!fs::exists(existing, ec) && existing.has_parent_path() &&
           existing != existing.parent_path())
        existing = existing.parent_path();
    if (!fs::is_directory(existing, ec)) refuse(quoted(existing) + " is not a folder");
    // access() says yes to root everywhere; only making something there proves it (/proc).
    const fs::path probe = existing / (".shadowlab-probe-" + std::to_string(::getpid()));
    if (::mkdir(probe.c_str(), 0700) != 0)
        refuse("cannot create anything in " + quoted(existing) + " (" + errnoText(errno) + ")");
    ::rmdir(probe.c_str());
}

}  // namespace shadowlab::metrics
