#include "recording/output_path.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "recording/atomic_file.hpp"
#include "scene/input_error.hpp"

namespace trike {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& option, const std::string& path, const std::string& why) {
  throw InputError(option + ": " + printable(path) + ": " + why);
}

bool not_found(const fs::file_status& status) { return status.type() == fs::file_type::not_found; }

// Creates and removes a directory in `dir`: the one test of writability that
// holds for root, /proc, /sys and read-only mounts alike.
void probe_writable(const std::string& option, const std::string& path, const fs::path& dir) {
  const fs::path probe = dir / (".trike-write-probe." + std::to_string(static_cast<long long>(::getpid())));
  if (::mkdir(probe.c_str(), 0700) != 0) {
    if (errno == EEXIST) {  // left by a killed process of the same PID
      ::rmdir(probe.c_str());
      return;
    }
    const std::string why = std::strerror(errno);
    refuse(option, path, "cannot create files in " + printable(dir.string()) + " (" + why + ")");
  }
  ::rmdir(probe.c_str());
}

// The nearest existing ancestor of `p` (or `p` itself) must be a writable
// directory; ancestors that do not exist yet are what create_directories makes.
void check_creatable(const std::string& option, const std::string& path, const fs::path& p, bool p_is_path) {
  fs::path at = p;
  while (true) {
    const fs::path here = at.empty() ? fs::path(".") : at;
    std::error_code ec;
    const fs::file_status status = fs::status(here, ec);
    if (!not_found(status)) {
      if (ec) refuse(option, path, "cannot resolve " + printable(here.string()) + " (" + ec.message() + ")");
      if (!fs::is_directory(status)) {
        if (here == p && p_is_path) throw InputError(option + ": " + printable(path) + " exists and is not a directory");
        refuse(option, path, printable(here.string()) + " is not a directory");
      }
      probe_writable(option, path, here);
      return;
    }
    if (at.empty()) refuse(option, path, "the current directory does not exist");
    const fs::path up = at.parent_path();
    at = up == at ? fs::path() : up;  // "/" is its own parent
  }
}

}  // namespace

void check_path_length(const std::string& option, const std::string& path) {
  if (path.empty()) throw InputError(option + ": expected a path, got an empty string");
  if (path.size() >= PATH_MAX)
    refuse(option, path.substr(0, 64) + "...",
           "the path has " + std::to_string(path.size()) + " bytes; the limit is " + std::to_string(PATH_MAX - 1));
  if (path.find('\0') != std::string::npos) refuse(option, path, "the path holds a NUL byte");
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    if (end - start > NAME_MAX)
      refuse(option, path.substr(start, 64) + "...",
             "a file name of " + std::to_string(end - start) + " bytes; the limit is " + std::to_string(NAME_MAX));
    start = end + 1;
  }
}

void check_resolvable(const std::string& option, const std::string& path) {
  check_path_length(option, path);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!not_found(status) && ec) refuse(option, path, "cannot resolve it (" + ec.message() + ")");
}

void check_output_directory(const std::string& option, const std::string& path) {
  check_path_length(option, path);
  // "out/" and "out" are the same directory; parent_path("out/") would be "out".
  std::string trimmed = path;
  while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
  check_creatable(option, path, fs::path(trimmed), true);
}

void check_output_file(const std::string& option, const std::string& path, bool create_parents) {
  check_path_length(option, path);
  if (path.back() == '/') refuse(option, path, "expected a file, got a directory path");
  const fs::path p(path);
  std::error_code ec;
  const fs::file_status status = fs::status(p, ec);
  if (!not_found(status)) {
    if (ec) refuse(option, path, "cannot resolve it (" + ec.message() + ")");
    if (fs::is_directory(status)) throw InputError(option + ": " + printable(path) + " is a directory; expected a file");
    // The file is replaced by a rename: over a device or a FIFO that would
    // replace the node itself.
    if (!fs::is_regular_file(status)) refuse(option, path, "exists and is not a regular file");
  }
  const fs::path parent = p.parent_path();
  if (create_parents) {
    check_creatable(option, path, parent.empty() ? fs::path(".") : parent, false);
    return;
  }
  const fs::path dir = parent.empty() ? fs::path(".") : parent;
  const fs::file_status dir_status = fs::status(dir, ec);
  if (not_found(dir_status)) refuse(option, path, "the directory " + printable(dir.string()) + " does not exist");
  if (ec) refuse(option, path, "cannot resolve " + printable(dir.string()) + " (" + ec.message() + ")");
  if (!fs::is_directory(dir_status)) refuse(option, path, printable(dir.string()) + " is not a directory");
  probe_writable(option, path, dir);
}

void check_not_an_input(const std::string& option, const std::string& output, const std::vector<std::string>& inputs) {
  std::error_code ec;
  if (!fs::exists(output, ec)) return;
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    if (fs::equivalent(output, input, ec) && !ec)
      refuse(option, output,
             "would overwrite the input file " + printable(input) + "; give another output location");
  }
}

bool lies_under(const std::string& file, const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(file, ec) || !fs::exists(dir, ec)) return false;
  const fs::path f = fs::weakly_canonical(file, ec);
  if (ec) return false;
  const fs::path d = fs::weakly_canonical(dir, ec);
  if (ec) return false;
  auto fi = f.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++fi) {
    if (di->empty()) continue;  // a trailing separator
    if (fi == f.end() || *fi != *di) return false;
  }
  return true;
}

std::size_t remove_stale_temporaries(const std::string& dir, const std::vector<std::string>& names) {
  std::size_t removed = 0;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) return 0;
  for (const fs::directory_entry& entry : it) {
    const std::string name = entry.path().filename().string();
    const std::string infix = kTemporaryInfix;
    const std::size_t at = name.rfind(infix);
    if (at == std::string::npos) continue;
    if (std::find(names.begin(), names.end(), name.substr(0, at)) == names.end()) continue;
    const std::string digits = name.substr(at + infix.size());
    if (digits.empty() || digits.size() > 9 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    std::error_code type_ec;
    if (!entry.is_regular_file(type_ec) || entry.is_symlink(type_ec)) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid()) continue;
    if (pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM)) continue;  // its writer may still be at work
    if (fs::remove(entry.path(), type_ec)) ++removed;
  }
  return removed;
}

std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    char esc[8];
    if (c < 0x20 || c == 0x7f) {
      std::snprintf(esc, sizeof esc, "\\x%02x", c);
      out += esc;
    } else if (c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
      // C1 controls (U+0080..U+009F; U+009B is a one-byte CSI).
      std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned char>(text[i + 1]));
      out += esc;
      ++i;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace trike
