#pragma once
// Atomic file writes: the content goes to `path + ".tmp"` in the same folder, is flushed to disk,
// then renamed over `path` (rename is atomic within one file system on POSIX). A reader sees the
// old file or the complete new one, never half of one; a failure removes the temporary file and
// throws. Two writers of the same path at the same time are not supported (they share the .tmp
// name); a process killed mid-write may leave the .tmp behind, never a torn `path`.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace shadowlab::metrics {

// The temporary name used for `path`: same folder, file name + ".tmp".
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
