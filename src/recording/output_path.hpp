#pragma once
// Checks of the places a command writes to, made before any work so that a
// bad output location is bad input (exit 2, the path named) rather than a
// failure after the whole simulation has run.
//
// Each check throws InputError "<option>: <path>: <why>" and leaves nothing
// behind: writability is probed by creating and removing a directory
// (permission bits say nothing for root, nor about /proc, /sys or read-only
// mounts). No check throws std::filesystem::filesystem_error.

#include <string>
#include <vector>

namespace trike {

// Linux limits on a path given by the user: each name at most NAME_MAX
// (255) bytes, the whole path less than PATH_MAX (4096) bytes.
void check_path_length(const std::string& option, const std::string& path);

// The path's length is within those limits and resolving it meets no error
// but "does not exist" (no symlink loop, no permission refused).
void check_resolvable(const std::string& option, const std::string& path);

// `path` is a directory we can write in, or one that create_directories can
// make: its nearest existing ancestor is a writable directory, reached
// without a symlink loop or a regular file on the way.
void check_output_directory(const std::string& option, const std::string& path);

// A file can be written (through a temporary and a rename) at `path`: it does
// not exist or is a regular file, and its directory is a writable directory
// (or, with `create_parents`, one that can be made).
void check_output_file(const std::string& option, const std::string& path, bool create_parents);

// Refuses to write `output` when it is the same file as one of `inputs`
// (same inode, so symlinks and hard links count): the inputs of a command
// are never overwritten by its outputs.
void check_not_an_input(const std::string& option, const std::string& output, const std::vector<std::string>& inputs);

// True when `file` exists and lies inside the directory `dir` (after
// resolving symlinks); false when either does not exist.
bool lies_under(const std::string& file, const std::string& dir);

// Removes the temporaries that an AtomicFile (recording/atomic_file.hpp)
// leaves when a process is killed ("NAME.tmp.PID") from `dir` (not
// recursing): only regular files (no symlinks) whose NAME is one of `names`
// and whose PID is not a live process.
// Returns how many were removed.
std::size_t remove_stale_temporaries(const std::string& dir, const std::vector<std::string>& names);

// `text` with every control character (C0, DEL, C1 in UTF-8) written as
// \xNN, for echoing user text (scene names) to a terminal.
std::string printable(const std::string& text);

}  // namespace trike
