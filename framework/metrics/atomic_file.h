#pragma once
// Atomic file writes: the content goes to a temporary beside `path` (atomicTempPath), is flushed
// to disk, then renamed over `path` (rename is atomic within one file system on POSIX). A reader
// sees the old file or the complete new one, never half of one; a failure removes the temporary
// file and throws. Two processes writing the same path at once each use their own temporary,
// and the last rename wins (cache entries: both write the same content); a process killed
// mid-write may leave its .tmp behind, never a torn `path`.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace shadowlab::metrics {

// The temporary name used for `path`: same folder, file name + ".HOST.PID.tmp", so that
// processes writing the same file at once (shards sharing a cache) never share a temporary.
std::filesystem::path atomicTempPath(const std::filesystem::path& path);

// Writes `text` to `path` atomically. Throws std::runtime_error with one sentence naming the
// file and the problem (missing folder, permission, disk full, ...).
void writeTextFileAtomic(const std::filesystem::path& path, std::string_view text);

// The general form: checks that the folder exists, calls writeTemp(tempPath) to produce the
// file there, flushes it to disk and renames it over `path`. If writeTemp throws, the temporary
// is removed and a std::runtime_error "cannot write '<path>': <what()>." is thrown instead.
// `what` names the kind of file in messages (e.g. "EXR image").
void writeFileAtomic(const std::filesystem::path& path, std::string_view what,
                     const std::function<void(const std::filesystem::path& tempPath)>& writeTemp);

// Checks, before any work, that `dir` (a folder that may not exist yet) can be created and
// written: its nearest existing ancestor must be a folder in which a probe folder can be made
// (made and removed at once, so nothing is left). Throws std::runtime_error with one sentence:
// "cannot write the <what> '<dir>': <reason>.".
void requireWritableFolder(const std::filesystem::path& dir, std::string_view what);

namespace detail {
// Turns a library's message into a clause for "cannot ... '<path>': <clause>.": trailing
// full stops and newlines go, inner ". " become ": " (OpenEXR writes two sentences).
std::string asClause(std::string message);
}  // namespace detail

}  // namespace shadowlab::metrics
